"""dem_shear, dem_flowcurve, dem_stress: the dem commands' --json and files from Python."""
import math
import os

import pytest

import rheochaos
from conftest import assert_same, cli_fields

# Timing fields differ between any two runs.
TIMING = ("wall_seconds", "particle_steps_per_s")
SYSTEM = dict(particles=60, threads=1)
SYSTEM_FLAGS = ["--particles", "60", "--threads", "1"]


def test_shear_is_the_cli_json(cli):
    py = rheochaos.dem_shear(rate=0.05, strain=0.3, transient=0.1, sample_every=5, blocks=4, **SYSTEM)
    ref = cli("dem", "shear", "--rate", "0.05", "--strain", "0.3", "--transient", "0.1", "--sample-every", "5",
              "--blocks", "4", *SYSTEM_FLAGS)
    assert_same(*cli_fields(py, ref, ignore=TIMING))
    s = py["series"]
    assert s["time"].size == s["sigma_xy"].size > 10
    assert s["strain"][-1] == pytest.approx(0.3, rel=1e-3)


def test_rate_scan_is_the_cli_json(cli):
    py = rheochaos.dem_flowcurve(rates=[0.02, 0.05], strain=0.15, transient=0.05, sample_every=5, blocks=4, **SYSTEM)
    ref = cli("dem", "flowcurve", "--rates", "0.02", "--rates", "0.05", "--strain", "0.15", "--transient", "0.05",
              "--sample-every", "5", "--blocks", "4", *SYSTEM_FLAGS)
    py_points, ref_points = py.pop("points"), ref.pop("points")
    assert_same(*cli_fields(py, ref, ignore=TIMING))
    assert len(py_points) == len(ref_points) == 2
    for a, b in zip(py_points, ref_points):
        assert_same(*cli_fields(a, b, ignore=TIMING))
    assert set(py["series"]["point"]) == {0.0, 1.0}


def test_stress_is_the_cli_json(cli):
    py = rheochaos.dem_stress(sigma=0.01, feedback_time=2.0, t_end=6.0, sample_every=5, blocks=4, **SYSTEM)
    ref = cli("dem", "stress", "--sigma", "0.01", "--feedback-time", "2", "--t-end", "6", "--sample-every", "5",
              "--blocks", "4", *SYSTEM_FLAGS)
    assert_same(*cli_fields(py, ref, ignore=TIMING))


def test_feedback_control_every_is_the_cli_flag_and_not_the_sampling(cli):
    py = rheochaos.dem_stress(sigma=0.01, feedback_time=2.0, t_end=6.0, sample_every=5, control_every=10, blocks=4,
                              **SYSTEM)
    ref = cli("dem", "stress", "--sigma", "0.01", "--feedback-time", "2", "--t-end", "6", "--sample-every", "5",
              "--control-every", "10", "--blocks", "4", *SYSTEM_FLAGS)
    assert_same(*cli_fields(py, ref, ignore=TIMING))
    coarse = rheochaos.dem_stress(sigma=0.01, feedback_time=2.0, t_end=6.0, sample_every=10, control_every=10,
                                  blocks=4, **SYSTEM)
    assert coarse["series"]["gamma_dot"][-1] == py["series"]["gamma_dot"][-1]
    with pytest.raises(ValueError, match="control every"):
        rheochaos.dem_stress(sigma=0.01, feedback_time=2.0, t_end=1.0, control_every=0, **SYSTEM)


def test_keyboard_interrupt_checkpoints_and_the_resume_is_bit_for_bit(cli, tmp_path):
    args = dict(rate=0.05, strain=0.3, transient=0.1, sample_every=5, blocks=4, **SYSTEM)
    whole = rheochaos.dem_shear(**args)
    args["checkpoint_strain"] = 0.1
    seen = []

    def observer(sample):
        seen.append(sample["strain"])
        if len(seen) == 12:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt) as info:
        rheochaos.dem_shear(output=tmp_path / "run", observer=observer, **args)
    e = info.value
    assert e.result["stopped"] is True and os.path.isfile(e.checkpoint)
    resumed = rheochaos.dem_shear(output=tmp_path / "run", resume=True, **args)
    assert resumed["resumed_from"] is not None and 0 < resumed["resumed_from"] < 0.3
    assert resumed["state_hash"] == whole["state_hash"]  # the DEM resumes bit for bit
    assert resumed["sigma_xy"] == whole["sigma_xy"]
    for name in ("time_series.csv", "checkpoint.h5", "summary.json"):
        assert (tmp_path / "run" / name).is_file(), name


