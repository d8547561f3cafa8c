# %% [markdown]
# # Appendix — restitution and contact time, and DEM flow curves for other k, η and φ
#
# The paper's appendix varies the contact law's spring constant k = k⁽ⁿ⁾ = k⁽ᵗ⁾ and damping
# η = η⁽ⁿ⁾ = η⁽ᵗ⁾ (the main text has k = η = 1, which fix the units) and lists, in its Table I, the
# normal coefficient of restitution ε⁽ⁿ⁾ and the binary collision time t for six (k, η) pairs.
# This notebook
# 1. computes ε⁽ⁿ⁾ and t from the package's contact law twice: by simulating a head-on collision
#    of two unit-mass disks with the full DEM machinery (`rheochaos.dem_collide`, the `rheochaos
#    dem collide` command: pair list, contact law, velocity Verlet, 2000 steps per contact) and from
#    the law's closed form (m_eff δ'' + η m_eff δ' + k δ = 0 with m_eff = 1/2: ω0² = 2k, damping
#    rate η/2, t = π/√(2k − η²/4), ε = exp(−η t/2)), and compares them with the table, marking the
#    entry that does not fit;
# 2. draws rate-controlled DEM flow curves σ(γ̇) (`rheochaos.dem_flowcurve(rates=...)`, Lees–Edwards
#    shear, each rate continuing the last) for varying k (η = 1, φ = 0.80), varying η (k = 1,
#    φ = 0.80) and varying φ (k = η = 1), the appendix's Figs. 7–9.
#
# **Parameters**: μ = 2; dt = min(0.05, t/40) with t the closed-form contact time of each (k, η)
# (k = 10: dt = 0.018); per rate a strain of 1 after a transient of 0.3; error bars: batch means
# over 10 blocks. **Size**: `full` N = 1000 disks, rates 10⁻³ … 0.3 (six); `small` (CI) N = 100,
# two rates, strain 0.2.
# **Differs from the paper**: the paper's flow curves are for N = 8000 and do not state the run
# lengths or whether they are rate- or stress-controlled; N = 1000 and a strain of 1 per rate are
# what a notebook run of a few minutes affords (N = 2000 took 21 min on the loaded machine) (the full size ran in the time printed at the end,
# 2-core machine). The paper's "scaled" k curves are drawn here in the contact's own units — σ/k
# against γ̇/√k (time unit √(m/k), m = 1, lengths in diameters) — which is this notebook's reading
# of "scaled", not a formula the paper states.

# %%
import os
import time

import matplotlib.pyplot as plt
import numpy as np
from IPython.display import Markdown, display

import rheochaos

full = os.environ.get("RHEOCHAOS_NOTEBOOK_SIZE", "full") == "full"
if full:
    particles, rates, strain, transient = 1000, [1e-3, 3e-3, 0.01, 0.03, 0.1, 0.3], 1.0, 0.3
else:
    particles, rates, strain, transient = 100, [0.03, 0.1], 0.2, 0.05
started = time.monotonic()
print("rheochaos", rheochaos.__version__, "| size:", "full" if full else "small")

# %% [markdown]
# ## Table I: restitution and collision time
# The paper's values as printed; an entry is consistent with the law when it agrees with the
# closed form to within half a unit of its last printed digit.

# %%
paper = [("1", "1", "0.305", "2.375"), ("1", "1/2", "0.569", "2.26"), ("1", "1/10", "0.895", "2.22"),
         ("1/2", "1", "0.163", "3.63"), ("2", "1", "0.44", "1.4"), ("10", "1", "0.7", "0.7")]


def value(text):
    num, _, den = text.partition("/")
    return float(num) / float(den) if den else float(num)


def half_unit(text):  # half a unit of the last printed digit
    decimals = len(text.partition(".")[2])
    return 0.5 * 10.0 ** -decimals


rows, inconsistent = [], []
for k_text, eta_text, e_text, t_text in paper:
    k, eta = value(k_text), value(eta_text)
    c = rheochaos.dem_collide(k=k, eta=eta)
    clipped = rheochaos.dem_collide(k=k, eta=eta, clip_attractive=True)
    e_ok = abs(c["restitution_closed_form"] - float(e_text)) <= half_unit(e_text)
    t_ok = abs(c["contact_time_closed_form"] - float(t_text)) <= half_unit(t_text)
    if not (e_ok and t_ok):
        inconsistent.append((k_text, eta_text, "ε" if not e_ok else "t"))
    mark = lambda text, ok: text if ok else f"**{text}** ✗"  # noqa: E731
    rows.append(f"| {k_text} | {eta_text} | {mark(e_text, e_ok)} | {mark(t_text, t_ok)} "
                f"| {c['restitution']:.4f} | {c['contact_time']:.4f} "
                f"| {c['restitution_closed_form']:.4f} | {c['contact_time_closed_form']:.4f} "
                f"| {clipped['restitution_closed_form']:.4f} | {clipped['contact_time_closed_form']:.4f} |")
display(Markdown("| k | η | paper ε⁽ⁿ⁾ | paper t | simulated ε | simulated t | law ε | law t "
                 "| clipped law ε | clipped law t |\n|---|---|---|---|---|---|---|---|---|---|\n" + "\n".join(rows)))
print("inconsistent entries (k, eta, which):", inconsistent)

