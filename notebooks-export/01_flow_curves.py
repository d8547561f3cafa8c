# %% [markdown]
# # Fig. 1 — DEM flow curves σ(γ̇) at several system sizes
#
# Frictional disks (diameters 0.7, 0.8, 0.9, 1 in equal numbers, Hookean springs with
# tangential friction μ = 2, k = η = 1) in a Lees–Edwards cell at packing fraction φ = 0.80,
# under stress control as in the paper's Fig. 1: at each imposed shear stress σ the shear rate
# follows dγ̇/dt = (σ − σ_xy)/τ_f (τ_f = 2), the second half of each stress's time averaged
# (`rheochaos.dem_flowcurve(sigmas=...)`, the `rheochaos dem flowcurve --sigmas` scan; the
# stresses are scanned upwards, each continuing the last state). Error bars: batch means over
# 10 blocks. The paper's point: small systems show an s-shaped (non-monotonic) σ(γ̇), large
# ones a continuous rise.
#
# **Size**: `full` N = 200, 800, 3200 disks, seven stresses, 200 time units each; `small` (CI)
# N = 60, 120, three stresses, 10 time units each. **Differs from the paper**: the paper goes up
# to N = 80 000 and does not state its run lengths; these sizes and times are what a notebook
# can afford (the full size ran in the time printed at the end on the 2-core development
# machine). Shorter averaging windows mean larger error bars and transients closer to the
# start of each point; the largest system here is well below the paper's N < 24 000 where the
# s-shape is still seen.

# %%
import os
import time

import matplotlib.pyplot as plt
import numpy as np

import rheochaos

full = os.environ.get("RHEOCHAOS_NOTEBOOK_SIZE", "full") == "full"
if full:
    sizes, sigmas, time_per_point = [200, 800, 3200], [0.002, 0.004, 0.007, 0.01, 0.014, 0.02, 0.03], 200.0
else:
    sizes, sigmas, time_per_point = [60, 120], [0.004, 0.01, 0.02], 10.0
phi = 0.80
started = time.monotonic()
print("rheochaos", rheochaos.__version__, "| size:", "full" if full else "small")

# %%
curves = {}
for n in sizes:
    t0 = time.monotonic()
    curves[n] = rheochaos.dem_flowcurve(particles=n, phi=phi, sigmas=sigmas, time_per_point=time_per_point,
                                        feedback_time=2.0, threads=2)
    print(f"N = {n}: {len(curves[n]['points'])} points, {time.monotonic() - t0:.1f} s")
    for p in curves[n]["points"]:
        err = "nan" if p["rate_err"] is None else f"{p['rate_err']:.2e}"
        print(f"   sigma = {p['sigma_imposed']:.4f}: gdot = {p['rate']:.4e} +- {err}, sigma_xy = {p['sigma_xy']:.4e}")

# %%
fig, ax = plt.subplots(figsize=(6.5, 4.5), constrained_layout=True)
for k, (n, c) in enumerate(curves.items()):
    rate = np.array([p["rate"] for p in c["points"]])
    err = np.array([np.nan if p["rate_err"] is None else p["rate_err"] for p in c["points"]])
    sigma = np.array([p["sigma_imposed"] for p in c["points"]])
    ax.errorbar(rate, sigma, xerr=err, fmt="o-", ms=4, capsize=2, color=f"C{k}", label=f"N = {n}")
ax.set_xscale("log")
ax.set_yscale("log")
ax.set_yticks(sigmas, [f"{s:g}" for s in sigmas])  # every imposed stress labelled
ax.yaxis.set_minor_formatter(plt.NullFormatter())
ax.set_xlabel("γ̇ (mean over the second half of each stress)")
ax.set_ylabel("σ (imposed)")
ax.set_title(f"DEM flow curves, φ = {phi}, μ = 2, k = η = 1, stress control")
ax.legend()
if full:  # the README's copy
    os.makedirs("figures", exist_ok=True)
    fig.savefig("figures/fig1_dem_flow_curves.png", dpi=110)

# %% [markdown]
# What these runs show: at these sizes and averaging times the stress-controlled curves rise
# monotonically, σ more slowly than γ̇ (for N = 3200, σ ∝ γ̇^0.57 between σ = 0.01 and 0.03, far
# from Bagnold's σ ∝ γ̇²), and the three sizes agree within a few error bars above σ ≈ 0.004; below it the small systems' rates scatter more
# (near jamming the rate fluctuates over the window). The paper's s-shape — σ(γ̇) bending back —
# is seen there "in transients before the system jams" and needs the transient itself
# (`curves[n]["series"]` holds every sample: time, gamma_dot, sigma_xy, point) rather than the
# second-half averages drawn here; this notebook does not reproduce it.

# %%
print(f"run time {time.monotonic() - started:.1f} s")
