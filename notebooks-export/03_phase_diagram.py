# %% [markdown]
# # Fig. 4 — the phase diagram of the σ–w model, with paths 1 and 2
#
# The regimes in (φ, σ) from the linear stability of the model's stationary states, as in
# Fig. 4 of Grob, Zippelius & Heussinger: stable inertial and plastic flow, time-dependent flow
# (stationary flow unstable, dγ̇/dσ < 0, while the jammed state is unstable, γ̇ > 0), and the
# stable jammed state (γ̇(σ) < 0). The dashed contours are the time-dependent window of finite
# systems (walls at y = 0, L): only wavenumbers k ≥ π/L exist there. The right panel shows the
# flow curves along the paper's two reference paths, φ = 0.7975 (path 1) and φ = 0.8035
# (path 2).
#
# **Parameters**: the package defaults — b = c = 1, a(φ) = a_c ((φ_η − φ)/(φ_η − φ_c))^β with
# a_c the critical a of (b, c), φ_c = 0.795, φ_σ = 0.8003, φ_η = 0.819, Γ = 10⁻³; sizes
# L = 2, 5, 20. **Size**: `full` 801 φ × 400 σ per path; `small` (CI) 101 × 60.
# **Differs from the paper**: the paper's a(φ) is not given; this power law is the package's
# choice, fixed by the paper's φ_c, φ_σ, φ_η, so the diagram agrees with Fig. 4 in its
# landmarks, not line for line. The nonlinear counterpart — each (φ, σ₀) integrated and its
# long-time behaviour classified (`rheochaos sweep`) — is read from the committed 16 × 16 map in
# `data/sweep/` (5 min 56 s on two loaded cores; L = 10, 128 points, fd2, Γ = 10⁻³, `braked`
# relaxation with the sharp brake — `brake_width=0`, the default when it was computed —, at most 20 000 steps per run; its README gives the command) at both sizes: the
# notebook re-opens it with `rheochaos.sweep(..., resume=True)` in a scratch copy, which checks
# that the settings stated here are the sweep's own (another fingerprint is refused) and
# computes nothing.

# %%
import os
import time

from IPython import get_ipython

import rheochaos
from rheochaos_plot import phase_diagram as plot

get_ipython().run_line_magic("matplotlib", "inline")  # Debian's matplotlibrc selects TkAgg


full = os.environ.get("RHEOCHAOS_NOTEBOOK_SIZE", "full") == "full"
phi_points, path_points = (801, 400) if full else (101, 60)
started = time.monotonic()
print("rheochaos", rheochaos.__version__, "| size:", "full" if full else "small")

# %%
diagram = rheochaos.phase_diagram(phi_points=phi_points, path_points=path_points, length=[2, 5, 20])
paths = [rheochaos.flowcurve(phi=phi, sigma_min=diagram["sigma_range"][0], sigma_max=diagram["sigma_range"][1],
                             points=path_points) for phi in diagram["paths"]]
for key in ("phi_c", "phi_sigma", "phi_eta", "sigma_c", "sigma_yield"):
    print(f"{key:12s} {diagram[key]:.6f}")

# %% [markdown]
# φ_c, φ_σ and φ_η are where dγ̇/dσ first touches 0 (the critical point, at σ_c = b/6c), where
# γ̇ first touches 0 (a yield stress appears, at σ = b/3c) and where a = 0.

# %%
fig = plot.figure(plot.from_report(diagram, paths))
if full:  # the README's copy
    os.makedirs("figures", exist_ok=True)
    fig.savefig("figures/fig4_phase_diagram.png", dpi=110)

# %% [markdown]
# Along path 1 the flow curve is s-shaped: stationary flow is unstable in the σ window shown in
# red, and flow is time-dependent there (Fig. 3). Along path 2 part of that window lies where
# γ̇(σ) < 0, where the jammed state (γ̇ = 0, drawn on the σ axis) is stable: the system can stop.

# %% [markdown]
# ## The nonlinear phase diagram: classified runs of the model
# Each cell of the map is one integration of the model at walls (L = 10) from stationary flow
# (or, where none exists, from the jammed state) with a small random perturbation, classified
# by `rheochaos.classify` after the transient: stationary, jammed, periodic, quasi-periodic,
# chaotic (largest Lyapunov exponent > 0 beyond its error), or failed (the run hit its step
# budget). The lines are the linear-stability boundaries of the left panel above, at the map's
# L = 10: stationary flow unstable for an infinite system (dashed), time-dependent at L = 10
# (dotted), jammed state stable (solid).