# %% [markdown]
# "law": the contact ends when the overlap returns to 0 (the package's default, as LAMMPS'
# gran/hooke/history); "clipped law": the normal force is clipped at 0 and the contact ends when it
# reaches 0 (`clip_attractive=True`). Every entry of the table but one agrees with the first
# convention to the printed digits, and no convention gives the remaining one: for k = 2, η = 1 the
# table's t = 1.4 is neither π/√(2k − η²/4) = 1.622 nor the undamped π/√(2k) = 1.571, and the
# clipped convention's 1.361 comes with ε = 0.506, not the table's 0.44 (which the first
# convention reproduces, 0.444). The marked entry is the paper's inconsistent one. The simulated
# collisions agree with the closed form to a few 10⁻⁴ (the C++ test
# `DemCollision.PaperTableHasExactlyOneInconsistentEntry` checks the same).

# %% [markdown]
# ## Flow curves for varying k, η and φ

# %%
def dt_for(k, eta):
    return min(0.05, rheochaos.dem_collide(k=k, eta=eta)["contact_time_closed_form"] / 40.0)


def flow_curve(k=1.0, eta=1.0, phi=0.80):
    t0 = time.monotonic()
    r = rheochaos.dem_flowcurve(rates=rates, strain=strain, transient=transient, particles=particles, phi=phi, k=k,
                                eta=eta, dt=dt_for(k, eta), threads=2)
    pts = r["points"]
    rate = np.array([p["rate"] for p in pts])
    sig = np.array([p["sigma_xy"] for p in pts])
    err = np.array([0.0 if p["sigma_err"] is None else p["sigma_err"] for p in pts])  # None: too few blocks
    print(f"k = {k:g}, eta = {eta:g}, phi = {phi}: " + ", ".join(f"{g:g}: {s:.3e}" for g, s in zip(rate, sig))
          + f"  [{time.monotonic() - t0:.0f} s]")
    return rate, sig, err


ks = [0.5, 1.0, 2.0, 10.0] if full else [1.0, 10.0]
etas = [0.1, 0.5, 1.0] if full else [0.1, 1.0]
phis = [0.78, 0.79, 0.80, 0.81] if full else [0.80, 0.81]
curves = {}
for k in ks:
    curves["k", k] = flow_curve(k=k)
for eta in etas:
    if ("k", 1.0) in curves and eta == 1.0:
        curves["eta", eta] = curves["k", 1.0]
    else:
        curves["eta", eta] = flow_curve(eta=eta)
for phi in phis:
    if ("k", 1.0) in curves and phi == 0.80:
        curves["phi", phi] = curves["k", 1.0]
    else:
        curves["phi", phi] = flow_curve(phi=phi)

# %%
fig, axes = plt.subplots(1, 3, figsize=(14, 4.4), constrained_layout=True)
panels = [("k", ks, "k", "η = 1, φ = 0.80: scaled, σ/k against γ̇/√k"), ("eta", etas, "η", "k = 1, φ = 0.80"),
          ("phi", phis, "φ", "k = η = 1")]
for ax, (key, values, symbol, title) in zip(axes, panels):
    for n, v in enumerate(values):
        rate, sig, err = curves[key, v]
        scale_s, scale_t = (v, np.sqrt(v)) if key == "k" else (1.0, 1.0)
        ax.errorbar(rate / scale_t, sig / scale_s, yerr=err / scale_s, fmt="o-", ms=4, capsize=2, color=f"C{n}",
                    label=f"{symbol} = {v:g}")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("γ̇/√k (imposed)" if key == "k" else "γ̇ (imposed)")
    ax.set_ylabel("σ_xy/k (measured)" if key == "k" else "σ_xy (measured)")
    ax.set_title(title, fontsize=10)
    ax.legend(fontsize=8)
fig.suptitle(f"DEM flow curves, rate control, N = {particles}, μ = 2")
if full:  # a copy beside the other figures
    os.makedirs("figures", exist_ok=True)
    fig.savefig("figures/appendix_flow_curves.png", dpi=100)

# %% [markdown]
# The local slope d ln σ/d ln γ̇ of each curve between neighbouring rates: 2 is Bagnold's
# inertial scaling, a slope near 0 a yield stress, a jump of σ between two rates (a slope well
# above 2) the discontinuous shear thickening of the paper's appendix figures.

# %%
for (key, v), (rate, sig, err) in curves.items():
    slopes = np.diff(np.log(sig)) / np.diff(np.log(rate))
    print(f"{key:>3} = {v:<4g}: " + "  ".join(f"{s:5.2f}" for s in slopes))

# %% [markdown]
# What the full run shows (the printed lines are the data):
# - k: in the contact's units the four curves lie close together — at this N and rate spacing
#   varying k acts mostly as a change of units; the stiffest (k = 10) reaches the lowest scaled
#   rates, where its slope is the steepest (≈ 0.9);
# - η: less damping lowers the stress, most at the lowest rate (a factor of about 2 at 10⁻³
#   between η = 0.1 and 1), by 10–20 % at the higher rates;
# - φ: the loosest packing (φ = 0.78) is the steepest at the lowest rates (slope ≈ 1.4, towards
#   Bagnold's 2), the densest (φ = 0.81) flattens towards a yield stress (slope ≈ 0.3), φ =
#   0.79–0.80 lie between — the crossover the appendix describes;
# - no curve jumps between neighbouring rates (no slope well above 2): the paper's
#   discontinuity, and how k and η shift it, is not resolved by six rates a factor 3 apart at
#   N = 1000, nor by rate control of a small system, which averages over the unstable branch
#   (the paper's Fig. 1 uses stress control; see notebook 01). A finer rate grid around
#   γ̇ ≈ 10⁻³ … 10⁻², larger N and longer strains are the next step.

# %%
print(f"run time {time.monotonic() - started:.1f} s")
