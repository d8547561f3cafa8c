# %% [markdown]
# # Fig. 5 — DEM strain rate γ̇(t) under stress control along paths 1 and 2
#
# Frictional disks (diameters 0.7–1, μ = 2, k = η = 1) sheared between a frozen rough bottom
# layer and a top wall driven by the force σ·L_x (`rheochaos.dem_stress`, the `rheochaos dem
# stress` command), at the packing fractions of the model's paths 1 (φ = 0.7975) and 2
# (φ = 0.8035), each at four imposed stresses. The paper's Fig. 5 shows stationary flow,
# irregular time dependence with sudden drops of γ̇ (the system nearly jams) and, on path 2,
# runs that stop: jammed states. γ̇ is the top wall's velocity over the gap.
#
# **Size**: `full` N = 1000 disks, t = 1000 per run, four stresses; `small` (CI) N = 100,
# t = 10, two stresses.
# **Differs from the paper**: the paper does not state N or run lengths for this figure; the
# DEM's φ is a disk packing fraction, the model's φ a parameter of its a(φ) law — the paper
# uses the same numbers for both, and so does this notebook, without claiming that they map
# onto each other. The full size ran in the time printed at the end (2-core machine).

# %%
import os
import time

import matplotlib.pyplot as plt
import numpy as np

import rheochaos

full = os.environ.get("RHEOCHAOS_NOTEBOOK_SIZE", "full") == "full"
particles, t_end = (1000, 1000.0) if full else (100, 10.0)
paths = {"path 1": 0.7975, "path 2": 0.8035}
sigmas = [0.001, 0.003, 0.01, 0.03] if full else [0.003, 0.03]
started = time.monotonic()
print("rheochaos", rheochaos.__version__, "| size:", "full" if full else "small")

# %%
runs = {}
for name, phi in paths.items():
    for sigma in sigmas:
        t0 = time.monotonic()
        r = rheochaos.dem_stress(particles=particles, phi=phi, sigma=sigma, t_end=t_end, threads=2)
        runs[name, sigma] = r
        t, g = r["series"]["time"], r["series"]["gamma_dot"]
        after = t > 0.1 * t_end  # the wall starts at rest: look after the start-up
        slowest = np.argmin(np.abs(g[after]))
        backward = int(np.count_nonzero(g[after] < 0))
        print(f"{name} (phi = {phi}), sigma = {sigma:g}: <gdot> = {r['mean_gdot']:.3e}, std {r['std_gdot']:.2e}, "
              f"final {g[-1]:.2e}; slowest after t = {0.1 * t_end:g}: {g[after][slowest]:.2e} at t = "
              f"{t[after][slowest]:.0f}; {backward} samples with gdot < 0  [{time.monotonic() - t0:.0f} s]")

# %%
fig, axes = plt.subplots(2, 1, figsize=(8, 6.5), sharex=True, constrained_layout=True)
for ax, (name, phi) in zip(axes, paths.items()):
    for k, sigma in enumerate(sigmas):
        s = runs[name, sigma]["series"]
        ax.semilogy(s["time"], np.maximum(np.abs(s["gamma_dot"]), 1e-7), lw=0.8, color=f"C{k}", label=f"σ = {sigma:g}")
    ax.set_ylabel("|γ̇|(t)  (floor 10⁻⁷)")
    ax.set_title(f"{name}: φ = {phi}, N = {particles}")
    ax.legend(fontsize=8, ncol=4, loc="lower right")
axes[-1].set_xlabel("t")
if full:  # the README's copy
    os.makedirs("figures", exist_ok=True)
    fig.savefig("figures/fig5_dem_stress_control.png", dpi=110)

# %% [markdown]
# The printed lines above are the data, run by run: mean and standard deviation of γ̇ over the
# second half, its final value, the slowest sample after the start-up, and how many samples
# have the wall moving backwards (γ̇ < 0). In the full-size export, σ = 0.01 and 0.03 flow
# steadily on both paths; at σ = 0.001 and 0.003 the rate drifts down by about a decade over
# the run, and on path 2 at σ = 0.003 it collapses by almost three decades around t ≈ 858, after
# which the wall moves backwards for a good part of the rest of the run (γ̇ < 0 in 142 samples,
# the last one included) — the packing has stopped flowing forwards under a stress that still
# pushes it: a jamming event (or a near-jam, the sudden drops of the paper's Fig. 5; a longer
# run would tell which). `runs[...]["series"]` holds every sample
# (time, strain, gamma_dot, sigma_xy, pressure, coordination, sliding_fraction), e.g. for
# `rheochaos.spectrum`.

# %%
print(f"run time {time.monotonic() - started:.1f} s")
