"""lyapunov, classify, fit_flowcurve, fit_gamma: the commands' --json from Python."""
import math
import pathlib

import numpy as np
import pytest

import rheochaos
from conftest import assert_same, cli_fields

RUN = dict(points=30, transient=20.0, t_max=60.0)
RUN_FLAGS = ["--points", "30", "--transient", "20", "--t-max", "60", "--scheme", "fd4"]  # see test_integrate


def test_lyapunov_is_the_cli_json(cli):
    py = rheochaos.lyapunov(sigma=0.15, exponents=2, **RUN)
    ref = cli("lyapunov", "--sigma", "0.15", "--exponents", "2", *RUN_FLAGS)
    assert_same(*cli_fields(py, ref))
    assert len(py["lambda"]) == 2 and py["phi"] == 0.7975


def test_lyapunov_of_the_lorenz_system_is_the_cli_json(cli):
    py = rheochaos.lyapunov(system="lorenz", exponents=3, transient=10.0, t_max=40.0)
    ref = cli("lyapunov", "--system", "lorenz", "--exponents", "3", "--transient", "10", "--t-max", "40")
    assert_same(*cli_fields(py, ref))
    assert py["lambda"][0] > 0.5  # lambda_1 = 0.906 for the classic parameters


def test_classify_is_the_cli_json(cli):
    py = rheochaos.classify(t_min=30.0, **RUN)
    ref = cli("classify", "--t-min", "30", *RUN_FLAGS)
    assert_same(*cli_fields(py, ref))
    assert py["class"] == "periodic"
    assert py["mean_gdot_series"].size == py["samples"]
    assert math.isclose(py["mean_gdot_series"].mean(), py["mean_gdot"], rel_tol=1e-9)


def test_lyapunov_observer_and_keyboard_interrupt():
    seen = []

    def observer(p):
        seen.append(p["t"])
        if len(seen) == 3:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt) as info:
        rheochaos.lyapunov(observer=observer, **RUN)
    r = info.value.result
    assert r["stopped"] is True and r["t_end"] == pytest.approx(seen[-1])
    assert len(seen) == 3


@pytest.mark.parametrize("kwargs,named", [(dict(exponents=0), "exponents"), (dict(blocks=1), "blocks"),
                                          (dict(t_max=math.nan), "t_max|time"), (dict(system="henon"), "henon"),
                                          (dict(points=1), "points")])
def test_lyapunov_bad_input(kwargs, named):
    with pytest.raises(ValueError, match=named):
        rheochaos.lyapunov(**{**RUN, **kwargs})


def test_lyapunov_wrong_types():
    for kwargs in (dict(exponents=1.5), dict(transient="long"), dict(points=None)):
        with pytest.raises(TypeError):
            rheochaos.lyapunov(**{**RUN, **kwargs})


def model_curves(phis=(0.77, 0.78, 0.785, 0.79)):
    curves = []
    for phi in phis:
        rows = rheochaos.flowcurve(phi=phi, sigma_min=0.01, sigma_max=1.0, points=14)["rows"]
        curves.append(dict(sigma=np.array([r["sigma"] for r in rows]), gdot=np.array([r["gdot"] for r in rows]),
                           phi=phi))
    return curves


def write_curve(path, curve):
    with open(path, "w", encoding="utf-8") as f:
        f.write(f"# phi: {curve['phi']}\nsigma,gdot\n")
        for s, g in zip(curve["sigma"], curve["gdot"]):
            f.write(f"{s!r},{g!r}\n")
    return path


def test_fit_flowcurve_recovers_the_model_and_is_the_cli_json(cli, tmp_path):
    curves = model_curves()
    files = [write_curve(tmp_path / f"c{k}.csv", c) for k, c in enumerate(curves)]
    from_files = rheochaos.fit_flowcurve(files)
    ref = cli("fit", "flowcurve", *map(str, files))
    assert_same(*cli_fields(from_files, ref))
    assert from_files["b"] == pytest.approx(1.0, rel=1e-6) and from_files["c"] == pytest.approx(1.0, rel=1e-6)
    assert from_files["phi_eta"] == pytest.approx(0.819, rel=1e-4)  # the package's a(phi) law
    from_arrays = rheochaos.fit_flowcurve(curves)
    assert from_arrays["a"] == pytest.approx(from_files["a"], rel=1e-9)


