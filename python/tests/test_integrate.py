"""rheochaos.integrate: the integrate command's numbers, files, resume and Ctrl-C from Python."""
import inspect
import os
import signal
import threading
import time

import numpy as np
import pytest

import rheochaos
from conftest import assert_same, cli_fields

SMALL = dict(t_end=12.0, points=40)
# The CLI's --scheme default is fd2 while the library's (and Python's) is fd4 (see
# test_cli_run_defaults_are_the_library_defaults): the comparisons name the scheme.
SMALL_FLAGS = ["--t-end", "12", "--points", "40", "--scheme", "fd4"]


def data_rows(path):
    """The time series' table without its metadata lines (which name the command and paths)."""
    with open(path, encoding="utf-8") as f:
        return [line for line in f if not line.startswith("#")]


def test_summary_is_the_cli_json(cli):
    py = rheochaos.integrate(sigma=0.15, length=8.0, scheme="fd4", relaxation="positive", **SMALL)
    ref = cli("integrate", "--sigma", "0.15", "--length", "8", "--relaxation", "positive", *SMALL_FLAGS)
    assert_same(*cli_fields(py, ref))
    assert py["status"] == "completed" and py["t_end"] == 12.0


def test_series_fields_and_state_are_numpy_arrays():
    r = rheochaos.integrate(fields=3, **SMALL)
    s = r["series"]
    assert list(s) == ["t", "mean_gdot", "wall_velocity", "sigma_min", "sigma_max", "gdot_min", "gdot_max", "steps",
                       "rhs_evals", "jac_evals"]
    np.testing.assert_array_equal(s["t"], np.arange(13.0))
    assert s["mean_gdot"].dtype == np.float64 and s["mean_gdot"].shape == (13,)
    second_half = s["mean_gdot"][s["t"] >= 6.0]
    assert r["samples"] == second_half.size
    assert np.isclose(r["mean_gdot"], second_half.mean(), rtol=1e-12)
    f = r["fields"]
    np.testing.assert_array_equal(f["t"], [0.0, 3.0, 6.0, 9.0, 12.0])
    assert f["sigma"].shape == (5, 40) and f["y"].shape == (40,)
    st = r["state"]
    assert st["t"] == 12.0 and st["sigma"].shape == (40,)
    assert np.isclose(st["sigma"][-1], 0.17) and np.isclose(st["sigma"][0], 0.17)  # walls: sigma_0 at both
    np.testing.assert_allclose(f["gdot"][-1], st["gdot"], rtol=1e-12)


def test_output_directory_holds_the_cli_files(cli, tmp_path):
    py = rheochaos.integrate(output=tmp_path / "py", field_every=2, **SMALL)
    cli("integrate", *SMALL_FLAGS, "--field-every", "2", "--output", str(tmp_path / "cli"))
    for name in ("time_series.csv", "fields.h5", "checkpoint.h5", "summary.json"):
        assert (tmp_path / "py" / name).is_file(), name
    assert data_rows(tmp_path / "py" / "time_series.csv") == data_rows(tmp_path / "cli" / "time_series.csv")
    import json
    with open(tmp_path / "py" / "summary.json", encoding="utf-8") as f:
        py_summary = json.load(f)
    with open(tmp_path / "cli" / "summary.json", encoding="utf-8") as f:
        cli_summary = json.load(f)
    assert py_summary.pop("output") == str(tmp_path / "py")
    assert cli_summary.pop("output") == str(tmp_path / "cli")
    assert_same(py_summary, cli_summary)
    assert py["checkpoint"] == str(tmp_path / "py" / "checkpoint.h5")
    assert py["series"]["t"].size == 13  # read back from the directory


def test_observer_sees_every_output():
    seen = []
    r = rheochaos.integrate(observer=lambda s: seen.append((s["t"], s["mean_gdot"], s["sigma"].shape)), **SMALL)
    assert [t for t, _, _ in seen] == list(r["series"]["t"])
    assert [g for _, g, _ in seen] == list(r["series"]["mean_gdot"])
    assert seen[0][2] == (40,)


def interrupt_at(n):
    calls = []

    def observer(sample):
        calls.append(sample["t"])
        if len(calls) == n:
            raise KeyboardInterrupt

    return observer


