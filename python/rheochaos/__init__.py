"""rheochaos: the hydrodynamic model of frictional granular flow of Grob, Zippelius and
Heussinger, "Rheological chaos of frictional grains", from Python.

Every function calls the same library entry points as the ``rheochaos`` command-line tool; its
keyword arguments are named like the command's flags (``--plate-mass`` -> ``plate_mass``) and it
returns a dict with the fields of the command's ``--json`` output.

Model keyword arguments, accepted by every function that uses the model (defaults in brackets):
    b [1], c [1], gamma [1e-3]      flow curve gdot = a(phi) sigma^1/2 - b sigma + c sigma^2,
                                    relaxation constant Gamma
    law ['power'] | 'table' | 'constant'   the a(phi) law (constant when a is given)
    a                               constant law: a(phi) = a at every phi
    a_c [critical a of b, c], phi_c [0.795], phi_sigma [0.8003], phi_eta [0.819], beta [from phi_sigma]
                                    power law a = a_c ((phi_eta - phi)/(phi_eta - phi_c))^beta
    law_table                       table law: path of a file of (phi, a) rows
    negative_stress ['odd'] | 'reject'
    relaxation ['absolute'] | 'literal' | 'positive'
Bad values raise ValueError with the same one-line message as the CLI.
"""
from __future__ import annotations

from typing import Any, Optional, Sequence

from . import _core

__version__: str = _core.__version__
ModelSpec = _core.ModelSpec

_MODEL_KEYS = ("b", "c", "gamma", "law", "a", "a_c", "phi_c", "phi_sigma", "phi_eta", "beta",
               "law_table", "negative_stress", "relaxation")


def model(**kwargs: Any) -> ModelSpec:
    """A ModelSpec from the model keyword arguments (see the module docstring); validated."""
    unknown = sorted(set(kwargs) - set(_MODEL_KEYS))
    if unknown:
        raise TypeError(f"unknown model argument(s): {', '.join(unknown)}")
    spec = ModelSpec()
    table = kwargs.pop("law_table", None)
    for key, value in kwargs.items():
        if value is None:
            continue
        setattr(spec, key, value)
    if table is not None:
        spec.table_phi, spec.table_a = _read_law_table(table)
    spec.validate()
    return spec


def _read_law_table(path: str) -> tuple[list[float], list[float]]:
    rows = []
    with open(path, encoding="utf-8") as f:
        for line in f:
            line = line.split("#", 1)[0].strip()
            if line:
                fields = line.replace(",", " ").split()
                if len(fields) < 2:
                    raise ValueError(f"a(phi) table '{path}' needs two columns (phi, a)")
                rows.append((float(fields[0]), float(fields[1])))
    return [r[0] for r in rows], [r[1] for r in rows]


def _split(kwargs: dict[str, Any]) -> tuple[ModelSpec, dict[str, Any]]:
    model_kwargs = {k: kwargs.pop(k) for k in list(kwargs) if k in _MODEL_KEYS}
    if kwargs:
        raise TypeError(f"unexpected argument(s): {', '.join(sorted(kwargs))}")
    return model(**model_kwargs), kwargs


def stability(phi: float = 0.7975, sigma: float = 0.17, k: float = 0.0, state: str = "auto",
              bc: str = "walls", length: Optional[float] = None, plate_mass: float = 0.0,
              k_points: int = 0, k_max: float = 0.0, **model_kwargs: Any) -> dict:
    """Linear stability of stationary flow or of the jammed state at (phi, sigma), as
    ``rheochaos stability --json``: growth rates ``omega`` at wavenumber ``k``
    ([[re, im] hydrodynamic, [re, im] relaxational]), the unstable band ``k_c``, the
    ``onset_frequency``, the ``critical_length`` for boundary condition ``bc``
    (walls | top | plate | rate), the ``regime``, and with ``k_points`` > 0 a ``dispersion``
    table up to ``k_max`` (default 2 k_c). ``state``: auto (flow if it exists) | flow | jammed.
    """
    spec, _ = _split(dict(model_kwargs))
    return _core._stability(spec, phi, sigma, k, state, bc, length, plate_mass, k_points, k_max)


def flowcurve(phi: float = 0.7975, sigma_min: float = 1e-3, sigma_max: float = 2.0, points: int = 200,
              spacing: str = "log", **model_kwargs: Any) -> dict:
    """The flow curve gdot(sigma) at one packing fraction, as ``rheochaos flowcurve --json``:
    coefficients ``a``, ``b``, ``c``, the ``unstable_interval``, ``jammed_interval`` and
    ``time_dependent_interval`` of sigma, and ``rows`` (sigma, gdot, gdot0, dgdot_dsigma, regime).
    """
    spec, _ = _split(dict(model_kwargs))
    return _core._flowcurve(spec, phi, sigma_min, sigma_max, points, spacing)


def phase_diagram(phi_min: float = 0.785, phi_max: float = 0.825, phi_points: int = 801,
                  sigma_min: float = 1e-3, sigma_max: float = 3.0, path_points: int = 400,
                  length: Sequence[float] = (2.0, 5.0, 20.0), bc: str = "walls", plate_mass: float = 0.0,
                  **model_kwargs: Any) -> dict:
    """The (phi, sigma) phase diagram from linear stability, as ``rheochaos phase-diagram --json``:
    ``phi_c``, ``phi_sigma``, ``phi_eta``, ``sigma_c``, ... and ``boundaries``, one entry per phi
    with the ``unstable``, ``jammed`` and ``time_dependent`` stress windows and, per finite
    system size in ``length``, ``time_dependent_finite``.
    """
    spec, _ = _split(dict(model_kwargs))
    return _core._phase_diagram(spec, phi_min, phi_max, phi_points, sigma_min, sigma_max, path_points,
                                [float(x) for x in length], bc, plate_mass)


def spectrum(x, t=None, dt: Optional[float] = None, method: str = "periodogram", segment_length: int = 0,
             resolution: float = 0.0, overlap: float = 0.5, window: str = "hann", detrend: str = "constant",
             average: str = "mean", prominence: float = 10.0, resample: bool = False, t_min: Optional[float] = None,
             column: str = "x") -> dict:
    """Power spectrum, peaks and omega^-2 background of a time series x sampled at times t (or
    every dt), as ``rheochaos spectrum --json``: ``omega_peak``, ``period``, ``fundamental``,
    ``peaks`` (omega, c, prominence, harmonic, independent), ``background``, ``sampling_warning``,
    ... plus the spectrum as NumPy arrays ``omega``, ``c`` (the paper's C(omega), the Fourier
    transform of the autocorrelation) and ``density`` (one-sided; sum(density) * domega is the
    variance). ``method``: periodogram | welch | autocorrelation; non-uniform t is refused
    unless ``resample``; ``t_min`` drops the transient before it.
    """
    import numpy as np

    x = np.ascontiguousarray(x, dtype=float)
    if t is not None:
        t = np.ascontiguousarray(t, dtype=float)
        if t_min is not None:
            keep = t >= t_min
            t, x = t[keep], x[keep]
    elif t_min is not None:
        raise ValueError("t_min needs the sample times t")
    return _core._spectrum(x, t, dt, method, segment_length, resolution, overlap, window, detrend, average,
                           prominence, resample, column)


__all__ = ["__version__", "ModelSpec", "model", "stability", "flowcurve", "phase_diagram", "spectrum"]
