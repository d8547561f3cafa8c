#!/usr/bin/python3
"""The fitted model's prediction for stress-controlled runs (data/dem_fit, README "Fitting").

    scripts/dem_fit_windows.py FITDIR [--rheochaos build/bin/rheochaos] [--phi 0.79 0.80 ...]

Reads FITDIR/fit.json and FITDIR/model.toml (rheochaos fit flowcurve --output FITDIR) and,
for every phi, asks `rheochaos flowcurve --json` for the unstable, jammed and time-dependent
stress intervals of the model: once with the fitted a(phi) power law (model.toml, the model a
user would run; intervals converted back to data units with the fit's stress unit b/c) and, for
the packings that were fitted, once with that packing's own fitted a (data units directly; between
two fitted packings a is interpolated linearly, marked "interpolated").
Writes FITDIR/windows.json ({phi: {"time_dependent": [lo, hi] | null, "jammed": ..., "unstable":
..., "a_model": ..., "per_phi": {...}}}) and prints a table.
"""
import argparse
import json
import subprocess
from pathlib import Path


def intervals(cli, flags):
    out = subprocess.run([cli, "flowcurve", "--json", "--points", "4000", *flags], check=True, capture_output=True, text=True)
    j = json.loads(out.stdout)
    return j, {k: j[f"{k}_interval"] for k in ("unstable", "jammed", "time_dependent")}


def interpolated_a(fit, phi):
    """The fitted a at phi, or linearly interpolated between the two fitted packings around it."""
    pairs = sorted(zip(fit["phi"], fit["a"]))
    for (p0, a0), (p1, a1) in zip(pairs, pairs[1:]):
        if p0 - 1e-9 <= phi <= p1 + 1e-9:
            return a0 + (a1 - a0) * (phi - p0) / (p1 - p0)
    return None


def main():
    p = argparse.ArgumentParser()
    p.add_argument("dir")
    p.add_argument("--rheochaos", default="build/bin/rheochaos")
    p.add_argument("--phi", type=float, nargs="*", default=[0.79, 0.80, 0.8005, 0.805, 0.81])
    args = p.parse_args()
    root = Path(args.dir)
    fit = json.loads((root / "fit.json").read_text())
    b, c = fit["b"], fit["c"]
    stress_unit = fit["stress_unit"]
    result = {}
    for phi in args.phi:
        j, law = intervals(args.rheochaos, ["--config", str(root / "model.toml"), "--phi", str(phi),
                                            "--sigma-min", "1e-5", "--sigma-max", "30"])
        entry = {k: None if v is None else [x * stress_unit for x in v] for k, v in law.items()}
        entry["a_model"] = j["a"]
        a = interpolated_a(fit, phi)
        if a is not None:
            _, own = intervals(args.rheochaos, ["--a", repr(a), "--b", repr(b), "--c", repr(c), "--phi", str(phi),
                                                "--sigma-min", "1e-7", "--sigma-max", "0.1"])
            entry["per_phi"] = {"a": a, "interpolated": all(abs(p - phi) > 1e-9 for p in fit["phi"]), **own}
        result[f"{phi:g}"] = entry
        print(f"phi {phi:g}: law a' = {j['a']:.4g}; time-dependent {entry['time_dependent']}, jammed {entry['jammed']}"
              + (f"; {'interpolated' if entry['per_phi']['interpolated'] else 'own'} a = {entry['per_phi']['a']:.4g}: time-dependent {entry['per_phi']['time_dependent']}, "
                 f"jammed {entry['per_phi']['jammed']}" if "per_phi" in entry else ""))
    (root / "windows.json").write_text(json.dumps(result, indent=1) + "\n")


if __name__ == "__main__":
    main()