def test_keyboard_interrupt_checkpoints_and_resumes_like_the_cli(cli, cli_run, tmp_path):
    with pytest.raises(KeyboardInterrupt) as info:
        rheochaos.integrate(output=tmp_path / "py", observer=interrupt_at(5), **SMALL)
    e = info.value
    assert e.t == 4.0 and e.result["status"] == "stopped" and e.result["stopped"] is True
    assert e.checkpoint == str(tmp_path / "py" / "checkpoint.h5") and os.path.isfile(e.checkpoint)
    assert e.state["t"] == 4.0 and e.state["sigma"].shape == (40,)
    # The CLI stopped at the same output (--stop-after counts the output rows, the initial one too).
    stopped = cli_run("integrate", *SMALL_FLAGS, "--stop-after", "5", "--output", str(tmp_path / "cli"))
    assert stopped.returncode == 130, stopped.stderr
    assert data_rows(tmp_path / "py" / "time_series.csv") == data_rows(tmp_path / "cli" / "time_series.csv")

    resumed = rheochaos.integrate(output=tmp_path / "py", resume=True, **SMALL)
    ref = cli("integrate", *SMALL_FLAGS, "--resume", "--output", str(tmp_path / "cli"))
    assert resumed["resumed_from"] == 4.0 and resumed["status"] == "completed"
    assert_same(*cli_fields(resumed, ref, ignore=("output",)))
    assert data_rows(tmp_path / "py" / "time_series.csv") == data_rows(tmp_path / "cli" / "time_series.csv")


def test_a_run_python_started_resumes_with_the_cli_and_no_flags(cli, tmp_path):
    # The checkpoint stores the run's options as the CLI does (cli_options), so `integrate
    # --resume --output DIR` needs no other flag and continues exactly as Python's own resume.
    args = dict(sigma=0.15, length=8.0, relaxation="positive", seed=3, **SMALL)
    for name in ("py", "cli"):
        with pytest.raises(KeyboardInterrupt):
            rheochaos.integrate(output=tmp_path / name, observer=interrupt_at(5), **args)
    by_cli = cli("integrate", "--resume", "--output", str(tmp_path / "cli"))
    by_python = rheochaos.integrate(output=tmp_path / "py", resume=True, **args)
    assert by_cli["resumed_from"] == 4.0 and by_cli["status"] == "completed" and by_cli["t_end"] == 12.0
    assert_same(*cli_fields(by_python, by_cli, ignore=("output",)))
    assert data_rows(tmp_path / "py" / "time_series.csv") == data_rows(tmp_path / "cli" / "time_series.csv")


def test_sigint_stops_the_run_and_start_from_continues_it():
    # SIGINT from another thread while the run holds no GIL: the next output's signal check
    # raises KeyboardInterrupt. (Without it this run would take minutes.)
    timer = threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT))
    with pytest.raises(KeyboardInterrupt) as info:
        timer.start()
        try:
            rheochaos.integrate(t_end=1e5, points=40)
        finally:
            timer.join()
    e = info.value
    assert 0 < e.t < 1e5 and e.checkpoint is None and e.result["status"] == "stopped"
    assert e.state["unknowns"].ndim == 1
    t_end = e.t + 6.0
    more = rheochaos.integrate(t_end=t_end, points=40, start_from=e.result)
    assert more["status"] == "completed" and more["t_end"] == t_end
    t = more["series"]["t"]
    assert t[0] == 0.0 and t[-1] == t_end and np.all(np.diff(t) > 0)


def test_the_run_releases_the_gil():
    done = threading.Event()
    counted = 0

    def run():
        rheochaos.integrate(t_end=100.0, points=40)  # about 0.2 s
        done.set()

    thread = threading.Thread(target=run)
    thread.start()
    while not done.is_set():
        counted += 1
        time.sleep(0.001)
    thread.join()
    assert counted > 10


def test_a_failed_integration_raises_integration_error_with_the_last_good_state():
    with pytest.raises(rheochaos.IntegrationError, match="t = ") as info:  # the library's reason names the time
        rheochaos.integrate(sigma=0.10, relaxation="literal", t_end=10.0, points=40)
    e = info.value
    assert e.state["t"] <= e.t < 10.0
    assert np.all(np.isfinite(e.state["sigma"]))
    assert e.result["status"] == "failed"


