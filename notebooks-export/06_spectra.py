# %% [markdown]
# # Fig. 6 — power spectra C(ω) of the DEM strain rate at increasing stress
#
# Stress-controlled DEM runs (`rheochaos.dem_stress`: frozen rough bottom, top wall driven by
# σ·L_x) at φ = 0.7975 (path 1) at increasing σ; the power spectrum C(ω) — the Fourier
# transform of the strain-rate autocorrelation, as in the paper — of each run's γ̇(t) after a
# transient, by `rheochaos.spectrum` (Welch's method; the `rheochaos spectrum` command on the
# same series). The paper finds C ∼ ω⁻² in the stable regimes and additional structure on top of
# it in the unstable one; the dashed lines are each spectrum's fitted power-law background
# (exponent printed).
#
# **Size**: `full` N = 1000 disks, t = 2000 per stress, the first 400 discarded, a sample every
# 0.25; `small` (CI) N = 100, t = 40, the first 10 discarded. **Differs from the paper**: the
# paper states neither N nor run lengths; spectra of runs this short have a low-frequency
# resolution of about 2π/(segment length). The full size ran in the time printed at the end.

# %%
import os
import time

import matplotlib.pyplot as plt
import numpy as np

import rheochaos

full = os.environ.get("RHEOCHAOS_NOTEBOOK_SIZE", "full") == "full"
particles, t_end, t_min = (1000, 2000.0, 400.0) if full else (100, 40.0, 10.0)
sigmas = [0.001, 0.003, 0.01, 0.02, 0.03] if full else [0.003, 0.03]
phi, dt = 0.7975, 0.05
sample_every = 5  # steps: a sample every 0.25
started = time.monotonic()
print("rheochaos", rheochaos.__version__, "| size:", "full" if full else "small")



def fmt(value, spec):
    """A number of a report, or — where the report has none (null)."""
    return "—" if value is None else format(value, spec)


# %%
spectra = {}
for sigma in sigmas:
    t0 = time.monotonic()
    r = rheochaos.dem_stress(particles=particles, phi=phi, sigma=sigma, t_end=t_end, dt=dt,
                             sample_every=sample_every, threads=2)
    s = r["series"]
    spectra[sigma] = rheochaos.spectrum(s["gamma_dot"], t=s["time"], t_min=t_min, method="welch",
                                        column="gamma_dot")
    sp, bg = spectra[sigma], spectra[sigma]["background"] or {}
    print(f"sigma = {sigma:g}: <gdot> = {fmt(r['mean_gdot'], '.3e')}; omega_peak = {fmt(sp['omega_peak'], '.3g')}, "
          f"background exponent {fmt(bg.get('exponent'), '.2f')} +- {fmt(bg.get('exponent_error'), '.2f')}; "
          f"{len(sp['peaks'])} peaks; {sp['sampling_warning'] or 'sampling ok'}  [{time.monotonic() - t0:.0f} s]")

# %%
fig, ax = plt.subplots(figsize=(6.5, 6), constrained_layout=True)
shift = 1.0
for k, sigma in enumerate(sigmas):
    sp = spectra[sigma]
    omega, c = sp["omega"][1:], sp["c"][1:]  # without omega = 0
    scale = shift / c.max()
    ax.loglog(omega, c * scale, lw=0.9, color=f"C{k}", label=f"σ = {sigma:g}")
    bg = sp["background"] or {}
    if bg.get("exponent") is not None and bg.get("amplitude") is not None:
        w = omega[(omega >= bg["omega_min"]) & (omega <= bg["omega_max"])]
        ax.loglog(w, bg["amplitude"] * w ** -bg["exponent"] * scale, "--", color=f"C{k}", lw=0.8)
    shift *= 1e3
ref = np.array([0.1, 3.0])
ax.loglog(ref, 1e-3 * ref ** -2.0, "k:", lw=1.0, label="ω⁻²")
ax.set_xlabel("ω")
ax.set_ylabel("C(ω), scaled and shifted by 10³ per stress")
ax.set_title(f"DEM, φ = {phi}, N = {particles}, stress control")
ax.legend(fontsize=8, loc="lower left")
if full:  # the README's copy
    os.makedirs("figures", exist_ok=True)
    fig.savefig("figures/fig6_spectra.png", dpi=110)

# %% [markdown]
# The printed lines give, per stress, the dominant frequency, the exponent of the fitted
# background C ∝ ω^−exponent and the number of peaks `rheochaos.spectrum` found above it
# (`spectra[sigma]` holds the whole report: peaks, harmonics, the sampling check).
#
# What these runs show (full size): the fitted backgrounds are steeper than the paper's ω⁻² —
# exponents from about 4.6 at σ = 0.001 down to about 3.1 at σ = 0.03 — and no line stands out
# above them; the "peaks" found lie at the lowest resolved frequencies (ω ≈ 0.015, the slow
# drift of each run), not at an oscillation. At σ = 0.001 and 0.003 the wall nearly stops
# (⟨γ̇⟩ ≈ 10⁻⁶ over the second half). γ̇ here is the top wall's velocity over the gap, which the
# wall's inertia smooths at high ω; the paper says neither which strain rate it transformed nor
# its N and run lengths, so this notebook does not reproduce its Fig. 6.

# %%
print(f"run time {time.monotonic() - started:.1f} s")