def test_fit_flowcurve_jammed_points_are_constraints_as_in_the_cli(cli, tmp_path):
    # s-shaped (a = 0.3, b = c = 1): the points where g < 0 are at rest, flagged or found by rate.
    sigma = np.array([0.01, 0.02, 0.04, 0.07, 0.2, 0.35, 0.5, 0.8, 1.1, 1.5, 2.0])
    g = 0.3 * np.sqrt(sigma) - sigma + sigma**2
    jammed = g < 0
    gdot = np.where(jammed, 0.0, g)
    err = np.where(jammed, 0.0, 0.02 * g)
    path = tmp_path / "rate.csv"
    with open(path, "w", encoding="utf-8") as f:
        f.write("sigma,gdot,gdot_err\n")
        for row in zip(sigma, gdot, err):
            f.write(",".join(repr(float(x)) for x in row) + "\n")
    by_rate = rheochaos.fit_flowcurve([path], phi=[0.81], jammed_below=1e-9)
    ref = cli("fit", "flowcurve", str(path), "--phi", "0.81", "--jammed-below", "1e-9")
    assert_same(*cli_fields(by_rate, ref))
    assert len(by_rate["constraints"]) == 3 and all(k["g"] < 0 for k in by_rate["constraints"])
    assert by_rate["a"][0] == pytest.approx(0.3, rel=1e-5)
    by_flag = rheochaos.fit_flowcurve(dict(sigma=sigma, gdot=gdot, gdot_err=err, jammed=jammed, phi=0.81))
    assert by_flag["a"][0] == pytest.approx(by_rate["a"][0], rel=1e-9) and by_flag["points"] == 8
    with pytest.raises(ValueError, match="jammed"):
        rheochaos.fit_flowcurve(dict(sigma=sigma, gdot=gdot, jammed=jammed[:-1], phi=0.81))


def test_model_units_are_the_fits_conversion():
    # the fit's --json conversion for its own b, c and --density, and the scales' definitions
    sigma = np.geomspace(0.01, 1.0, 12)
    gdot = 0.3 * np.sqrt(sigma) - 0.5 * sigma + 2.0 * sigma**2
    fit = rheochaos.fit_flowcurve([dict(sigma=sigma, gdot=gdot, phi=0.8)], ignore_errors=True, density=1.5)
    u = rheochaos.model_units(fit["b"], fit["c"], density=1.5)
    for key in ("stress_unit", "rate_unit", "time_unit", "length_unit", "plate_mass_unit", "density"):
        assert math.isclose(u[key], fit[key], rel_tol=1e-12), key
    u = rheochaos.model_units(0.5, 2.0, density=1.5)
    assert math.isclose(u["stress_unit"], 0.25) and math.isclose(u["rate_unit"], 0.125)
    assert math.isclose(u["length_unit"], math.sqrt(0.25 / 1.5) / 0.125)
    assert math.isclose(u["plate_mass_unit"], 1.5 * u["length_unit"])
    bare = rheochaos.model_units(0.5, 2.0)
    assert math.isnan(bare["length_unit"]) and bare["density"] is None
    for bad in (dict(b=0.0, c=1.0), dict(b=1.0, c=-1.0), dict(b=1.0, c=1.0, density=0.0)):
        with pytest.raises(ValueError):
            rheochaos.model_units(**bad)


