#!/usr/bin/python3
"""Gamma from DEM stress steps and the oscillation frequency it predicts (issue 10).

    scripts/dem_gamma_analyse.py DATA RUNS [--rheochaos BIN] [--bootstrap 100]

DATA is data/dem_fit (reads DATA/fit_constrained/fit.json: fit B's a(phi), b, c in DEM units;
writes DATA/gamma/), RUNS holds the runs of scripts/dem_gamma_loop.sh (step_{up,down}_N*_seed*,
long_phi*_N*_sigma*). Without RUNS' step runs the seed tables already in DATA/gamma are used,
so `DATA DATA/gamma` redoes the fits, predictions and figure from the shipped data alone.

The experiment and its model (DEM units throughout; Gamma is a strain):
- the DEM's stress control is a Lees-Edwards cell whose rate follows
  d(rate)/dt = (sigma0(t) - sigma_xy)/tau_f and carries the velocity profile affinely, so the
  cell's mean rate has no material inertia, only tau_f. The model's `plate` boundary with a
  thin layer (L = 0.05, plate mass tau_f/L) is exactly that: d<gdot>/dt = (sigma0 - sigma)/(M L)
  with the layer homogeneous (its diffusion time L^2 = 2.5e-3 is far below every other time).
- linear modes of that cell: m W^2 + (r g' + 1/tau_f) W + r/tau_f = 0 (r = g/Gamma,
  m = d gdot0/d sigma, g' = d gdot/d sigma): the model's dispersion relation at k^2 = 1/tau_f,
  which `rheochaos stability --bc plate` gives as the lowest allowed k. Modes inside the
  periodic cell (k = 2 pi n/L_y, density rho: k^2/rho in the PDE with rho = 1) are listed too.

What it does: per step case (N, feedback time, up/down) the seed table and mean, `fit gamma`
at the nominal stresses and at the stresses where fit B's g equals the DEM's stationary rates
before and after the step, a bootstrap over seeds, the response's extrema and recovery time;
Gamma combined over the feedback-time-0.5 cases; per long run the Welch spectrum of its
flowing window, the model cell's modes (stability), its linear noise response |H|^2 and an
integration (integrate --bc plate); gamma_loop.json and gamma_loop.png.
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

PHI = 0.805
SIGMA_LO, SIGMA_HI = 0.007, 0.0095
T_STEP, T_AFTER = 300.0, 200.0
TAU_STEP, TAU_LONG = 0.5, 2.0
LAYER = 0.05  # the model's thin layer (DEM length units)
RADII2 = 0.18375  # <r^2> of the DEM's disks (diameters 0.7, 0.8, 0.9, 1)
STANDARD = ["t", "mean_gdot", "wall_velocity", "sigma_min", "sigma_max", "gdot_min", "gdot_max",
            "steps", "rhs_evals", "jac_evals"]


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def series(path, column="mean_gdot"):
    rows = read_csv(path)
    return np.array([float(r["t"]) for r in rows]), np.array([float(r[column]) for r in rows])


def run(cmd):
    out = subprocess.run(cmd, capture_output=True, text=True)
    if out.returncode not in (0, 1):
        sys.exit(f"failed ({out.returncode}): {' '.join(cmd)}\n{out.stderr}")
    return out


def bins():
    """Bin edges after the step: every sample (0.2) up to 20, then 1 time unit."""
    fine = np.arange(0.0, 20.0 + 1e-9, 0.2)
    coarse = np.arange(21.0, T_AFTER + 1e-9, 1.0)
    return np.concatenate([fine, coarse])


def binned_seed(path):
    t, g = series(path)
    tau = np.round((t - T_STEP) / 0.2) * 0.2  # the DEM's clock drifts by ~1e-11
    edges = bins()
    out = []
    for lo, hi in zip(edges[:-1], edges[1:]):
        m = (tau > lo + 1e-9) & (tau <= hi + 1e-9)
        out.append(g[m].mean())
    pre = g[(tau > -200 + 1e-9) & (tau <= 1e-9)].mean()  # the last 200 time units before
    centres = np.where(edges[1:] <= 20.0 + 1e-9, edges[1:], 0.5 * (edges[:-1] + edges[1:]))
    return centres, np.array(out), pre


def write_mean(path, t, matrix, extra_comment="", err=None):
    """The seed mean and its standard error (or the given errors: a bootstrap resample keeps
    the full sample's weights, since a resample of few seeds can repeat one seed throughout)."""
    mean = matrix.mean(axis=0)
    if err is None:
        err = matrix.std(axis=0, ddof=1) / math.sqrt(matrix.shape[0])
    with open(path, "w") as f:
        f.write(f"# seed-averaged DEM stress step (dem_gamma_analyse.py): {matrix.shape[0]} seeds{extra_comment}\n")
        f.write(",".join(STANDARD + ["mean_gdot_err"]) + "\n")
        for ti, m, e in zip(t, mean, err):
            f.write(f"{ti:.6g},{m:.6g}," + ",".join(["nan"] * 8) + f",{e:.4g}\n")


def flow_curve(a, b, c, sigma):
    return a * math.sqrt(sigma) - b * sigma + c * sigma * sigma


def matched_sigma(a, b, c, rate, lo=2e-3, hi=5e-2):
    """The stress on the plastic branch (g increasing on [lo, hi]) where the model's g = rate."""
    if not flow_curve(a, b, c, lo) < rate < flow_curve(a, b, c, hi):
        return None
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if flow_curve(a, b, c, mid) < rate else (lo, mid)
    return 0.5 * (lo + hi)


def fit_gamma(bin_, path, a, b, c, s0, s1, tau=TAU_STEP):
    cmd = [bin_, "fit", "gamma", str(path), "--json", "--phi", str(PHI), "--a", repr(a), "--b", repr(b),
           "--c", repr(c), "--bc", "plate", "--length", str(LAYER), "--plate-mass", repr(tau / LAYER),
           "--points", "9", "--sigma-before", str(s0), "--sigma", str(s1), "--gamma-min", "1e-4",
           "--gamma-max", "10"]
    out = run(cmd)
    j = json.loads(out.stdout)
    j["command"] = " ".join(cmd[1:])
    return j


def stability(bin_, phi, a, b, c, sigma, gamma, k=None, tau=TAU_LONG):
    cmd = [bin_, "stability", "--json", "--phi", str(phi), "--a", repr(a), "--b", repr(b), "--c", repr(c),
           "--sigma", repr(sigma), "--gamma", repr(gamma), "--bc", "plate", "--length", str(LAYER),
           "--plate-mass", repr(tau / LAYER)]
    if k is not None:
        cmd += ["--k", repr(k)]
    return json.loads(run(cmd).stdout)


def modes(bin_, phi, a, b, c, sigma, gamma, n_particles, tau):
    """The feedback cell's homogeneous mode (k^2 = 1/tau_f) and the periodic cell's first
    internal mode (k = 2 pi/L_y, k^2/rho), each as (growth, frequency) of both branches."""
    base = stability(bin_, phi, a, b, c, sigma, gamma, tau=tau)
    rho = phi / (math.pi * RADII2)
    ly = math.sqrt(n_particles / rho)
    out = {"gdot": base["gdot"], "dgdot_dsigma": base["dgdot_dsigma"], "L_y": ly, "density": rho,
           "sigma": sigma, "gamma_onset_homogeneous": base["gdot"] * abs(base["dgdot_dsigma"]) * tau
           if base["dgdot_dsigma"] < 0 else None}
    for name, k in (("homogeneous", base["lowest_wavenumber"]), ("internal", 2 * math.pi / ly / math.sqrt(rho))):
        s = stability(bin_, phi, a, b, c, sigma, gamma, k=k, tau=tau)
        out[name] = {"k": k, "omega": s["omega"], "onset_frequency": s.get("onset_frequency")}
    return out


def features(t, y, sign):
    """First extremum in the step's direction (t <= 6), then the opposite one (5 < t <= 40),
    the late level (t > 100) and the time after that second extremum at which the deviation
    from the late level has fallen to 1/e of its value there."""
    late = y[t > 100].mean()
    first = np.nonzero(t <= 6)[0]
    i1 = first[np.argmax(sign * y[first])]
    second = np.nonzero((t > 5) & (t <= 40))[0]
    i2 = second[np.argmin(sign * y[second])]
    dev = y[i2] - late
    after = np.nonzero((t > t[i2]) & (np.abs(y - late) < abs(dev) / math.e))[0]
    recovery = float(t[after[0]] - t[i2]) if len(after) else float("nan")
    return [float(t[i1]), float(y[i1]), float(t[i2]), float(y[i2]), float(late), recovery]


def response_features(t, matrix, sign, rng, resamples=200):
    """features() of the seed mean, with bootstrap standard errors over the seeds."""
    names = ["t_first", "rate_first", "t_second", "rate_second", "rate_late", "recovery_time"]
    value = features(t, matrix.mean(axis=0), sign)
    boot = np.array([features(t, matrix[rng.integers(0, len(matrix), len(matrix))].mean(axis=0), sign)
                     for _ in range(resamples)])
    return {k: {"value": v, "err": float(np.nanstd(boot[:, i], ddof=1))} for i, (k, v) in enumerate(zip(names, value))}


def model_spectrum(a, b, c, sigma, gamma, tau, omega):
    """|H(w)|^2 of the linearised feedback cell with white noise in the measured stress
    (tau d gdot/dt = sigma0 - sigma - xi; sigma from gdot + w = gdot0(sigma);
    dw/dt = -(g/Gamma)(w - b sigma)): H = -1/(i w tau + 1/m + (r b/m^2)/(i w + r g'/m)),
    r = g/Gamma, m = d gdot0/d sigma, g' = m - b. Up to the noise strength."""
    g = flow_curve(a, b, c, sigma)
    m = a / (2 * math.sqrt(sigma)) + 2 * c * sigma
    r = g / gamma
    iw = 1j * omega
    h = -1 / (iw * tau + 1 / m + (r * b / m ** 2) / (iw + r * (m - b) / m))
    return np.abs(h) ** 2


def integrate_cell(bin_, phi, a, b, c, sigma, gamma, tau, t_end=20000.0):
    """The model's feedback cell integrated from stationary flow with the default random
    perturbation: mean and std of <gdot> over the second half (steady: std ~ 0)."""
    with tempfile.TemporaryDirectory() as tmp:
        cmd = [bin_, "integrate", "--json", "--phi", str(phi), "--a", repr(a), "--b", repr(b), "--c", repr(c),
               "--sigma", repr(sigma), "--gamma", repr(gamma), "--bc", "plate", "--length", str(LAYER),
               "--plate-mass", repr(tau / LAYER), "--points", "9", "--t-end", repr(t_end), "--output", tmp]
        j = json.loads(run(cmd).stdout)
    return {"mean_gdot": j["mean_gdot"], "std_gdot": j["std_gdot"], "status": j["status"],
            "command": " ".join(cmd[1:-2])}


def half_power(omega, power, reference):
    """The lowest frequency above `reference` where the power falls to half its mean below it."""
    low = power[(omega > 0) & (omega <= reference)].mean()
    above = np.nonzero((omega > reference) & (power < 0.5 * low))[0]
    return float(omega[above[0]]) if len(above) else None


def flowing_window(t, g, t_min=1000.0):
    """From t_min to the first time the DEM comes to rest (|rate| < 1e-6) minus 500."""
    rest = np.nonzero((t > t_min) & (np.abs(g) < 1e-6))[0]
    t_end = t[rest[0]] - 500.0 if len(rest) else t[-1]
    return t_min, t_end


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("data")
    ap.add_argument("runs")
    ap.add_argument("--rheochaos", default="build/bin/rheochaos")
    ap.add_argument("--bootstrap", type=int, default=100)
    o = ap.parse_args()
    data, runs = Path(o.data), Path(o.runs)
    out = data / "gamma"
    out.mkdir(exist_ok=True)
    fb = json.load(open(data / "fit_constrained" / "fit.json"))
    a_of = dict(zip(fb["phi"], fb["a"]))
    b, c = fb["b"], fb["c"]
    a = a_of[PHI]
    result = {"model": {"source": "data/dem_fit/fit_constrained (fit B)", "phi": PHI, "a": a, "b": b, "c": c,
                        "gdot_lo": None, "gdot_hi": None}}
    rng = np.random.default_rng(1)

    # 1. Seed tables and means.
    cases = []
    for n, tau in ((1000, TAU_STEP), (4000, TAU_STEP), (1000, 2.0)):
        suffix = "" if tau == TAU_STEP else f"_feedback{tau:g}"
        for direction, s0, s1 in (("up", SIGMA_LO, SIGMA_HI), ("down", SIGMA_HI, SIGMA_LO)):
            seeds_csv = out / f"step_{direction}_N{n}{suffix}_seeds.csv"
            paths = sorted(runs.glob(f"step_{direction}_N{n}{suffix}_seed*/time_series.csv"),
                           key=lambda p: int(p.parent.name.split("seed")[1]))
            if paths:
                rows, pres = [], []
                for p in paths:
                    t, g, pre = binned_seed(p)
                    rows.append(g)
                    pres.append(pre)
                with open(seeds_csv, "w") as f:
                    f.write(f"# DEM stress step phi {PHI}, N {n}, sigma {s0} -> {s1} at t = {T_STEP}, feedback time "
                            f"{tau:g}; rate per seed (bin means; t since the step, bin ends below 20, centres above);"
                            f" row 'pre': mean over the 200 time units before the step\n")
                    f.write("t," + ",".join(p.parent.name.split("_")[-1] for p in paths) + "\n")
                    f.write("pre," + ",".join(f"{v:.4g}" for v in pres) + "\n")
                    for i, ti in enumerate(t):
                        f.write(f"{ti:.6g}," + ",".join(f"{r[i]:.4g}" for r in rows) + "\n")
            if not seeds_csv.exists():
                continue
            tab = read_csv(seeds_csv)
            names = [k for k in tab[0] if k != "t"]
            pre = np.array([float(tab[0][k]) for k in names])
            t = np.array([float(r["t"]) for r in tab[1:]])
            matrix = np.array([[float(r[k]) for r in tab[1:]] for k in names])
            mean_csv = out / f"step_{direction}_N{n}{suffix}.csv"
            write_mean(mean_csv, t, matrix, f", phi {PHI}, N {n}, sigma {s0} -> {s1}, feedback time {tau:g}")
            fit = fit_gamma(o.rheochaos, mean_csv, a, b, c, s0, s1, tau)  # as the flow-curve fit has it
            late = t > 100
            before, after = float(pre.mean()), float(matrix[:, late].mean())
            m0, m1 = matched_sigma(a, b, c, before), matched_sigma(a, b, c, after)
            matched = fit_gamma(o.rheochaos, mean_csv, a, b, c, m0, m1, tau)
            full_err = matrix.std(axis=0, ddof=1) / math.sqrt(matrix.shape[0])
            boot = []
            with tempfile.TemporaryDirectory() as tmp:
                for _ in range(o.bootstrap):
                    pick = rng.integers(0, len(names), len(names))
                    write_mean(Path(tmp) / "b.csv", t, matrix[pick], err=full_err)
                    b0 = matched_sigma(a, b, c, float(pre[pick].mean()))
                    b1 = matched_sigma(a, b, c, float(matrix[pick][:, late].mean()))
                    boot.append(fit_gamma(o.rheochaos, Path(tmp) / "b.csv", a, b, c, b0, b1, tau)["gamma"])
            boot = np.array(boot)
            lg = np.log(boot)
            case = {"n": n, "feedback_time": tau, "direction": direction, "sigma_before": s0, "sigma_after": s1, "seeds": len(names),
                    "rate_before_dem": before, "rate_before_dem_err": float(pre.std(ddof=1) / math.sqrt(len(pre))),
                    "rate_after_dem": after,
                    "rate_after_dem_err": float(matrix[:, late].mean(axis=1).std(ddof=1) / math.sqrt(len(names))),
                    "rate_before_model": flow_curve(a, b, c, s0), "rate_after_model": flow_curve(a, b, c, s1),
                    "as_is": {"gamma": fit["gamma"], "gamma_err": fit["gamma_err"], "at_bound": fit.get("gamma_at_bound"),
                              "profile": [fit["gamma_profile_lo"], fit["gamma_profile_hi"]], "chi2_dof": fit["chi2_dof"],
                              "converged": fit["converged"], "warnings": fit["warnings"], "command": fit["command"]},
                    "matched_sigma": [m0, m1],
                    "gamma": matched["gamma"], "gamma_err_covariance": matched["gamma_err"],
                    "gamma_at_bound": matched.get("gamma_at_bound"),
                    "gamma_profile": [matched["gamma_profile_lo"], matched["gamma_profile_hi"]],
                    "chi2_dof": matched["chi2_dof"], "converged": matched["converged"], "warnings": matched["warnings"],
                    "bootstrap": {"resamples": len(boot), "median": float(np.median(boot)),
                                  "p16": float(np.percentile(boot, 16)), "p84": float(np.percentile(boot, 84)),
                                  "ln_std": float(lg.std(ddof=1)),
                                  "at_floor": int(np.sum(boot <= 1.0001e-4))},
                    "command": matched["command"]}
            with open(out / f"fit_{direction}_N{n}{suffix}.csv", "w") as f:
                f.write("t,gdot,gdot_err,gdot_model_as_is,gdot_model_matched\n")
                for ti, gi, ei, mi, mm in zip(fit["t"], matrix.mean(axis=0), matrix.std(axis=0, ddof=1) / math.sqrt(len(names)),
                                              fit["gdot_model"], matched["gdot_model"]):
                    f.write(f"{ti:.6g},{gi:.5g},{ei:.4g},{mi:.6g},{mm:.6g}\n")
            print(f"N {n} tau_f {tau:g} {direction}: as is Gamma = {fit['gamma']:.4g} chi2/dof {fit['chi2_dof']:.3g}; matched sigma "
                  f"{m0:.5g} -> {m1:.5g}: Gamma = {matched['gamma']:.4g} (profile {matched['gamma_profile_lo']}, "
                  f"{matched['gamma_profile_hi']}), chi2/dof {matched['chi2_dof']:.3g}; bootstrap median "
                  f"{np.median(boot):.4g} [{np.percentile(boot, 16):.4g}, {np.percentile(boot, 84):.4g}]", flush=True)
            case["response_features"] = response_features(t, matrix, 1 if direction == "up" else -1, rng)
            case["model_modes"] = {label: stability(o.rheochaos, PHI, a, b, c, m1, gv, k=1 / math.sqrt(tau), tau=tau)["omega"]
                                   for label, gv in (("gamma", matched["gamma"]),)}
            print(f"  features {case['response_features']}; model modes {case['model_modes']}", flush=True)
            cases.append(case)
    result["steps"] = cases
    result["model"]["gdot_lo"] = flow_curve(a, b, c, SIGMA_LO)
    result["model"]["gdot_hi"] = flow_curve(a, b, c, SIGMA_HI)

    # 2. Gamma: the bootstrap-weighted mean of ln Gamma over the cases whose fit is not at the
    # floor (nor more than 5 % of their resamples), feedback time 0.5; the feedback time 2 steps
    # are the check that Gamma does not depend on the apparatus.
    use = [k for k in cases if k["feedback_time"] == TAU_STEP and not k["gamma_at_bound"]
           and k["bootstrap"]["at_floor"] <= 0.05 * k["bootstrap"]["resamples"]]
    if use:
        w = np.array([1 / k["bootstrap"]["ln_std"] ** 2 for k in use])
        x = np.array([math.log(k["gamma"]) for k in use])
        mean = float((w * x).sum() / w.sum())
        err = float(1 / math.sqrt(w.sum()))
        chi2 = float((w * (x - mean) ** 2).sum())
        result["gamma"] = {"value": math.exp(mean), "ln_err": err, "lo": math.exp(mean - err), "hi": math.exp(mean + err),
                           "cases": [f"{k['direction']} N {k['n']} tau_f {k['feedback_time']:g}" for k in use], "chi2": chi2, "dof": len(use) - 1}
    gamma = result.get("gamma", {}).get("value")

    # 3. Long runs: spectra of the DEM in their flowing window, and the model's modes.
    longs = []
    for path in sorted(runs.glob("long_phi*_N*_sigma*/time_series.csv")) or sorted(out.glob("long_*_rate.csv")):
        name = path.parent.name if path.name == "time_series.csv" else path.name.replace("_rate.csv", "")
        parts = name.split("_")
        phi, n, sigma = float(parts[1][3:]), int(parts[2][1:]), float(parts[3][5:])
        tau, seed = TAU_LONG, 1
        for part in parts[4:]:
            if part.startswith("feedback"):
                tau = float(part[8:])
            elif part.startswith("seed"):
                seed = int(part[4:])
        t, g = series(path)
        if path.name == "time_series.csv":
            every = max(1, int(round(1.0 / (t[1] - t[0]))))  # keep a sample per time unit
            t, g = t[::every], g[::every]
            with open(out / f"{name}_rate.csv", "w") as f:
                f.write(f"# DEM long stress-controlled run phi {phi} N {n} sigma {sigma}, feedback time {tau}, seed {seed}\n")
                f.write("t,mean_gdot\n")
                for ti, gi in zip(t, g):
                    f.write(f"{ti:.6g},{gi:.4g}\n")
            t, g = series(out / f"{name}_rate.csv")  # what the shipped data reproduce
        t0, t1 = flowing_window(t, g)
        m = (t >= t0) & (t <= t1)
        with tempfile.TemporaryDirectory() as tmp:
            cut = Path(tmp) / "cut.csv"
            with open(cut, "w") as f:
                f.write("t,mean_gdot\n")
                for ti, gi in zip(t[m], g[m]):
                    f.write(f"{ti:.6g},{gi:.6g}\n")
            spec_dir = out / f"spectrum_{name}"
            sp = json.loads(run([o.rheochaos, "spectrum", str(cut), "--method", "welch", "--json",
                                 "--output", str(spec_dir)]).stdout)
        (spec_dir / "spectrum_log.csv").unlink(missing_ok=True)
        with open(spec_dir / "spectrum.csv") as f:  # kept compact: omega and C, 5 digits
            lines = f.read().splitlines()
        with open(spec_dir / "spectrum.csv", "w") as f:
            for line in lines:
                if line.startswith("#") or line.startswith("omega"):
                    f.write((line if line.startswith("#") else "omega,c") + "\n")
                else:
                    w_, c_ = line.split(",")[:2]
                    f.write(f"{float(w_):.6g},{float(c_):.5g}\n")
        if phi in a_of:
            a_run = a_of[phi]
        else:  # linear interpolation between the fitted packings, as dem_fit_windows.py
            ps = sorted(a_of)
            lo = max(p for p in ps if p < phi)
            hi = min(p for p in ps if p > phi)
            a_run = a_of[lo] + (a_of[hi] - a_of[lo]) * (phi - lo) / (hi - lo)
        entry = {"name": name, "phi": phi, "n": n, "sigma": sigma, "feedback_time": tau, "seed": seed, "a": a_run, "window": [t0, t1],
                 "dem_mean": float(g[m].mean()), "dem_std": float(g[m].std()),
                 "spectrum": {k: sp.get(k) for k in ("omega_peak", "period", "peaks", "background", "resolution",
                                                     "sample_interval", "samples", "stationary", "sampling_warning")}}
        tab = read_csv(spec_dir / "spectrum.csv")
        w_dem = np.array([float(r["omega"]) for r in tab])
        c_dem = np.array([float(r["c"]) for r in tab])
        smooth = np.convolve(c_dem, np.ones(9) / 9, mode="same")  # for the half-power point only
        entry["spectrum"]["half_power_omega"] = half_power(w_dem, smooth, 0.02)
        ms = None
        if gamma:
            # At the nominal stress, and on the plastic branch also at the stress where the model's
            # rate is the DEM's mean rate (the calibration of the Gamma fit).
            sigmas = {"nominal": sigma}
            ms = matched_sigma(a_run, b, c, entry["dem_mean"]) if entry["dem_mean"] > 1e-3 else None
            if ms:
                sigmas["matched"] = ms
            entry["model"] = {f"{label}_{which}": modes(o.rheochaos, phi, a_run, b, c, sv, gv, n, tau)
                              for which, sv in sigmas.items()
                              for label, gv in (("gamma", gamma), ("gamma_lo", result["gamma"]["lo"]),
                                                ("gamma_hi", result["gamma"]["hi"]))}
        if gamma:
            sv = ms if ms else sigma  # the matched stress on the plastic branch, else the nominal one
            wm = np.linspace(0, w_dem.max(), 4000)
            entry["model_spectrum_sigma"] = sv
            fine = np.linspace(1e-5, w_dem.max(), 200000)
            entry["model_spectrum_maximum"] = {}
            for label, gv in (("gamma", gamma), ("gamma_lo", result["gamma"]["lo"]), ("gamma_hi", result["gamma"]["hi"])):
                h = model_spectrum(a_run, b, c, sv, gv, tau, fine)
                entry["model_spectrum_maximum"][label] = {"omega": float(fine[h.argmax()]), "over_zero": float(h.max() / h[0])}
            entry["model_integration"] = integrate_cell(o.rheochaos, phi, a_run, b, c, sv, gamma, tau)
            entry["model_half_power_omega"] = {
                label: half_power(wm, model_spectrum(a_run, b, c, sv, gv, tau, wm), 0.02)
                for label, gv in (("gamma", gamma), ("gamma_lo", result["gamma"]["lo"]), ("gamma_hi", result["gamma"]["hi"]))}
        longs.append(entry)
        print(f"{name}: window {t0:.0f}-{t1:.0f}, DEM peak omega {sp.get('omega_peak')}; model integrated: "
              f"{entry.get('model_integration')}", flush=True)
    result["long_runs"] = longs
    with open(out / "gamma_loop.json", "w") as f:
        json.dump(result, f, indent=1)
    plot(out, result)


def plot(out, result):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(3, 2, figsize=(11, 12))
    for k, case in enumerate(result["steps"]):
        row = 0 if case["feedback_time"] == TAU_STEP else 1
        col = ax[row, 0] if case["direction"] == "up" else ax[row, 1]
        suffix = "" if case["feedback_time"] == TAU_STEP else f"_feedback{case['feedback_time']:g}"
        tab = read_csv(out / f"fit_{case['direction']}_N{case['n']}{suffix}.csv")
        t = np.array([float(r["t"]) for r in tab])
        g, e, raw, mdl = (np.array([float(r[c]) for r in tab])
                          for c in ("gdot", "gdot_err", "gdot_model_as_is", "gdot_model_matched"))
        colour = "C0" if case["n"] == 1000 else "C1"
        col.fill_between(t, g - e, g + e, color=colour, alpha=0.3, lw=0)
        col.plot(t, g, color=colour, lw=0.8, label=f"DEM N = {case['n']} ({case['seeds']} seeds)")
        col.plot(t, mdl, color=colour, ls="--", lw=1.5,
                 label=f"model, σ matched to the DEM's rates: Γ = {case['gamma']:.3g}")
        col.plot(t, raw, color=colour, ls=":", lw=1.0,
                 label=f"model, nominal σ: Γ = {case['as_is']['gamma']:.3g} (χ²/dof {case['as_is']['chi2_dof']:.0f})")
        col.set_xscale("log")
        col.set_xlabel("time since the step (DEM units)")
        col.set_ylabel("mean strain rate")
        s0, s1 = case["sigma_before"], case["sigma_after"]
        col.set_title(f"φ = {PHI}, stress step {s0} → {s1}, feedback time {case['feedback_time']:g}", fontsize=9)
        col.legend(fontsize=7)
    for k, entry in enumerate(result["long_runs"]):
        path = out / f"spectrum_{entry['name']}" / "spectrum.csv"
        tab = read_csv(path)
        w = np.array([float(r["omega"]) for r in tab])
        cw = np.array([float(r["c"]) for r in tab])
        keep = w > 0
        ax[2, 0].loglog(w[keep], cw[keep], color=f"C{k}", lw=0.8,
                        label=f"DEM φ {entry['phi']}, N {entry['n']}, σ {entry['sigma']:g}, τ_f {entry['feedback_time']:g}"
                              + (f", seed {entry['seed']}" if entry.get("seed", 1) != 1 else ""))
        if result.get("gamma"):
            wm = w[keep]
            cm = model_spectrum(entry["a"], result["model"]["b"], result["model"]["c"], entry["model_spectrum_sigma"],
                                result["gamma"]["value"], entry["feedback_time"], wm)
            low = (wm <= 0.02)
            ax[2, 0].loglog(wm, cm * cw[keep][low].mean() / cm[low].mean(), color=f"C{k}", ls="--", lw=1.2)
        model = entry.get("model", {}).get("gamma_matched") or entry.get("model", {}).get("gamma_nominal")
        if model:
            for branch in model["homogeneous"]["omega"]:
                if abs(branch[1]) > 0:
                    ax[2, 0].axvline(abs(branch[1]), color=f"C{k}", ls=":")
        t, g = series(out / f"{entry['name']}_rate.csv")
        ax[2, 1].plot(t, g, color=f"C{k}", lw=0.4, label=f"φ {entry['phi']}, N {entry['n']}, σ {entry['sigma']:g}")
        ax[2, 1].axvspan(*entry["window"], color=f"C{k}", alpha=0.05)
    ax[2, 0].set_xlabel("ω (DEM units)")
    ax[2, 0].set_ylabel("C(ω) of the rate (Welch)")
    ax[2, 0].set_title("long runs: DEM spectra (solid); dashed: the model's |H(ω)|² (fitted Γ, white stress\n"
                       "noise, scaled to the DEM below ω = 0.02); dotted: its Im Ω where the mode is complex", fontsize=8)
    ax[2, 0].legend(fontsize=7)
    ax[2, 1].set_yscale("symlog", linthresh=1e-5)
    ax[2, 1].set_xlabel("t")
    ax[2, 1].set_ylabel("rate")
    ax[2, 1].set_title("long runs' rate (shaded: the window of the spectra)", fontsize=9)
    ax[2, 1].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "gamma_loop.png", dpi=90)


if __name__ == "__main__":
    main()
