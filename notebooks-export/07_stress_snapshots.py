# %% [markdown]
# # Video 1 — snapshots of the local shear stress in the DEM under stress control
#
# The paper's Video 1 shows "four snapshots of the local stress, revealing large scale,
# time-dependent structures" at φ = 0.8035 (path 2) under stress control. This notebook runs the
# same protocol (`rheochaos.dem_stress`: frozen rough bottom layer, rigid top wall driven by
# σ·L_x; the `rheochaos dem stress` command) with `map_cells` stress maps: every `fields_every`
# time units the run coarse-grains σ_xy and the pressure on map_cells × map_cells cells of the
# free layer between the walls (`dem::stress_map`: each contact's r_ij ⊗ F_ij is shared half and
# half between its two disks' cells, each disk's kinetic m u ⊗ u, relative to the linear
# profile, goes to its own cell; the area-weighted mean over cells is the global stress). The
# maps are written to `stress_maps.h5` in the run's directory and read here with h5py. σ_xy
# changes sign locally, so it is drawn with a diverging colormap centred on 0 (red: stress in
# the driving direction, blue: against it). The same run is also drawn disk by disk at four
# chosen times (`rheochaos.dem_particles`, `dem::particle_stresses`: each disk's half of
# r_ij ⊗ F_ij over its contacts, plus its kinetic part, over its share of the area): the run is
# made in four pieces, each continuing the last from its checkpoint up to the next chosen time
# (`resume=True` with a larger `t_end`, bit for bit the uninterrupted run), and the state where
# each piece ends is the snapshot.
#
# **Parameters**: φ = 0.8035, σ = 0.003 (the path-2 stress at which notebook 05's N = 1000 run
# jammed), μ = 2, k = η = 1, dt = 0.05, seed 1.
# **Size**: `full` N = 8000 disks, t = 1000, a map every 20 time units on 32 × 32 cells (51
# frames); `small` (CI) N = 200, t = 10, a map every 2 on 6 × 6 cells.
# **Differs from the paper**: the paper does not state N, σ or the coarse-graining of its video;
# its large-scale structures are reported for much larger systems (the s-shape survives only below
# N ≈ 24 000, and the chaotic state is the large-system one). N = 8000 is what a notebook run of a
# few minutes affords. The maps are instantaneous (not time-averaged), so cell-to-cell force-chain
# noise is part of the picture; the strip chart under the frames gives a number per frame for how
# heterogeneous each map is. The full size ran in the time printed at the end (2-core machine).

# %%
import os
import shutil
import tempfile
import time
from pathlib import Path

import h5py
import matplotlib.pyplot as plt
import numpy as np
from IPython.display import HTML, display
from matplotlib import animation
from matplotlib.collections import EllipseCollection

import rheochaos

full = os.environ.get("RHEOCHAOS_NOTEBOOK_SIZE", "full") == "full"
phi, sigma = 0.8035, 0.003
if full:
    particles, t_end, fields_every, cells = 8000, 1000.0, 20.0, 32
else:
    particles, t_end, fields_every, cells = 200, 10.0, 2.0, 6
started = time.monotonic()
print("rheochaos", rheochaos.__version__, "| size:", "full" if full else "small")

# %%
run_dir = Path(tempfile.mkdtemp(prefix="rheochaos-07-"))  # the run's files (its checkpoint too)
snapshot_times = [0.4 * t_end, 0.6 * t_end, 0.8 * t_end, t_end]
pieces, disks = [], []
for k, t in enumerate(snapshot_times):  # each piece continues the last up to the next time
    r = rheochaos.dem_stress(particles=particles, phi=phi, sigma=sigma, t_end=t, fields_every=fields_every,
                             map_cells=cells, threads=2, output=run_dir, resume=k > 0)
    pieces.append(r["series"])
    disks.append(rheochaos.dem_particles(run_dir))  # the state where this piece ended
s = {key: np.concatenate([p[key] for p in pieces]) for key in pieces[0]}  # the whole run's samples
print(f"<gdot> = {r['mean_gdot']:.3e} +- std {r['std_gdot']:.2e} over the second half; final {s['gamma_dot'][-1]:.3e}")
with h5py.File(run_dir / "stress_maps.h5", "r") as f:
    t_maps, xs, ys = f["t"][:], f["x"][:], f["y"][:]
    maps, pressure = f["sigma_xy"][:], f["pressure"][:]  # frames x ny x nx
