#!/usr/bin/python3
"""The DEM's oscillations under wall-driven stress control against the model's prediction
(issue 10: "Gamma fitted from a DEM stress step predicts the DEM's oscillation frequency").

    scripts/dem_oscillation_analyse.py --data DATA [--runs RUNS] [--bin BIN]

DATA is data/dem_fit/oscillation. With RUNS (the directory of scripts/dem_oscillation_loop.sh
runs, osc_phi*_N*_sigma*) each run's rate series is written into DATA first (rate_NAME.csv:
t, mean_gdot, sigma_xy, pressure, coordination, each the mean of 10 consecutive samples, i.e.
over 10 time units, so the shipped series is not aliased) with its geometry (runs.json: gap L,
box, top-wall mass per length M, density rho = N/(Lx Ly)); without RUNS the shipped tables
alone are analysed.

Per run, in DEM units (the model's units only inside the model commands):
- the DEM: the Welch spectrum of gdot(t) after the transient (`rheochaos spectrum`, each
  segment linearly detrended: the rate still drifts slowly), and the
  batch statistics of the same window — mean, std and the dominant frequency with its error
  over 4 blocks, reported only where every block has its peak there
  (analysis::series_statistics, through `fit gamma --from statistics` on the series converted
  to model units, which also gives the Gamma those statistics imply);
- the model for the same cell: fit B (data/dem_fit/fit_constrained: its a(phi) law; the
  packing's own fitted a, interpolated between fitted packings; and, as a check of what the
  flow curve alone decides, the a whose g(sigma) passes through the DEM run's mean rate, b and c
  kept), the model's units from fit::model_units (rheochaos.model_units)
  with the run's density, sigma' = sigma/S, L' = L/l, plate mass M' = M/(rho l) (the top layer
  is a rigid plate of mass M per length driven by sigma Lx: `--bc plate`), and Gamma from the
  DEM stress steps (data/dem_fit/gamma/gamma_loop.json) at its value and its 1-sigma ends:
  `rheochaos stability` (regime, k_c, onset frequency, critical length), `rheochaos integrate`
  plus `rheochaos spectrum` (mean, std, dominant frequency of the run) and `rheochaos
  classify` at the central Gamma (the class).
Writes DATA/oscillation.json, DATA/oscillation.txt (the comparison table; model frequencies at
Gamma and, in brackets, at its lower and upper 1-sigma ends) and DATA/oscillation.png.
"""
import argparse
import csv
import json
import math
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
FIT = ROOT / "data/dem_fit/fit_constrained"
GAMMA_FILE = ROOT / "data/dem_fit/gamma/gamma_loop.json"
AVERAGE = 10  # samples (time units) per row of the shipped series
TRANSIENT = 0.4  # fraction of a DEM run dropped before its spectra and statistics (the wall's
#                  stress and the bulk's sigma_xy take 10 000-20 000 time units to agree)
MODEL_T_END = 1500.0  # model time of the model runs (transient 300 dropped)
MODEL_TRANSIENT = 300.0
POINTS = 100
LAWS = ("law", "own_a", "matched_a")


def read_csv(path):
    with open(path) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def cli(binary, *args):
    out = subprocess.run([binary, *map(str, args), "--json"], capture_output=True, text=True)
    if out.returncode:
        raise RuntimeError(f"{' '.join(map(str, args))}: {out.stderr.strip()}")
    return json.loads(out.stdout)


def write_table(path, columns, header, digits=6):
    names = list(columns)
    fmt = [f"{{:.{12 if n == 't' else digits}g}}" for n in names]
    with open(path, "w") as f:
        f.write("".join(f"# {h}\n" for h in header))
        f.write(",".join(names) + "\n")
        for row in zip(*(columns[n] for n in names)):
            f.write(",".join(f.format(v) for f, v in zip(fmt, row)) + "\n")


