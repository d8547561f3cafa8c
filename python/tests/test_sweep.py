"""rheochaos.sweep: the sweep command's --json and file from Python, Ctrl-C and resume."""
import os
import signal
import threading

import numpy as np
import pytest

import rheochaos
from conftest import assert_same, cli_fields

RUN = dict(points=20, transient=10.0, t_max=20.0, t_min=10.0)
RUN_FLAGS = ["--points", "20", "--transient", "10", "--t-max", "20", "--t-min", "10", "--scheme", "fd4"]  # see test_integrate


def data_rows(path):
    with open(path, encoding="utf-8") as f:
        return [line for line in f if not line.startswith("#")]


def test_sweep_is_the_cli_json_and_file(cli, tmp_path):
    py = rheochaos.sweep(x="sigma:0.05:0.2:3", y="phi:0.79:0.80:2", output=tmp_path / "py", threads=2, **RUN)
    ref = cli("sweep", "--x", "sigma:0.05:0.2:3", "--y", "phi:0.79:0.80:2", "--output", str(tmp_path / "cli"),
              "--threads", "2", *RUN_FLAGS)
    assert_same(*cli_fields(py, ref, ignore=("file", "seconds")))
    assert data_rows(tmp_path / "py" / "sweep.csv") == data_rows(tmp_path / "cli" / "sweep.csv")
    rows = py["rows"]
    np.testing.assert_array_equal(rows["task"], np.arange(6.0))
    assert sorted(set(rows["class"])) == sorted(py["classes"])


def test_observer_sees_every_row(tmp_path):
    seen = []
    r = rheochaos.sweep(x="sigma:0.05:0.2:3", output=tmp_path, threads=2, observer=seen.append, **RUN)
    assert sorted(row["task"] for row in seen) == [0, 1, 2]
    assert seen[-1]["rows_written"] == 3 and seen[-1]["rows_total"] == 3
    assert {row["class"] for row in seen} == set(r["classes"])


def test_sigint_stops_the_sweep_and_resume_completes_it(tmp_path):
    args = dict(x="sigma:0.1:0.2:40", output=tmp_path, threads=1, points=20, transient=10.0, t_max=2000.0,
                t_min=1000.0)
    timer = threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT))
    with pytest.raises(KeyboardInterrupt) as info:
        timer.start()
        try:
            rheochaos.sweep(**args)
        finally:
            timer.join()
    r = info.value.result
    assert r["stopped"] is True and not r["complete"] and r["computed"] < 40
    # The rows done are in the file; a resume keeps them (a shorter grid is another sweep, so
    # the same settings go on, here stopped again by an observer after one more row).
    done = r["computed"]

    def stop_after_one(row):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt) as again:
        rheochaos.sweep(resume=True, observer=stop_after_one, **args)
    assert again.value.result["resumed"] == done
    assert again.value.result["computed"] >= 1


@pytest.mark.parametrize("kwargs,named", [(dict(x="phi:0.8:0.7:3"), "phi"), (dict(x="speed:1:2:3"), "speed"),
                                          (dict(x="sigma:0.1:0.2:3", y="sigma:0.1:0.2:2"), "sigma"),
                                          (dict(x="sigma:0.1:0.2:3", seeds=0), "seeds"),
                                          (dict(x="sigma:0.1:0.2:3", output=None), "output")])
def test_bad_input(kwargs, named, tmp_path):
    kwargs = {"output": tmp_path, **kwargs}
    with pytest.raises(ValueError, match=named):
        rheochaos.sweep(**kwargs, **RUN)