@pytest.mark.parametrize("function", [rheochaos.integrate, rheochaos.lyapunov, rheochaos.classify, rheochaos.sweep],
                         ids=lambda f: f.__name__)
def test_signature_defaults_are_the_library_defaults(function):
    spec = rheochaos.RunSpec()  # a default pde::Run's values
    params = inspect.signature(function).parameters
    checked = 0
    for name in ("phi", "sigma", "bc", "plate_mass", "length", "t_end", "initial", "perturbation", "amplitude", "mode",
                 "seed", "points", "scheme", "integrator", "linear_solver", "krylov_dimension", "rtol", "atol",
                 "max_step", "output_interval"):
        if name in params:
            assert params[name].default == getattr(spec, name), name
            checked += 1
    assert checked >= 15
    assert np.isnan(spec.rate) and params["rate"].default is None
    assert "observer" in function.__doc__ and "KeyboardInterrupt" in function.__doc__


@pytest.mark.parametrize("kwargs,named", [
    (dict(points=-3), "points"),
    (dict(sigma=float("nan")), "sigma"),
    (dict(t_end=float("inf")), "t_end"),
    (dict(length=-1.0), "L"),
    (dict(rate=float("inf"), bc="rate"), "rate"),
    (dict(bc="rate"), "rate"),
    (dict(scheme="fd3"), "fd3"),
    (dict(perturbation="kick"), "kick"),
    (dict(initial="/no/such/profile.csv"), "profile.csv"),
    (dict(output_interval=0.0), "interval"),
    (dict(field_every=-1), "field_every"),
    (dict(resume=True), "output"),
])
def test_bad_input_raises_value_error(kwargs, named):
    with pytest.raises(ValueError, match=named):
        rheochaos.integrate(**{**SMALL, **kwargs})


@pytest.mark.parametrize("kwargs", [dict(points=2.5), dict(sigma=None), dict(length="long"), dict(observer=5),
                                    dict(seed=-1), dict(start_from={"state": 1}), dict(bc=None), dict(gama=1.0)])
def test_wrong_types_raise_type_error(kwargs):
    with pytest.raises(TypeError):
        rheochaos.integrate(**{**SMALL, **kwargs})


def test_a_bad_state_to_continue_from_is_refused():
    r = rheochaos.integrate(**SMALL)
    for unknowns in (np.zeros((2, 3)), np.zeros(3), np.full_like(r["state"]["unknowns"], np.nan)):
        bad = {"state": {"t": 5.0, "unknowns": unknowns}}
        with pytest.raises(ValueError):
            rheochaos.integrate(**SMALL, start_from=bad)


def cli_defaults(cli_run, command):
    """name -> default text of the command's run flags, from its --help."""
    import re

    text = cli_run(command, "--help").stdout
    return {m.group(1).replace("-", "_"): m.group(2) for m in re.finditer(r"--([a-z-]+) [A-Z]+(?::(?:\{[^}]*\}|[A-Z]+))*=(\S+)", text)}


@pytest.mark.parametrize("command", ["integrate", "lyapunov", "classify", "sweep"])
def test_cli_run_defaults_are_the_library_defaults(cli_run, command):
    spec = rheochaos.RunSpec()
    defaults = cli_defaults(cli_run, command)
    for name in ("points", "scheme", "length", "phi", "sigma", "bc"):
        assert name in defaults, name
        value = getattr(spec, name)
        assert (defaults[name] == value if isinstance(value, str) else float(defaults[name]) == value), name


def test_rounded_brake_is_the_default_and_only_braked_takes_a_width():
    """brake_width unset means 1e-4 for braked (the same run as brake_width=1e-4, another than the
    sharp brake_width=0) and nothing for the other rates; a width given with them is an error."""
    def fingerprint(**kwargs):
        return rheochaos.integrate(t_end=0.5, points=16, **kwargs)["parameter_fingerprint"]

    default = fingerprint()
    assert default == fingerprint(brake_width=1e-4)
    assert default != fingerprint(brake_width=0)
    assert fingerprint(relaxation="positive") == fingerprint(relaxation="positive", brake_width=0)
    with pytest.raises(ValueError, match="brake width 0.001"):
        rheochaos.integrate(t_end=0.5, points=16, relaxation="positive", brake_width=1e-3)