def test_fit_flowcurve_bad_data():
    good = model_curves((0.78,))[0]
    with pytest.raises(ValueError, match="sigma"):
        rheochaos.fit_flowcurve({**good, "sigma": np.r_[good["sigma"][:-1], np.nan]})
    with pytest.raises(ValueError, match="dimension"):
        rheochaos.fit_flowcurve({**good, "gdot": np.ones((2, 7))})
    with pytest.raises(ValueError):
        rheochaos.fit_flowcurve({**good, "gdot": ["fast"] * 14})
    with pytest.raises(ValueError, match="phi given"):
        rheochaos.fit_flowcurve([good], phi=[0.7, 0.8])
    with pytest.raises(ValueError, match="no flow curve"):
        rheochaos.fit_flowcurve([])
    with pytest.raises(ValueError, match="missing.csv"):
        rheochaos.fit_flowcurve("missing.csv")
    with pytest.raises(TypeError):
        rheochaos.fit_flowcurve([None])
    with pytest.raises(TypeError):
        rheochaos.fit_flowcurve({**good, "speed": 1})


def step_response(tmp_path):
    """A model run after a stress step 0.3 -> 0.4 at phi = 0.78, Gamma = 0.03: stationary flow
    at 0.3 (w = b sigma), driven at 0.4 (a profile file as the initial state)."""
    profile = tmp_path / "before.csv"
    with open(profile, "w", encoding="utf-8") as f:
        f.write("sigma,w\n" + "0.3,0.3\n" * 17)
    r = rheochaos.integrate(phi=0.78, sigma=0.4, length=1.0, points=17, initial=str(profile), perturbation="none",
                            gamma=0.03, t_end=0.3, output_interval=0.01, rtol=1e-9, atol=1e-12,
                            output=tmp_path / "step")
    return r, tmp_path / "step" / "time_series.csv"


def test_fit_gamma_recovers_gamma_and_is_the_cli_json(cli, tmp_path):
    run, series = step_response(tmp_path)
    py = rheochaos.fit_gamma(series, phi=0.78, sigma_before=0.3, sigma=0.4, length=1.0, points=17)
    ref = cli("fit", "gamma", str(series), "--phi", "0.78", "--sigma-before", "0.3", "--sigma", "0.4", "--length", "1",
              "--points", "17")
    assert_same(*cli_fields(py, ref), rel=1e-9)
    assert py["gamma"] == pytest.approx(0.03, rel=1e-3)
    arrays = rheochaos.fit_gamma(t=run["series"]["t"], gdot=run["series"]["mean_gdot"], phi=0.78, sigma_before=0.3,
                                 sigma=0.4, length=1.0, points=17)
    assert arrays["gamma"] == pytest.approx(py["gamma"], rel=1e-9)


def test_fit_gamma_statistics_recovers_gamma_and_is_the_cli_json(cli, tmp_path):
    """The model's own periodic run (phi 0.7975, sigma 0.17, L 10, 32 nodes, Gamma 1e-3, seed 2)
    from t = 100 to 200, fitted with seed-1 runs."""
    run = rheochaos.integrate(sigma=0.17, points=32, seed=2, gamma=1e-3, t_end=200, output_interval=0.1,
                              output=tmp_path / "run")
    series = tmp_path / "run" / "time_series.csv"
    kw = dict(sigma=0.17, points=32, t_start=100, gamma_min=5e-4, gamma_max=2e-3, scan_points=5)
    py = rheochaos.fit_gamma_statistics(series, **kw)
    ref = cli("fit", "gamma", str(series), "--from", "statistics", "--sigma", "0.17", "--points", "32", "--t-step", "100",
              "--gamma-min", "5e-4", "--gamma-max", "2e-3", "--scan-points", "5")
    assert_same(*cli_fields(py, ref), rel=1e-9)
    assert py["gamma"] == pytest.approx(1e-3, abs=2 * py["gamma_err"])
    arrays = rheochaos.fit_gamma_statistics(t=run["series"]["t"], gdot=run["series"]["mean_gdot"], **kw)
    assert arrays["gamma"] == pytest.approx(py["gamma"], rel=1e-6)
    # data_statistics are rheochaos.series_statistics of the rows after t_start
    t, gdot = np.asarray(run["series"]["t"]), np.asarray(run["series"]["mean_gdot"])
    after = t > 100
    statistics = rheochaos.series_statistics(gdot[after], t=t[after])
    statistics.pop("dt")
    assert arrays["data_statistics"] == statistics
    centroid = rheochaos.fit_gamma_statistics(series, frequency="centroid", omega_max=5.0, **kw)
    ref = cli("fit", "gamma", str(series), "--from", "statistics", "--sigma", "0.17", "--points", "32", "--t-step", "100",
              "--gamma-min", "5e-4", "--gamma-max", "2e-3", "--scan-points", "5", "--frequency", "centroid",
              "--omega-max", "5")
    assert_same(*cli_fields(centroid, ref), rel=1e-9)
    assert centroid["omega_max"] == 5.0 and py["omega_max"] is None
    assert [s["name"] for s in centroid["statistics"]] == ["mean_gdot", "std_gdot", "omega_centroid"]
    independent = rheochaos.fit_gamma_statistics(series, correlated=False, **kw)
    assert independent["chi2"] != py["chi2"]  # the correlations enter chi2
    with pytest.raises(ValueError, match="'median' is not one of none, peak, centroid"):
        rheochaos.fit_gamma_statistics(series, frequency="median", **kw)
    with pytest.raises(ValueError, match="samples"):
        rheochaos.fit_gamma_statistics(t=np.arange(20.0), gdot=np.ones(20), sigma=0.17)
    with pytest.raises(ValueError, match="omega_max = -1"):
        rheochaos.fit_gamma_statistics(series, omega_max=-1.0, **kw)
    with pytest.raises(TypeError):
        rheochaos.fit_gamma_statistics(t=np.arange(20.0), gdot=np.ones(20), sigma=0.17, gamma=0.1)