def collect(runs, data):
    """Rate series (10-sample means) and geometry of the runs in RUNS into DATA."""
    import h5py

    geometry = {}
    for d in sorted(runs.glob("osc_phi*_N*_sigma*")):
        done = runs / f"{d.name}.json"
        if (not (d / "checkpoint.h5").is_file() or not done.is_file() or not done.read_text().strip()
                or (d / "time_series.csv").stat().st_mtime > done.stat().st_mtime + 5):
            continue  # not started, or (still) running: its .json is written at the end
        s = read_csv(d / "time_series.csv")
        n = len(s["t"]) // AVERAGE * AVERAGE
        cols = {k: s[k][:n].reshape(-1, AVERAGE).mean(axis=1)
                for k in ("t", "mean_gdot", "sigma_xy", "pressure", "coordination")}
        with h5py.File(d / "checkpoint.h5", "r") as f:
            group = f["arrays/particle.group"][:]
            mass = f["arrays/particle.mass"][:]
            lx, ly = float(f["arrays/box.lx"][0]), float(f["arrays/box.ly"][0])
        summary = json.loads(done.read_text())
        g = dict(particles=int(summary["particles"]), phi=float(d.name.split("_")[1][3:]),
                 sigma=float(summary["sigma"]), gap=float(summary["gap"]), lx=lx, ly=ly,
                 wall_mass_per_length=float(mass[group == 2].sum()) / lx,
                 density=len(mass) / (lx * ly), t_end=float(s["t"][-1]),
                 stopped=bool(summary["stopped"]), wall_seconds=float(summary["wall_seconds"]))
        geometry[d.name] = g
        write_table(data / f"rate_{d.name}.csv", cols,
                    [f"rheochaos dem stress (walls) {d.name}: means over {AVERAGE} samples (time units)",
                     f"N = {g['particles']}, phi = {g['phi']}, sigma = {g['sigma']}, gap L = {g['gap']:.4f}, "
                     f"top-wall mass per length {g['wall_mass_per_length']:.4f}"])
    old = json.loads((data / "runs.json").read_text()) if (data / "runs.json").is_file() else {}
    old.update(geometry)
    (data / "runs.json").write_text(json.dumps(old, indent=1) + "\n")


def model_args(law, phi, fit, matched_a=None):
    """Model flags in the model's units (b = c = 1): fit B's law, the packing's own a, or the a
    whose flow curve passes through the DEM run's (sigma, mean rate)."""
    if law == "law":
        return ["--config", FIT / "model.toml"]
    a = matched_a if law == "matched_a" else np.interp(phi, fit["phi"], fit["a"])  # own: interpolated
    return ["--a", a * math.sqrt(fit["c"]) / fit["b"] ** 1.5]


def matched_a(fit, sigma, rate):
    """a of g(sigma) = a sigma^1/2 - b sigma + c sigma^2 = rate (DEM units)."""
    return (rate + fit["b"] * sigma - fit["c"] * sigma**2) / math.sqrt(sigma)


def model_prediction(binary, rc, fit, g, gammas, data, tmp, dem_rate):
    u = rc.model_units(fit["b"], fit["c"], density=g["density"])
    sigma, length = g["sigma"] / u["stress_unit"], g["gap"] / u["length_unit"]
    plate = g["wall_mass_per_length"] / u["plate_mass_unit"]
    cell = ["--phi", g["phi"], "--sigma", sigma, "--bc", "plate", "--length", length, "--plate-mass", plate]
    a_m = matched_a(fit, g["sigma"], dem_rate)
    out = dict(units=u, sigma_model=sigma, length_model=length, plate_mass_model=plate, laws={},
               a_own=float(np.interp(g["phi"], fit["phi"], fit["a"])), a_matched=a_m)
    for law in LAWS:
        m = model_args(law, g["phi"], fit, a_m)
        rows = []
        for gamma in gammas:
            st = cli(binary, "stability", *m, *cell, "--gamma", gamma)
            row = dict(gamma=gamma, regime=st["regime"], state=st["state"], k_c=st.get("k_c"),
                       critical_length=st.get("critical_length"), lowest_wavenumber=st.get("lowest_wavenumber"),
                       onset_frequency_dem=(st["onset_frequency"] / u["time_unit"]
                                            if st.get("onset_frequency") else None),
                       gdot_stationary_dem=(st["gdot"] * u["rate_unit"] if st.get("gdot") is not None else None))
            d = tmp / f"{law}_{gamma}"
            initial = "jammed" if st["state"] == "jammed" else "flow"  # the model's stable state there
            run = cli(binary, "integrate", *m, *cell, "--gamma", gamma, "--t-end", MODEL_T_END, "--points", POINTS,
                      "--output-interval", 0.1, "--field-every", 0, "--initial", initial, "--output", d, "--force")
            if run["status"] != "completed":
                row.update(run_status=run["status"])
            else:
                sp = cli(binary, "spectrum", d / "time_series.csv", "--t-min", MODEL_TRANSIENT)
                ts = read_csv(d / "time_series.csv")
                keep = ts["t"] > MODEL_TRANSIENT
                mean, std = float(ts["mean_gdot"][keep].mean()), float(ts["mean_gdot"][keep].std())
                # (model units: a jammed or steady run's rounding noise reaches 5e-8, the
                # oscillating runs here have std >= 2.6e-3)
                row.update(oscillating=bool(std > max(1e-3 * abs(mean), 1e-6)),
                           mean_gdot_dem=mean * u["rate_unit"],
                           std_gdot_dem=float(ts["mean_gdot"][keep].std()) * u["rate_unit"],
                           omega_peak_dem=(sp["omega_peak"] / u["time_unit"] if sp.get("omega_peak") else None),
                           fundamental_dem=(sp["fundamental"] / u["time_unit"] if sp.get("fundamental") else None))
                if not row["oscillating"]:  # steady: a "peak" of rounding noise is no frequency
                    row.update(omega_peak_dem=None, fundamental_dem=None)
                if gamma == gammas[1]:
                    spectrum_table(binary, d / "time_series.csv", MODEL_TRANSIENT, u["time_unit"], u["rate_unit"],
                                   tmp / f"sp_{law}", data / f"spectrum_model_{law}_{g['name']}.csv")
            if gamma == gammas[1]:
                cl = cli(binary, "classify", *m, *cell, "--gamma", gamma, "--points", POINTS, "--t-max", 1000,
                         "--t-min", 500, "--initial", initial)
                row.update(classify=cl["class"], classify_omega_dem=(cl["omega_peak"] / u["time_unit"]
                                                                     if cl.get("omega_peak") else None))
            rows.append(row)
        out["laws"][law] = rows
    return out


