# %% [markdown]
# # Fig. 3 — the mean strain rate γ̇(t) across the unstable window, and its space–time picture
#
# The σ–w model integrated in time at Γ = 10⁻³ and φ = 0.7975 (path 1), between walls at
# y = 0 and y = L that impose the stress σ₀, at several σ₀ across the window where stationary
# flow is linearly unstable (dγ̇/dσ < 0). Each run starts from stationary flow with a random
# perturbation of 10⁻³ and is integrated with `rheochaos.integrate`, exactly as
# `rheochaos integrate` does; the left panels show the spatial mean ⟨γ̇⟩(t) = (1/L)∫γ̇ dy late
# in each run, the right one the stress field σ(y, t) of the middle run.
#
# **Parameters**: package defaults (b = c = 1, the package's a(φ) power law, relaxation
# `absolute`), L = 10, fd2, an output every 0.1. **Size**: `full` 200 nodes, t = 300, five
# stresses (9 s on the 2-core development machine, 2026-12-23); `small` (CI) 40 nodes, t = 40,
# three stresses. **Differs from the paper**: the paper's a(φ) is not given
# (the package's law is fixed by its φ_c, φ_σ, φ_η), so the stresses are chosen inside this
# law's unstable window rather than copied from the paper; the paper's system size and run
# length are not stated.

# %%
import os
import time

import matplotlib.pyplot as plt
import numpy as np

import rheochaos

full = os.environ.get("RHEOCHAOS_NOTEBOOK_SIZE", "full") == "full"
points, t_end, n_sigma = (200, 300.0, 5) if full else (40, 40.0, 3)
phi, gamma, length = 0.7975, 1e-3, 10.0
started = time.monotonic()
print("rheochaos", rheochaos.__version__, "| size:", "full" if full else "small")

# %%
curve = rheochaos.flowcurve(phi=phi, gamma=gamma, points=20)
lo, hi = curve["unstable_interval"]
sigmas = np.linspace(lo, hi, n_sigma + 2)[1:-1]  # inside the window, not on its edges
print(f"unstable window of stationary flow at phi = {phi}: sigma in [{lo:.4f}, {hi:.4f}]")

# %%
runs = []
for sigma in sigmas:
    t0 = time.monotonic()
    runs.append(rheochaos.integrate(phi=phi, sigma=float(sigma), gamma=gamma, length=length, points=points,
                                    scheme="fd2", t_end=t_end, output_interval=0.1, fields=1))
    r = runs[-1]
    print(f"sigma0 = {sigma:.4f}: <gdot> = {r['mean_gdot']:.5f} +- {r['std_gdot']:.5f} over the second half, "
          f"{r['steps']} steps, {time.monotonic() - t0:.1f} s")

# %%
window = 60.0 if full else 20.0  # the late part of each run, after the transient
fig = plt.figure(figsize=(11, 1.3 + 1.1 * len(runs)), constrained_layout=True)
grid = fig.add_gridspec(len(runs), 2)
for k, (sigma, r) in enumerate(zip(sigmas, runs)):
    ax = fig.add_subplot(grid[k, 0])
    s = r["series"]
    late = s["t"] >= t_end - window
    ax.plot(s["t"][late], s["mean_gdot"][late], lw=0.9, color=f"C{k}")
    ax.set_ylabel("⟨γ̇⟩", fontsize=9)
    ax.text(0.01, 0.85, f"σ₀ = {sigma:.3f}", transform=ax.transAxes, fontsize=8)
    if k == 0:
        ax.set_title(f"φ = {phi}, Γ = {gamma:g}, L = {length:g}: ⟨γ̇⟩(t)")
    if k < len(runs) - 1:
        ax.tick_params(labelbottom=False)
    else:
        ax.set_xlabel("t")
mid = len(runs) // 2
f = runs[mid]["fields"]
late = f["t"] >= t_end - window / 3
sig = f["sigma"][late] - sigmas[mid]
vmax = np.abs(sig).max()
bx = fig.add_subplot(grid[:, 1])
image = bx.pcolormesh(f["t"][late], f["y"], sig.T, cmap="RdBu_r", vmin=-vmax, vmax=vmax, shading="auto")
fig.colorbar(image, ax=bx, label="σ(y, t) − σ₀")
bx.set_xlabel("t")
bx.set_ylabel("y")
bx.set_title(f"σ₀ = {sigmas[mid]:.3f}: σ(y, t)")
if full:  # the README's copy
    os.makedirs("figures", exist_ok=True)
    fig.savefig("figures/fig3_strain_rate_histories.png", dpi=110)

# %% [markdown]
# Inside the window the homogeneous flow does not survive: ⟨γ̇⟩(t) oscillates (the printed
# means and standard deviations are over the second half of each run). The right panel shows
# the stress field of the middle run over the last part of the window (σ is held at σ₀ at the
# walls, y = 0 and y = L). `rheochaos.classify(...)` names the kind of each run (periodic,
# quasi-periodic, chaotic) from its largest Lyapunov exponent and its ⟨γ̇⟩ series.

# %%
print(f"run time {time.monotonic() - started:.1f} s")
