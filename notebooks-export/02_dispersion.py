# %% [markdown]
# # The linear stability of stationary flow: growth rates Ω(k) along path 1
#
# The paper's stability analysis (the text before Fig. 4; it shows no figure of it): small
# deviations δσ, δw ∼ e^{Ωt} e^{iky} from stationary flow at (φ, σ₀). Below the unstable window
# both branches are stable — a hydrodynamic one, Ω₁ ∝ −k², from momentum conservation, and a
# relaxational one, Ω₂ ∝ −∂γ̇/∂σ, from the microstructure. Inside the window (∂γ̇/∂σ < 0) the
# long waves k < k_c grow, and oscillate: a finite system between walls, whose lowest mode is
# k = π/L, is unstable only if L > L_c = π/k_c. Computed with `rheochaos.stability(...,
# k_points=...)`, the `rheochaos stability --k-points` table.
#
# **Parameters**: package defaults (b = c = 1, the package's a(φ) law, Γ = 10⁻³), φ = 0.7975
# (path 1), boundary condition walls. **Size**: `full` 400 k per curve and 400 σ for k_c(σ);
# `small` (CI) 40 and 40. Both take well under a second.
# **Differs from the paper**: the paper states the limits, not the curves; the numbers depend on
# the package's a(φ) law (the paper's is not given).

# %%
import os
import time

import matplotlib.pyplot as plt
import numpy as np

import rheochaos

full = os.environ.get("RHEOCHAOS_NOTEBOOK_SIZE", "full") == "full"
k_points, sigma_points = (400, 400) if full else (40, 40)
phi, gamma = 0.7975, 1e-3
started = time.monotonic()
print("rheochaos", rheochaos.__version__, "| size:", "full" if full else "small")

# %%
curve = rheochaos.flowcurve(phi=phi, gamma=gamma, points=20)
lo, hi = curve["unstable_interval"]
print(f"stationary flow at phi = {phi} is unstable for sigma in [{lo:.4f}, {hi:.4f}] (dgdot/dsigma < 0)")
sigmas = [0.5 * lo, lo + 0.25 * (hi - lo), 0.5 * (lo + hi), 1.5 * hi]
k_max = 4.0
tables = [rheochaos.stability(phi=phi, sigma=s, gamma=gamma, k_points=k_points, k_max=k_max) for s in sigmas]
for s, t in zip(sigmas, tables):
    kc = f"k_c = {t['k_c']:.4f}, L_c = {t['critical_length']:.4f}" if t["k_c"] > 0 else "stable at every k"
    print(f"sigma0 = {s:.4f} ({t['regime']}): {kc}")

# %%
fig, (ax, bx, cx) = plt.subplots(1, 3, figsize=(13, 4), constrained_layout=True)
for n, (s, t) in enumerate(zip(sigmas, tables)):
    k = np.array([row["k"] for row in t["dispersion"]])
    omega = np.array([row["omega"] for row in t["dispersion"]])  # (k, branch, re/im)
    for branch, style in ((0, "-"), (1, "--")):
        ax.plot(k, omega[:, branch, 0], style, color=f"C{n}", lw=1.2,
                label=f"σ₀ = {s:.3f}" if branch == 0 else None)
    bx.plot(k, np.abs(omega[:, 0, 1]), color=f"C{n}", lw=1.2)
ax.axhline(0.0, color="k", lw=0.6)
ax.set_ylim(-15, 8)
ax.set_xlabel("k")
ax.set_ylabel("Re Ω (solid: branch 1, dashed: branch 2)")
ax.legend(fontsize=8)
ax.set_title(f"growth rates, φ = {phi}, Γ = {gamma:g}")
bx.set_xlabel("k")
bx.set_ylabel("|Im Ω|")
bx.set_title("oscillation frequency")

scan = np.linspace(0.6 * lo, 1.2 * hi, sigma_points)
points = [rheochaos.stability(phi=phi, sigma=float(s), gamma=gamma) for s in scan]
k_c = np.array([p["k_c"] for p in points])
L_c = np.array([p["critical_length"] if p["critical_length"] is not None else np.nan for p in points])
cx.plot(scan, k_c, color="C0", label="k_c")
cx.set_xlabel("σ₀")
cx.set_ylabel("k_c", color="C0")
cx.axvspan(lo, hi, color="tab:red", alpha=0.12, lw=0)
dx = cx.twinx()
dx.semilogy(scan, L_c, color="C3")
dx.set_ylabel("L_c = π/k_c (walls)", color="C3")
cx.set_title("unstable band and critical size")
if full:  # the README's copy
    os.makedirs("figures", exist_ok=True)
    fig.savefig("figures/fig2_dispersion.png", dpi=110)

# %% [markdown]
# Outside the window (σ₀ = 0.5 σ_lo and 1.5 σ_hi) Re Ω < 0 for both branches at every k; inside
# it branch 1 grows for k < k_c, with a frequency Im Ω that is not zero at k_c — the onset of
# oscillating flow that Fig. 3 integrates. k_c vanishes at the edges of the window, where L_c
# diverges: there only large systems are unstable.

# %%
print(f"run time {time.monotonic() - started:.1f} s")