def spectrum_table(binary, path, t_min, time_unit, rate_unit, out, table):
    """Welch spectrum of a series, converted to DEM units, into TABLE (omega, c)."""
    cli(binary, "spectrum", path, "--t-min", t_min, "--method", "welch", "--segment-length", 2048, "--output", out)
    s = read_csv(out / "spectrum.csv")
    keep = s["omega"] > 0
    write_table(table, dict(omega=s["omega"][keep] / time_unit, c=s["c"][keep] * rate_unit**2 * time_unit),
                [f"Welch spectrum of {path.parent.name} in DEM units (rheochaos spectrum --method welch)"])


def block_peaks(binary, t, x, omega0, blocks, tmp, tag):
    """The periodogram peak of each of BLOCKS consecutive blocks within [omega0/2, 2 omega0]
    (`rheochaos spectrum`, Hann, linear detrend: its refined peak where it lists one there, else
    the grid's maximum in the band): shared when every block's lies within its
    resolution 2 pi/T_block of omega0; the error is their spread / sqrt(blocks), at least 0.02
    of the window's resolution (as analysis::series_statistics)."""
    n = len(t) // blocks
    found = []
    for b in range(blocks):
        f = tmp / f"block_{tag}_{b}.csv"
        write_table(f, dict(t=t[b * n:(b + 1) * n], x=x[b * n:(b + 1) * n]), [f"block {b}"], digits=10)
        j = cli(binary, "spectrum", f, "--column", "x", "--detrend", "linear", "--output", tmp / f"block_{tag}_{b}")
        peaks = [q for q in j.get("peaks") or [] if omega0 / 2 <= q["omega"] <= 2 * omega0]
        if peaks:  # the library's refined peak (prominence >= 10 over the background)
            found.append(float(max(peaks, key=lambda q: q["c"])["omega"]))
            continue
        sp = read_csv(tmp / f"block_{tag}_{b}" / "spectrum.csv")  # else the grid's maximum in the band
        band = (sp["omega"] >= omega0 / 2) & (sp["omega"] <= 2 * omega0)
        if band.any():
            found.append(float(sp["omega"][band][np.argmax(sp["c"][band])]))
    resolution = 2 * math.pi / (t[n - 1] - t[0])
    omegas = np.array(found)
    shared = len(found) == blocks and bool(np.all(np.abs(omegas - omega0) <= resolution))
    floor = 0.02 * 2 * math.pi / (t[-1] - t[0])
    err = max(float(omegas.std(ddof=1)) / math.sqrt(blocks), floor) if len(found) > 1 else None
    return dict(omega_window=omega0, block_omegas=found, block_resolution=resolution, shared=shared,
                omega_mean=float(omegas.mean()) if found else None, omega_err=err)


