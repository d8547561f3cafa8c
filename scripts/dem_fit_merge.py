#!/usr/bin/python3
"""One flow-curve table per packing from several DEM runs at that packing (data/dem_fit).

    scripts/dem_fit_merge.py OUT.csv RUN/flowcurve.csv [RUN2/flowcurve.csv ...]

`rheochaos fit flowcurve` fits one a per file; a rate scan and a stress scan at the same phi
describe one flow curve, so they go into one file: columns sigma, sigma_err, gdot, gdot_err
(the DEM's sigma_xy, sigma_err, rate, rate_err), a `# phi:` line (all inputs must agree) and a
`# merged:` line naming the inputs. Rows with a nan error are kept (the fit's
--drop-unestimated drops them). Jammed points are not flagged here: the fit's --jammed-below
does that by the documented rule.
"""
import csv
import sys


def read(path):
    meta, rows = {}, []
    with open(path) as f:
        lines = []
        for line in f:
            if line.startswith("#"):
                key, _, value = line[1:].partition(":")
                meta[key.strip()] = value.strip()
            else:
                lines.append(line)
    rows = list(csv.DictReader(lines))
    return meta, rows


def main(out, inputs):
    phi = None
    merged = []
    for path in inputs:
        meta, rows = read(path)
        if phi is not None and meta.get("phi") != phi:
            sys.exit(f"dem_fit_merge: {path} has phi {meta.get('phi')}, the others {phi}")
        phi = meta.get("phi")
        merged += [(r["sigma_xy"], r["sigma_err"], r["rate"], r["rate_err"]) for r in rows]
    if phi is None:
        sys.exit("dem_fit_merge: no '# phi:' line in the inputs")
    with open(out, "w") as f:
        f.write(f"# phi: {phi}\n# merged: {' '.join(inputs)}\nsigma,sigma_err,gdot,gdot_err\n")
        for row in merged:
            f.write(",".join(row) + "\n")


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2:])