@pytest.mark.parametrize("call,kwargs,named", [
    (rheochaos.dem_shear, dict(rate=0.0), "rate"),
    (rheochaos.dem_shear, dict(dt=math.nan), "dt"),
    (rheochaos.dem_shear, dict(phi=1.5), "phi"),
    (rheochaos.dem_shear, dict(strain=0.1, transient=0.2), "transient"),
    (rheochaos.dem_shear, dict(input="/no/such/configuration.txt"), "configuration.txt"),
    (rheochaos.dem_stress, dict(drive="wobble"), "wobble"),
    (rheochaos.dem_stress, dict(particles=40), "too small"),
    (rheochaos.dem_flowcurve, dict(rates=[]), "rate"),
    (rheochaos.dem_flowcurve, dict(rates=[0.01], sigmas=[0.01]), "not both"),
    (rheochaos.dem_shear, dict(resume=True), "output"),
])
def test_bad_input_raises_value_error(call, kwargs, named):
    with pytest.raises(ValueError, match=named):
        call(**{"particles": 60, "threads": 1, **kwargs})


@pytest.mark.parametrize("kwargs", [dict(particles=-5), dict(particles=2.5), dict(rate="fast"), dict(seed=-1), dict(observer=3)])
def test_wrong_types_raise_type_error(kwargs):
    with pytest.raises(TypeError):
        rheochaos.dem_shear(**{"threads": 1, "strain": 0.05, "transient": 0.01, **kwargs})


@pytest.mark.parametrize("flags", [dict(), dict(k=2.0), dict(k=0.5, eta=0.1, clip_attractive=True, speed=0.3)])
def test_collide_is_the_cli_json(cli, flags):
    args = []
    for key, value in flags.items():
        name = "--" + key.replace("_", "-")
        args += [name] if value is True else [name, repr(value)]
    assert_same(rheochaos.dem_collide(**flags), cli("dem", "collide", *args))


def test_collide_refuses_what_the_cli_refuses(cli_run):
    with pytest.raises(ValueError) as python_error:
        rheochaos.dem_collide(speed=1e30)
    refused = cli_run("dem", "collide", "--speed", "1e30")
    assert refused.returncode == 2
    assert refused.stderr.strip() == "rheochaos: error: " + str(python_error.value)


def test_particle_stresses_of_a_checkpoint(tmp_path):
    import h5py
    import numpy as np

    # a one-cell stress map at the final time is the area-weighted mean over the free disks
    rheochaos.dem_stress(sigma=0.02, t_end=2.0, fields_every=1.0, map_cells=1, output=tmp_path / "a", **SYSTEM)
    d = rheochaos.dem_particles(tmp_path / "a")
    assert d["protocol"] == "walls" and d["time"] == pytest.approx(2.0)
    assert d["x"].size == d["sigma_xy"].size == d["group"].size == d["area"].size > SYSTEM["particles"] / 2
    free = d["group"] == 0
    y0, y1 = d["y_range"]
    area = d["lx"] * (y1 - y0)
    assert d["area"][free].sum() == pytest.approx(area, rel=1e-12)
    with h5py.File(tmp_path / "a" / "stress_maps.h5", "r") as f:
        assert f["t"][-1] == pytest.approx(d["time"], abs=1e-9)
        cell = f["sigma_xy"][-1, 0, 0]
    mean = (d["area"][free] * d["sigma_xy"][free]).sum() / area
    assert mean == pytest.approx(cell, rel=1e-12)
    assert np.ptp(d["sigma_xy"][free]) > 0