def dem_analysis(binary, rc, fit, name, g, data, gamma, tmp):
    path = data / f"rate_{name}.csv"
    s = read_csv(path)
    t_start = TRANSIENT * float(s["t"][-1])
    keep = s["t"] > t_start
    res = dict(t_start=t_start, t_end=float(s["t"][-1]), mean_gdot=float(s["mean_gdot"][keep].mean()),
               std_gdot=float(s["mean_gdot"][keep].std()))
    if keep.sum() < 200:
        res["why"] = "too short after the transient for spectra"
        return res
    sp = cli(binary, "spectrum", path, "--t-min", t_start, "--method", "welch", "--detrend", "linear",
             "--output", tmp / f"dem_{name}")
    res["welch"] = {k: sp.get(k) for k in ("omega_peak", "fundamental", "peaks", "background", "resolution",
                                          "segments", "sampling_warning")}
    res["welch"]["peaks"] = (sp.get("peaks") or [])[:5]
    w = read_csv(tmp / f"dem_{name}" / "spectrum.csv")
    pos = w["omega"] > 0
    sx = cli(binary, "spectrum", path, "--column", "sigma_xy", "--t-min", t_start, "--method", "welch",
             "--detrend", "linear", "--output", tmp / f"dem_sxy_{name}")
    ws = read_csv(tmp / f"dem_sxy_{name}" / "spectrum.csv")
    write_table(data / f"spectrum_dem_{name}.csv", dict(omega=w["omega"][pos], c=w["c"][pos], c_sigma_xy=ws["c"][pos]),
                [f"Welch spectra of rate_{name}.csv (mean_gdot: c, sigma_xy: c_sigma_xy) after t = {t_start:g}",
                 "(rheochaos spectrum --method welch --detrend linear)"])
    res["welch_sigma_xy"] = {k: sx.get(k) for k in ("omega_peak", "resolution", "segments")}
    res["welch_sigma_xy"]["peaks"] = (sx.get("peaks") or [])[:5]
    res["blocks"] = {}
    for column, spec, table in (("mean_gdot", sp, w), ("sigma_xy", sx, ws)):
        # the listed peak (prominence >= 10 over the fitted background), else the Welch maximum
        # (a broad maximum at the background's knee is no listed peak but may still be shared)
        top = int(np.argmax(table["c"][pos]))
        if not spec.get("omega_peak") and top <= 1:
            continue  # the spectrum falls from its lowest frequencies: no maximum to test
        omega0 = spec.get("omega_peak") or float(table["omega"][pos][top])
        res["blocks"][column] = block_peaks(binary, s["t"][keep], s[column][keep], omega0, 4, tmp, f"{name}_{column}")
        res["blocks"][column]["listed_peak"] = bool(spec.get("omega_peak"))
    # batch statistics (series_statistics via fit gamma --from statistics), in model units
    u = rc.model_units(fit["b"], fit["c"], density=g["density"])
    model_file = tmp / f"model_units_{name}.csv"
    write_table(model_file, dict(t=s["t"][keep] / u["time_unit"], mean_gdot=s["mean_gdot"][keep] / u["rate_unit"]),
                [f"{name} in model units"], digits=12)
    cell = ["--phi", g["phi"], "--sigma", g["sigma"] / u["stress_unit"], "--bc", "plate",
            "--length", g["gap"] / u["length_unit"], "--plate-mass", g["wall_mass_per_length"] / u["plate_mass_unit"]]
    fits = {}
    for law in ("law", "own_a"):  # the data's statistics are the same; the Gamma they imply is not
        out = subprocess.run([binary, "fit", "gamma", str(model_file), "--from", "statistics", "--json",
                              *map(str, model_args(law, g["phi"], fit)), *map(str, cell), "--points", str(POINTS),
                              "--gamma-min", "1e-3", "--gamma-max", "0.3", "--scan-points", "9"],
                             capture_output=True, text=True)
        j = json.loads(out.stdout) if out.stdout.strip() else dict(error=out.stderr.strip())
        stats = {}
        for st in j.get("statistics", []):
            scale = u["rate_unit"] if st["name"] != "omega_peak" else 1.0 / u["time_unit"]
            stats[st["name"]] = dict(data=st["data"] * scale, data_err=st["data_err"] * scale,
                                     model=st["model"] * scale if st["model"] is not None else None, pull=st["pull"])
        fits[law] = dict(gamma=j.get("gamma"), gamma_err=j.get("gamma_err"), chi2_dof=j.get("chi2_dof"),
                         converged=j.get("converged"), warnings=j.get("warnings"), statistics=stats,
                         error=j.get("error"))
    res["statistics_fit"] = fits
    first = next(iter(fits.values()))["statistics"]
    res["omega_blocks"] = first.get("omega_peak")  # None: the blocks share no peak
    return res