# %%
import importlib.util
import shutil
import tempfile

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import ListedColormap
from matplotlib.patches import Patch

spec = importlib.util.spec_from_file_location("plot_sweep", "../scripts/plot_sweep.py")
plot_sweep = importlib.util.module_from_spec(spec)  # its reader, cell edges, colours, boundaries
spec.loader.exec_module(plot_sweep)
scratch = tempfile.mkdtemp(prefix="rheochaos-03-")
shutil.copy("../data/sweep/sweep.csv", scratch)
swept = rheochaos.sweep(x="phi:0.79:0.818:16", y="sigma:1e-3:1:16:log", length=10, points=128, gamma=1e-3,
                        scheme="fd2", max_steps=20000, brake_width=0, threads=1, output=scratch, resume=True)
print(f"{swept['resumed']} rows read, {swept['computed']} computed; classes: {swept['classes']}")
rows = swept["rows"]
shutil.rmtree(scratch)
ix, iy = rows["ix"].astype(int), rows["iy"].astype(int)
phis, sigmas = np.zeros(ix.max() + 1), np.zeros(iy.max() + 1)
phis[ix], sigmas[iy] = rows["phi"], rows["sigma"]
code = np.full((len(sigmas), len(phis)), np.nan)
for i, j, c in zip(ix, iy, rows["class"]):
    code[j, i] = plot_sweep.CLASSES.index(c) if c in plot_sweep.CLASSES else len(plot_sweep.CLASSES) - 1
chaotic = [(p, s, l) for p, s, l, c in zip(rows["phi"], rows["sigma"], rows["lambda1"], rows["class"]) if c == "chaotic"]
print("chaotic points (phi, sigma0, lambda1):", [(round(p, 4), round(s, 4), round(l, 3)) for p, s, l in chaotic])

# %%
linear = rheochaos.phase_diagram(phi_min=float(phis[0]), phi_max=float(phis[-1]), phi_points=201,
                                 sigma_min=float(sigmas[0]), sigma_max=float(sigmas[-1]), length=[10.0])
fig, ax = plt.subplots(figsize=(7, 5), constrained_layout=True)
ax.pcolormesh(plot_sweep.edges(phis, False), plot_sweep.edges(sigmas, True), code,
              cmap=ListedColormap(plot_sweep.COLOURS), vmin=-0.5, vmax=len(plot_sweep.CLASSES) - 0.5, shading="flat")
ax.set_yscale("log")
limits = ax.get_xlim(), ax.get_ylim()
plot_sweep.draw_boundaries(ax, linear, True)
ax.set_xlim(limits[0])
ax.set_ylim(limits[1])
present = sorted({int(c) for c in code[~np.isnan(code)]})
handles = [Patch(facecolor=plot_sweep.COLOURS[k], edgecolor="k", label=plot_sweep.CLASSES[k]) for k in present]
ax.legend(handles=handles + ax.get_legend_handles_labels()[0], fontsize=7, loc="upper left",
          bbox_to_anchor=(1.01, 1.0))  # outside: the map's corners carry data
ax.set_xlabel("φ")
ax.set_ylabel("σ₀")
ax.set_title("classified model runs, L = 10, Γ = 10⁻³ (data/sweep)", fontsize=10)
if full:  # the README's copy
    fig.savefig("figures/fig4_nonlinear_phase_diagram.png", dpi=110)

# %% [markdown]
# The map agrees with the linear diagram where the linear diagram is sure: all of its jammed
# starts inside the stable-jammed region stay jammed, and stationary flow is found outside the
# unstable window. Inside the window at L = 10 the runs are periodic (periods 2.4–49), three
# points near φ ≈ 0.80 are chaotic (λ₁ ≈ 0.5–0.6, printed above) and 13 points at
# φ ≈ 0.803–0.811 failed the step budget (grey: not classified, not a regime); a 16 × 16 grid is
# coarse next to the window's width, so the map locates the regimes, it does not draw their edges.

# %%
print(f"run time {time.monotonic() - started:.1f} s")