def test_particle_snapshots_at_chosen_times_follow_the_uninterrupted_run(tmp_path):
    import numpy as np

    rheochaos.dem_stress(sigma=0.02, t_end=1.0, output=tmp_path / "pieces", **SYSTEM)
    first = rheochaos.dem_particles(tmp_path / "pieces" / "checkpoint.h5")
    rheochaos.dem_stress(sigma=0.02, t_end=2.0, output=tmp_path / "pieces", resume=True, **SYSTEM)
    rheochaos.dem_stress(sigma=0.02, t_end=2.0, output=tmp_path / "whole", **SYSTEM)
    a, b = rheochaos.dem_particles(tmp_path / "pieces"), rheochaos.dem_particles(tmp_path / "whole")
    assert first["time"] == pytest.approx(1.0) and a["time"] == b["time"] == pytest.approx(2.0)
    for key in ("x", "y", "sigma_xy", "pressure"):
        np.testing.assert_array_equal(a[key], b[key])


def test_particle_stresses_refuse_what_is_not_a_dem_checkpoint(tmp_path):
    with pytest.raises(ValueError, match="does not exist"):
        rheochaos.dem_particles(tmp_path / "nothing")
    rheochaos.integrate(t_end=1.0, points=16, output=tmp_path / "model")
    with pytest.raises(ValueError):
        rheochaos.dem_particles(tmp_path / "model")


def test_lammps_export_and_thermo_are_the_cli_json(cli, tmp_path):
    import shutil
    import subprocess

    deck = rheochaos.dem_export_lammps(tmp_path / "py", rate=0.05, strain=0.05, thermo_every=5, particles=60)
    ref = cli("dem", "export-lammps", "--rate", "0.05", "--strain", "0.05", "--thermo-every", "5", "--particles", "60",
              "--output", str(tmp_path / "cli"))
    assert_same(*cli_fields(deck, ref, ignore=("data", "input", "configuration")))
    for name in ("data.dem", "in.dem"):
        with open(tmp_path / "py" / name, encoding="utf-8") as a, open(tmp_path / "cli" / name, encoding="utf-8") as b:
            assert a.read() == b.read(), name
    with pytest.raises(ValueError, match="output"):
        rheochaos.dem_export_lammps("", particles=60)
    step = rheochaos.dem_export_lammps(tmp_path / "pystep", sigma=0.01, sigma_final=0.02, t_change=5, t_end=10,
                                       particles=60)
    ref = cli("dem", "export-lammps", "--sigma", "0.01", "--sigma-final", "0.02", "--t-change", "5", "--t-end", "10",
              "--particles", "60", "--output", str(tmp_path / "clistep"))
    assert_same(*cli_fields(step, ref, ignore=("data", "input")))
    with open(tmp_path / "pystep" / "in.dem", encoding="utf-8") as a, open(tmp_path / "clistep" / "in.dem",
                                                                          encoding="utf-8") as b:
        assert a.read() == b.read()
    lmp = shutil.which("lmp") or "/usr/bin/lmp"
    if not os.path.exists(lmp):
        pytest.skip("no LAMMPS (lmp) to run the deck")
    subprocess.run([lmp, "-in", "in.dem", "-log", "log.lammps"], cwd=tmp_path / "py", check=True, capture_output=True)
    log = tmp_path / "py" / "log.lammps"
    thermo = rheochaos.dem_lammps_thermo(log, transient=0.01, blocks=2, output=tmp_path / "thermo")
    ref = cli("dem", "lammps-thermo", str(log), "--transient", "0.01", "--blocks", "2")
    assert_same(*cli_fields(thermo, ref))
    assert set(thermo["table"]) == set(thermo["columns"]) and os.path.isfile(tmp_path / "thermo" / "lammps_thermo.csv")
    with pytest.raises(ValueError):
        rheochaos.dem_lammps_thermo(tmp_path / "missing.log")