def figure(data, result):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = list(result["runs"])
    rows = (len(names) + 1) // 2
    fig = plt.figure(figsize=(10, 6 + 3.2 * rows))
    grid = fig.add_gridspec(2 + rows, 2, height_ratios=[1.3, 0.8] + [1] * rows)
    ax = fig.add_subplot(grid[0, :])
    for i, name in enumerate(names):
        s = read_csv(data / f"rate_{name}.csv")
        ax.plot(s["t"], s["mean_gdot"], lw=0.7, color=f"C{i}", label=name.replace("osc_", ""))
        for law, style in (("law", "--"), ("own_a", ":")):
            row = result["runs"][name]["model"]["laws"][law][1]
            if row.get("mean_gdot_dem", 0) > 1e-9:
                ax.axhline(row["mean_gdot_dem"], color=f"C{i}", ls=style, lw=0.8)
        ax.axvline(result["runs"][name]["dem"]["t_start"], color=f"C{i}", lw=0.5, alpha=0.5)
    ax.set_yscale("log")
    ax.set_xlabel("t (DEM units)")
    ax.set_ylabel(r"$\dot\gamma$ = wall velocity / L")
    ax.legend(fontsize=7)
    ax.set_title("DEM, wall-driven stress control (means over 10 time units); model's mean rate: "
                 "fit B's law (--), own a (:); thin: start of the analysed window", fontsize=8)
    ax = fig.add_subplot(grid[1, :])
    for i, name in enumerate(names):
        if result["runs"][name]["geometry"]["t_end"] > 40000:  # the long run's bulk stress
            s = read_csv(data / f"rate_{name}.csv")
            keep = s["t"] > result["runs"][name]["dem"]["t_start"] - 10000
            ax.plot(s["t"][keep], s["sigma_xy"][keep], lw=0.6, color=f"C{i}", label=name.replace("osc_", ""))
            ax.axhline(result["runs"][name]["geometry"]["sigma"], color=f"C{i}", ls="--", lw=0.6)
    ax.set_xlabel("t (DEM units)")
    ax.set_ylabel(r"bulk $\sigma_{xy}$")
    ax.legend(fontsize=7)
    ax.set_title(r"the long run's bulk $\sigma_{xy}$ (--: $\sigma_0$)", fontsize=8)
    for i, name in enumerate(names):
        ax = fig.add_subplot(grid[2 + i // 2, i % 2])
        r = result["runs"][name]
        color = f"C{i}"
        path = data / f"spectrum_dem_{name}.csv"
        if path.is_file():
            sp = read_csv(path)
            var = r["dem"]["std_gdot"] ** 2
            ax.loglog(sp["omega"], sp["c"] / var, color=color, lw=1.0, label=r"DEM $\dot\gamma$")
            ax.loglog(sp["omega"], sp["c_sigma_xy"] / np.trapz(sp["c_sigma_xy"], sp["omega"]) * math.pi,
                      color="k", lw=0.6, alpha=0.6, label=r"DEM $\sigma_{xy}$")
        for law, style, c2 in (("law", "--", "C7"), ("own_a", ":", "C3"), ("matched_a", "-.", "C2")):
            rows_ = r["model"]["laws"][law]
            row = rows_[1]
            path = data / f"spectrum_model_{law}_{name}.csv"
            if path.is_file() and row.get("oscillating"):  # a steady model's spectrum is rounding noise
                msp = read_csv(path)
                ax.loglog(msp["omega"], msp["c"] / row["std_gdot_dem"] ** 2, color=c2, lw=0.8, ls=style,
                          label=f"model ({law}), {row.get('classify')}")
            om = [x.get("omega_peak_dem") for x in rows_ if x.get("omega_peak_dem")]
            if row.get("omega_peak_dem") and om:
                ax.axvspan(min(om), max(om), color=c2, alpha=0.25)
        b = r["dem"].get("blocks", {}).get("sigma_xy") or {}
        if b.get("omega_err") and b.get("omega_mean"):
            ax.axvspan(b["omega_mean"] - b["omega_err"], b["omega_mean"] + b["omega_err"], color=color, alpha=0.2)
        ax.set_ylim(1e-2, 1e6)
        ax.set_xlim(1e-4, 0.4)
        ax.set_xlabel(r"$\omega$ (DEM units)")
        ax.set_ylabel(r"$C(\omega)$ / variance")
        ax.set_title(name.replace("osc_", "") + ": " + ", ".join(
            f"{law} {r['model']['laws'][law][1]['regime']}" for law in LAWS), fontsize=6)
        ax.legend(fontsize=6)
    fig.suptitle("DEM vs model (same cell, Gamma = 0.0110 +- 0.0013): shaded = model's peak over Gamma +- err, "
                 "DEM block mean +- err", fontsize=8)
    fig.tight_layout(rect=(0, 0, 1, 0.985))
    fig.savefig(data / "oscillation.png", dpi=80)


def fmt(x, digits=2):
    return "—" if x is None else f"{x:.{digits}e}"


def summary(result):
    """The comparison as a Markdown table (oscillation.txt)."""
    lines = ["| run (φ, σ, N, t) | DEM ⟨γ̇⟩, std (window) | DEM Welch peak ω (γ̇; σ_xy) | blocks: ω ± err (of γ̇, σ_xy where a maximum exists) |"
             " model, fit B's law | model, own a | model, a matched to the DEM's ⟨γ̇⟩ |",
             "|---|---|---|---|---|---|---|"]
    for name, r in result["runs"].items():
        g, d, m = r["geometry"], r["dem"], r["model"]
        w, ws, bl = d.get("welch", {}), d.get("welch_sigma_xy", {}), d.get("blocks", {})
        blocks = "; ".join(
            f"{column} {fmt(b['omega_mean'])} ± {fmt(b['omega_err'], 1)} ({'shared' if b['shared'] else 'not shared'}"
            f"{'' if b['listed_peak'] else ', around the maximum ' + fmt(b['omega_window'])})"
            for column, b in (("γ̇", bl.get("mean_gdot")), ("σ_xy", bl.get("sigma_xy"))) if b) or "—"
        cells = []
        for law in LAWS:
            rows = m["laws"][law]
            mid = rows[1]
            text = f"{mid['regime']}, {mid.get('classify')}, ⟨γ̇⟩ {fmt(mid.get('mean_gdot_dem'))}"
            om = [x.get("omega_peak_dem") for x in rows]
            if mid.get("omega_peak_dem"):
                text += f", ω {fmt(om[1])} [{fmt(om[0])}, {fmt(om[2])}]"
            cells.append(text)
        seed = f", seed {name.rsplit('_seed', 1)[1]}" if "_seed" in name else ""
        lines.append(f"| {g['phi']}, {g['sigma']:g}, {g['particles']}, {g['t_end']:.0f}{seed} | {fmt(d['mean_gdot'])}, "
                     f"{fmt(d['std_gdot'])} ({d['t_start']:.0f}–{d['t_end']:.0f}) | {fmt(w.get('omega_peak'))}; "
                     f"{fmt(ws.get('omega_peak'))} | {blocks} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--data", required=True, type=Path)
    p.add_argument("--runs", type=Path)
    p.add_argument("--bin", default="build/bin/rheochaos")
    args = p.parse_args()
    binary = str(Path(args.bin).resolve())
    sys.path.insert(0, str(Path(binary).parent.parent / "python"))
    import rheochaos as rc

    args.data.mkdir(parents=True, exist_ok=True)
    if args.runs:
        collect(args.runs, args.data)
    fit = json.loads((FIT / "fit.json").read_text())
    gl = json.loads(GAMMA_FILE.read_text())["gamma"]
    gammas = [gl["lo"], gl["value"], gl["hi"]]
    geometry = json.loads((args.data / "runs.json").read_text())
    result = dict(gamma=gl, runs={})
    with tempfile.TemporaryDirectory() as t:
        tmp = Path(t)
        for name, g in geometry.items():
            g["name"] = name
            dem = dem_analysis(binary, rc, fit, name, g, args.data, gl, tmp)
            result["runs"][name] = dict(geometry=g, dem=dem, model=model_prediction(
                binary, rc, fit, g, gammas, args.data, tmp, dem["mean_gdot"]))
            print(f"{name}: done", file=sys.stderr)
    (args.data / "oscillation.json").write_text(json.dumps(result, indent=1, default=float) + "\n")
    (args.data / "oscillation.txt").write_text(summary(result))
    figure(args.data, result)


if __name__ == "__main__":
    main()
