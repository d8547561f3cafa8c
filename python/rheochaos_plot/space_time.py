#!/usr/bin/python3
"""Space-time picture of a run's fields: sigma (or gdot, w) over y and t from DIR/fields.h5.

Reads the fields.h5 that `rheochaos integrate --output DIR` (or a DEM run with --fields-every)
writes (datasets /y, /t and one (t, y) array per quantity; notes/io-formats.md) and draws the
chosen quantity as an image over t (horizontal) and y (vertical): the picture that shows where
the stress fronts start (at the walls, between walls) and where they meet. sigma is drawn as its deviation from the imposed
sigma_0 in a diverging colormap centred on 0; gdot and w likewise relative to their mean over
the picture.

Usage:
    space_time.py DIR [-o OUT.png] [--quantity sigma|gdot|w] [--t-min T] [--t-max T]

Without -o: DIR/space_time_<quantity>.png. Uses numpy, matplotlib and h5py.
"""
import argparse
from pathlib import Path

import matplotlib
import matplotlib.pyplot as plt
import numpy as np


def text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def main(argv=None):
    matplotlib.use("Agg")  # a script writes files; the functions leave a caller's backend (Jupyter's inline) alone
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    parser.add_argument("run", help="run directory (with fields.h5) or the fields.h5 file")
    parser.add_argument("-o", "--output", help="PNG file to write")
    parser.add_argument("--quantity", default="sigma", help="a quantity of the file: sigma (default), gdot, w, ...")
    parser.add_argument("--t-min", type=float, help="first time drawn")
    parser.add_argument("--t-max", type=float, help="last time drawn")
    args = parser.parse_args(argv)

    import h5py

    path = Path(args.run)
    if path.is_dir():
        path = path / "fields.h5"
    with h5py.File(path, "r") as f:
        if args.quantity not in f:
            quantities = text(f.attrs.get("quantities", ""))
            parser.error(f"{path} has no quantity '{args.quantity}' (it has: {quantities})")
        t, y, field = f["t"][:], f["y"][:], f[args.quantity][:]
        attrs = {key: text(value) for key, value in f.attrs.items()}
    if t.size < 2:
        parser.error(f"{path}: fewer than two output times")
    keep = np.ones(t.size, bool)
    if args.t_min is not None:
        keep &= t >= args.t_min
    if args.t_max is not None:
        keep &= t <= args.t_max
    if keep.sum() < 2:
        parser.error("fewer than two output times in the window")
    t, field = t[keep], field[keep]
    if args.quantity == "sigma" and "sigma" in attrs:
        reference, label = float(attrs["sigma"]), r"$\sigma(y,t) - \sigma_0$"
    else:
        reference, label = float(np.mean(field)), f"{args.quantity}(y, t) − mean"
    deviation = field - reference
    vmax = float(np.max(np.abs(deviation))) or 1.0

    fig, ax = plt.subplots(figsize=(7, 3.6), constrained_layout=True)
    image = ax.pcolormesh(t, y, deviation.T, cmap="RdBu_r", vmin=-vmax, vmax=vmax, shading="auto")
    fig.colorbar(image, ax=ax, label=label)
    ax.set_xlabel("t")
    ax.set_ylabel("y")
    parts = [f"{key} = {attrs[key]}" for key in ("phi", "sigma", "gamma", "length", "bc") if key in attrs]
    ax.set_title(", ".join(parts), fontsize=9)
    out = Path(args.output) if args.output else path.parent / f"space_time_{args.quantity}.png"
    fig.savefig(out, dpi=150)
    print(out)


if __name__ == "__main__":
    main()