print(f"{len(t_maps)} maps of {maps.shape[2]} x {maps.shape[1]} cells (x, y), t = {t_maps[0]:g} ... {t_maps[-1]:g}; "
      f"cells {xs[1] - xs[0]:.2f} x {ys[1] - ys[0]:.2f}")

# %% [markdown]
# How heterogeneous each map is: the spread of σ_xy over the cells relative to the map's mean,
# and the fraction of cells with σ_xy < 0 — over the frames after the start-up (t ≥ 0.4 t_end;
# the wall starts at rest and γ̇ takes a few hundred time units to level off). Also the measured
# global σ_xy against the imposed σ and the map's profile across the gap (mean over x and those
# frames): where they differ, the layer is still taking up momentum from the wall.

# %%
mean_cell = maps.mean(axis=(1, 2))
spread = maps.std(axis=(1, 2)) / np.maximum(np.abs(mean_cell), 1e-12)
negative = (maps < 0).mean(axis=(1, 2))
late = t_maps >= 0.4 * t_end
print(f"after t = {0.4 * t_end:g}: map mean {mean_cell[late].mean():.3e}, "
      f"spread/mean {np.median(spread[late]):.2f} (median; {spread[late].min():.2f} ... {spread[late].max():.2f}), "
      f"cells with sigma_xy < 0: {100 * negative[late].mean():.0f} %")
after = s["time"] >= 0.4 * t_end
print(f"measured global sigma_xy {s['sigma_xy'][after].mean():.3e} against the imposed {sigma}")
profile = maps[late].mean(axis=(0, 2))
print("sigma_xy(y), bottom to top:", " ".join(f"{v:.2e}" for v in profile))

# %% [markdown]
# ## Four snapshots
# At the four chosen times after the start-up (the wall starts at rest), with one colour scale
# for all four: symmetric about 0 at the 99th percentile of |σ_xy| over the late frames, so a few
# extreme cells do not wash out the rest.

# %%
dx, dy = xs[1] - xs[0], ys[1] - ys[0]
extent = (xs[0] - dx / 2, xs[-1] + dx / 2, ys[0] - dy / 2, ys[-1] + dy / 2)
vmax = float(np.percentile(np.abs(maps[late]), 99)) or 1.0
chosen = [int(np.argmin(np.abs(t_maps - t))) for t in snapshot_times]  # the maps at the chosen times
fig, axes = plt.subplots(1, 4, figsize=(13, 3.9), constrained_layout=True)
for ax, k in zip(axes, chosen):
    im = ax.imshow(maps[k], origin="lower", extent=extent, cmap="RdBu_r", vmin=-vmax, vmax=vmax, aspect="equal",
                   interpolation="nearest")
    ax.set_title(f"t = {t_maps[k]:g}", fontsize=10)
    ax.set_xlabel("x (flow)")
axes[0].set_ylabel("y (gradient)")
fig.colorbar(im, ax=axes, shrink=0.85, label="local σ_xy")
fig.suptitle(f"DEM stress control: N = {particles}, φ = {phi}, σ = {sigma}, {cells} × {cells} cells")
if full:  # the README's copy
    os.makedirs("figures", exist_ok=True)
    fig.savefig("figures/video1_stress_snapshots.png", dpi=100)

# %%
fig, (a1, a2) = plt.subplots(2, 1, figsize=(8, 4.8), sharex=True, constrained_layout=True)
a1.plot(s["time"], s["gamma_dot"], lw=0.7)
for k in chosen:
    a1.axvline(t_maps[k], color="0.5", lw=0.8, ls=":")
a1.set_ylabel("γ̇(t) (wall)")
a2.plot(t_maps, spread, "o-", ms=2, lw=0.7)
a2.set_ylabel("std/mean of σ_xy over cells")
a2.set_yscale("log")
a2.set_xlabel("t (dotted: the four snapshots)")
plt.show()

# %% [markdown]
# ## The same four times, disk by disk
# Each free disk coloured by its own σ_xy (frozen bottom and top wall disks grey), the colour
# scale symmetric about 0 at the 98th percentile of |σ_xy| over the free disks of the four
# states. At the particle scale the stress sits on force chains; the cell maps above average
# them over a few diameters.