def test_fit_gamma_bad_input():
    t = np.linspace(0.01, 0.3, 30)
    with pytest.raises(ValueError, match="flowing"):
        rheochaos.fit_gamma(t=t, gdot=np.ones(30), phi=0.81, sigma_before=0.3, sigma=0.4)
    with pytest.raises(ValueError, match="length"):
        rheochaos.fit_gamma(t=t, gdot=np.ones(29), sigma_before=0.3, sigma=0.4)
    with pytest.raises(ValueError, match="file or"):
        rheochaos.fit_gamma(sigma_before=0.3, sigma=0.4)
    with pytest.raises(TypeError):
        rheochaos.fit_gamma(t=t, gdot=np.ones(30), sigma_before=None, sigma=0.4)
    with pytest.raises(TypeError):
        rheochaos.fit_gamma(t=t, gdot=np.ones(30), sigma_before=0.3, sigma=0.4, gamma=0.1)


LAMMPS_LOGS = pathlib.Path(__file__).resolve().parents[2] / "tests" / "data" / "lammps"


def test_fits_read_lammps_logs_as_the_cli(cli):
    """Logs of real lmp runs of exported decks (tests/data/lammps): the readers of fit flowcurve
    and fit gamma, from Python."""
    logs = sorted(LAMMPS_LOGS.glob("rate_*.log"))
    assert len(logs) == 5
    py = rheochaos.fit_flowcurve(logs)
    ref = cli("fit", "flowcurve", *map(str, logs))
    assert_same(*cli_fields(py, ref))
    assert py["phi"] == [0.78] and py["points"] == 5
    step = LAMMPS_LOGS / "stress_step.log"
    kw = dict(a=0.0065, b=0.438, c=146.0, sigma_before=0.01, sigma=0.02, t_step=50.0, bc="top", length=8.17, points=17)
    gamma = rheochaos.fit_gamma(step, **kw)
    ref = cli("fit", "gamma", str(step), "--a", "0.0065", "--b", "0.438", "--c", "146", "--sigma-before", "0.01",
              "--sigma", "0.02", "--t-step", "50", "--bc", "top", "--length", "8.17", "--points", "17")
    assert_same(*cli_fields(gamma, ref), rel=1e-9)
    assert gamma["points"] == 100
    with pytest.raises(ValueError, match="stress-controlled LAMMPS run"):
        rheochaos.fit_flowcurve([step])
    with pytest.raises(ValueError, match="rate-controlled LAMMPS run"):
        rheochaos.fit_gamma(logs[0], **kw)
    with pytest.raises(ValueError, match="--format 'xml'"):
        rheochaos.fit_flowcurve(logs, format="xml")
