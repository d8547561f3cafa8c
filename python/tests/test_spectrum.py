"""rheochaos.spectrum on arrays gives what `rheochaos spectrum FILE --json` gives on the file."""
import math

import numpy as np
import pytest

import rheochaos
from test_stability import assert_same


def two_tone(n=4000, dt=0.05):
    t = np.arange(n) * dt
    return t, np.sin(1.7 * t) + 0.3 * np.sin(1.7 * math.sqrt(5) * t)


def test_matches_the_cli_on_the_same_series(tmp_path, cli):
    t, x = two_tone()
    path = tmp_path / "series.csv"
    np.savetxt(path, np.column_stack([t, x]), delimiter=",", header="t,gdot", comments="", fmt="%.17g")
    py = rheochaos.spectrum(x, t=t, column="gdot")
    for key in ("omega", "c", "density"):
        py.pop(key)
    printed = cli("spectrum", str(path), "--column", "gdot")
    printed["file"] = None
    assert_same(py, printed)


def test_arrays_satisfy_parseval_and_find_both_tones():
    t, x = two_tone()
    r = rheochaos.spectrum(x, dt=t[1] - t[0], window="boxcar")  # the raw periodogram of the fluctuations
    assert isinstance(r["omega"], np.ndarray) and r["omega"].shape == r["c"].shape
    domega = r["omega"][1] - r["omega"][0]
    assert np.sum(r["density"]) * domega == pytest.approx(np.var(x), rel=1e-10)
    hann = rheochaos.spectrum(x, dt=t[1] - t[0])
    assert hann["omega_peak"] == pytest.approx(1.7, abs=hann["resolution"])
    found = sorted(p["omega"] for p in hann["peaks"])
    assert found == pytest.approx([1.7, 1.7 * math.sqrt(5)], abs=hann["resolution"])


@pytest.mark.parametrize("kwargs,named", [
    (dict(x=[1.0, float("nan"), 2.0] * 100, dt=0.1), "NaN|nan"),
    (dict(x=[1.0, 2.0], dt=0.1), "sample|short|least"),
    (dict(x=np.zeros((10, 2)), dt=0.1), "one-dimensional"),
    (dict(x=np.ones(100)), "dt"),
    (dict(x=np.ones(100), dt=-1.0), "dt"),
    (dict(x=np.ones(100), t=np.r_[np.arange(50), np.arange(50) + 60.5]), "uniform|interval"),
    (dict(x=np.ones(100), dt=0.1, method="fourier"), "fourier"),
])
def test_bad_series_raise_value_error(kwargs, named):
    with pytest.raises(ValueError, match=named):
        rheochaos.spectrum(**kwargs)


def test_series_statistics_with_errors_and_a_band():
    """rheochaos.series_statistics is analysis::series_statistics: mean, std and the two
    frequencies with batch-means errors, and a band that picks the slow line of two."""
    t, x = two_tone()  # sin(1.7 t) + 0.3 sin(3.80 t)
    s = rheochaos.series_statistics(x, t=t)
    assert s["samples"] == 4000 and s["dt"] == pytest.approx(0.05)
    assert s["mean"] == pytest.approx(0.0, abs=3 * s["mean_err"] + 1e-12)
    assert s["std"] == pytest.approx(math.sqrt(0.5 + 0.045), abs=3 * s["std_err"] + 1e-12)
    assert s["omega_peak"] == pytest.approx(1.7, abs=3 * s["omega_peak_err"])
    assert len(s["block_mean"]) == 8 and len(s["block_std"]) == 8 and len(s["block_centroid"]) == 8
    assert s["omega_centroid"] == pytest.approx((0.5 * 1.7 + 0.045 * 1.7 * math.sqrt(5)) / 0.545, abs=0.05)
    high = rheochaos.series_statistics(x, dt=0.05, omega_min=3.0)
    assert high["omega_peak"] == pytest.approx(1.7 * math.sqrt(5), abs=3 * high["omega_peak_err"])
    assert high["omega_centroid"] > 3.0
    assert rheochaos.series_statistics(x, dt=0.05, omega_min=2.0, omega_max=3.0)["omega_peak"] is None
    late = rheochaos.series_statistics(x, t=t, t_min=100.0)
    assert late["samples"] == 2000
    with pytest.raises(ValueError, match="omega_max = 1 is not above omega_min = 2"):
        rheochaos.series_statistics(x, dt=0.05, omega_min=2.0, omega_max=1.0)
    with pytest.raises(ValueError, match="not uniformly sampled"):
        rheochaos.series_statistics(x, t=t + 0.01 * (np.arange(t.size) % 5 == 2))
    with pytest.raises(ValueError, match="t_min needs"):
        rheochaos.series_statistics(x, dt=0.05, t_min=1.0)
    with pytest.raises(ValueError, match="blocks"):
        rheochaos.series_statistics(x, dt=0.05, blocks=1)