# %%
free_all = np.concatenate([d["sigma_xy"][d["group"] == 0] for d in disks])
dmax = float(np.percentile(np.abs(free_all), 98)) or 1.0
fig, axes = plt.subplots(1, 4, figsize=(13, 3.9), constrained_layout=True)
for ax, d in zip(axes, disks):
    diam = 2.0 * d["radius"]
    free = d["group"] == 0
    for mask, kwargs in ((free, dict(cmap="RdBu_r", clim=(-dmax, dmax))), (~free, dict(facecolors="0.6"))):
        centres = np.c_[d["x"][mask], d["y"][mask]]
        disks_drawn = EllipseCollection(diam[mask], diam[mask], 0.0, units="xy", offsets=centres,
                                        offset_transform=ax.transData, linewidths=0, **kwargs)
        if mask is free:
            disks_drawn.set_array(d["sigma_xy"][free])
            drawn = disks_drawn
        ax.add_collection(disks_drawn)
    ax.set_xlim(0, d["lx"])
    ax.set_ylim(0, d["ly"])
    ax.set_aspect("equal")
    ax.set_title(f"t = {d['time']:g}", fontsize=10)
    ax.set_xlabel("x (flow)")
axes[0].set_ylabel("y (gradient)")
fig.colorbar(drawn, ax=axes, shrink=0.85, label="σ_xy of each disk")
fig.suptitle(f"the same run disk by disk (N = {particles}; grey: frozen bottom and top wall)")
if full:
    fig.savefig("figures/video1_disk_stresses.png", dpi=100)

# %% [markdown]
# ## The animation
# Every map of the run as one frame (same colour scale). Saved as a GIF with Pillow
# (Debian's python3-pil) in the full run, and embedded here as an HTML/JavaScript player.

# %%
fig, ax = plt.subplots(figsize=(5.2, 4.6), dpi=60, constrained_layout=True)  # 60 dpi: a small export
im = ax.imshow(maps[0], origin="lower", extent=extent, cmap="RdBu_r", vmin=-vmax, vmax=vmax, aspect="equal",
               interpolation="nearest")
fig.colorbar(im, ax=ax, shrink=0.85, label="local σ_xy")
title = ax.set_title("")
ax.set_xlabel("x (flow)")
ax.set_ylabel("y (gradient)")


def draw(k):
    im.set_data(maps[k])
    title.set_text(f"N = {particles}, φ = {phi}, σ = {sigma}: t = {t_maps[k]:g}")
    return im, title


movie = animation.FuncAnimation(fig, draw, frames=len(t_maps), interval=125, blit=False)
if full:
    movie.save("figures/video1_stress_maps.gif", writer=animation.PillowWriter(fps=8))
display(HTML(movie.to_jshtml(fps=8, default_mode="loop")))
plt.close(fig)

# %% [markdown]
# What the full run shows (N = 8000, the export; the printed lines above are the data):
# - γ̇(t) rises for about 400 time units and then stays near 0.002 (no jamming at this N,
#   unlike notebook 05's N = 1000 run at the same φ and σ);
# - the measured global σ_xy stays below the imposed σ over the whole run, and σ_xy(y) is flat in
#   the bulk and rises towards the top wall: the layer is still taking up momentum, a slow
#   start-up rather than a stationary state;
# - the maps are far from homogeneous: the cell-to-cell spread of σ_xy is of the order of its
#   mean and a part of the cells carries a negative shear stress; in the later frames the
#   high-stress cells line up in stripes along the diagonal from upper left to lower right — the
#   compressive principal direction of this shear (the top wall moves to +x) — tens of diameters
#   long, the kind of structure the paper's video shows "propagating in the principal stress
#   direction". Whether they form and dissolve chaotically, as in the paper, needs longer runs of
#   larger systems (`particles=`, `t_end=`; `run_dir` holds the checkpoint: `resume=True` with
#   a larger `t_end` extends the run). `r["series"]` has every sample; `dem_plots.py map DIR K`
#   draws one frame of a run directory from the command line.

# %%
if not full:  # CI: leave nothing behind (a full run keeps run_dir, to extend it with resume=True)
    shutil.rmtree(run_dir)
print(f"run time {time.monotonic() - started:.1f} s")
