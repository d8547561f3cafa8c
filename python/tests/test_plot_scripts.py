"""The plotting scripts: each has a working --help (Debian's interpreter, no traceback), and the
DEM flow-curve, stress-map and space-time figures are drawn from directories the Python runs
write."""
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import rheochaos

SCRIPTS = sorted((Path(__file__).resolve().parents[1] / "rheochaos_plot").glob("[a-z]*.py"))


@pytest.mark.parametrize("script", SCRIPTS, ids=lambda p: p.name)
def test_every_script_has_a_working_help(script):
    assert script.read_text(encoding="utf-8").startswith("#!/usr/bin/python3\n"), "Debian's interpreter"
    r = subprocess.run([sys.executable, str(script), "--help"], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0 and "Traceback" not in r.stderr, r.stderr
    assert len(r.stdout) > 100


def run_script(*args):
    script = Path(__file__).resolve().parents[1] / "rheochaos_plot" / "dem_plots.py"
    r = subprocess.run([sys.executable, str(script), *map(str, args)], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    return Path(r.stdout.strip())


@pytest.mark.parametrize("kwargs", [dict(rates=[0.02, 0.05], strain=0.1, transient=0.05),
                                    dict(sigmas=[0.005, 0.01], time_per_point=10.0)], ids=["rate", "stress"])
def test_dem_flow_curve_figure(kwargs, tmp_path):
    rheochaos.dem_flowcurve(particles=60, threads=1, output=tmp_path, **kwargs)
    png = run_script("flowcurve", tmp_path)
    assert png == tmp_path / "flowcurve.png" and png.stat().st_size > 10000


def test_stress_map_figure(tmp_path):
    rheochaos.dem_stress(particles=200, threads=1, t_end=4.0, fields_every=2.0, map_cells=6, output=tmp_path)
    png = run_script("map", tmp_path)
    assert png.is_file() and png.stat().st_size > 10000


def test_space_time_figure_from_fields_h5(tmp_path):
    rheochaos.integrate(t_end=10.0, points=30, output_interval=0.5, output=tmp_path)
    script = Path(__file__).resolve().parents[1] / "rheochaos_plot" / "space_time.py"
    r = subprocess.run([sys.executable, str(script), str(tmp_path), "--t-min", "2"], capture_output=True, text=True,
                       timeout=60)
    assert r.returncode == 0, r.stderr
    png = Path(r.stdout.strip())
    assert png == tmp_path / "space_time_sigma.png" and png.stat().st_size > 10000
    bad = subprocess.run([sys.executable, str(script), str(tmp_path), "--quantity", "pressure"], capture_output=True,
                         text=True, timeout=60)
    assert bad.returncode == 2 and "sigma,w,gdot" in bad.stderr and "Traceback" not in bad.stderr


def test_importing_the_plotting_modules_keeps_the_callers_backend():
    """A notebook's inline backend survives `import rheochaos_plot.…` (the modules used to select
    Agg on import, so figures stopped showing); only the scripts' main() selects Agg."""
    package = Path(__file__).resolve().parents[1]
    modules = [p.stem for p in SCRIPTS if p.stem != "__init__"]
    code = ("import sys, matplotlib; matplotlib.use('svg'); sys.path.insert(0, sys.argv[1]); import importlib\n"
            "for m in sys.argv[2:]: importlib.import_module('rheochaos_plot.' + m)\n"
            "print(matplotlib.get_backend())")
    r = subprocess.run([sys.executable, "-c", code, str(package), *modules], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == "svg", f"a plotting module changed the backend to {r.stdout.strip()}"


def test_the_figures_style_does_not_leak_into_the_callers_rcparams(tmp_path):
    """phase_diagram.figure and strain_rate_series.main draw in their own style (serif, ...) and
    leave a notebook's rcParams as they were (they used to rcParams.update them)."""
    code = ("import sys, matplotlib; matplotlib.use('Agg'); sys.path.append(sys.argv[1])\n"
            "import matplotlib.pyplot as plt, rheochaos\n"
            "from rheochaos_plot import phase_diagram, strain_rate_series\n"
            "before = dict(plt.rcParams)\n"
            "d = rheochaos.phase_diagram(phi_points=21, path_points=20, length=[5])\n"
            "paths = [rheochaos.flowcurve(phi=p, sigma_min=d['sigma_range'][0], sigma_max=d['sigma_range'][1], points=20)"
            " for p in d['paths']]\n"
            "fig = phase_diagram.figure(phase_diagram.from_report(d, paths))\n"
            "drawn = fig.axes[0].xaxis.label.get_fontfamily()\n"
            "rheochaos.integrate(t_end=5.0, points=20, output_interval=0.5, output=sys.argv[2])\n"
            "strain_rate_series.main([sys.argv[2], '-o', sys.argv[2] + '/rate.png'])\n"
            "changed = sorted(k for k in before if k != 'backend' and plt.rcParams[k] != before[k])\n"
            "print(drawn, changed)")
    package = Path(__file__).resolve().parents[1]
    r = subprocess.run([sys.executable, "-c", code, str(package), str(tmp_path / "run")], capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip().splitlines()[-1] == "['serif'] []", r.stdout


def test_flow_curve_fit_directory_and_residual_plot(tmp_path, cli_run):
    """fit_flowcurve(output=DIR) writes the directory `fit flowcurve --output` writes (the same
    fit.json), residuals.csv holds the fit's normalised residuals, and the residual plot is
    drawn from it; a directory without a fit is refused in one line."""
    import csv
    import json

    rng = np.random.default_rng(3)
    curves, files = [], []
    for k, (phi, a) in enumerate([(0.78, 0.9), (0.79, 0.65), (0.80, 0.45)]):
        sigma = np.logspace(-2.5, 0.3, 14)
        err = 0.01 * (a * np.sqrt(sigma) + sigma ** 2)
        gdot = a * np.sqrt(sigma) - 1.0 * sigma + 1.0 * sigma ** 2 + err * rng.standard_normal(sigma.size)
        path = tmp_path / f"curve{k}.csv"
        with open(path, "w") as f:
            f.write(f"# phi: {phi}\nsigma,gdot,gdot_err\n")
            f.writelines(f"{s!r},{g!r},{e!r}\n" for s, g, e in zip(sigma, gdot, err))
        files.append(path)
    py_dir, cli_dir = tmp_path / "py", tmp_path / "cli"
    result = rheochaos.fit_flowcurve(files, output=py_dir)
    assert sorted(p.name for p in py_dir.iterdir()) == ["fit.json", "model.toml", "residuals.csv"]
    assert json.loads((py_dir / "fit.json").read_text())["a"] == result["a"]
    with open(py_dir / "residuals.csv") as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    assert [float(r["residual"]) for r in rows] == pytest.approx([x for s in result["residuals"] for x in s], rel=1e-12)
    r = cli_run("fit", "flowcurve", *map(str, files), "--output", str(cli_dir))
    assert r.returncode == 0, r.stderr
    assert json.loads((cli_dir / "fit.json").read_text()) == json.loads((py_dir / "fit.json").read_text())

    script = Path(__file__).resolve().parents[1] / "rheochaos_plot" / "flow_curve_fit.py"
    r = subprocess.run([sys.executable, str(script), str(py_dir)], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    png = Path(r.stdout.strip())
    assert png == py_dir / "residuals.png" and png.stat().st_size > 10000
    bad = subprocess.run([sys.executable, str(script), str(tmp_path)], capture_output=True, text=True, timeout=60)
    assert bad.returncode == 2 and "fit.json" in bad.stderr and "Traceback" not in bad.stderr
