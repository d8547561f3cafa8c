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

import os
from typing import Any, Callable, Optional, Sequence, Union

from . import _core

__version__: str = _core.__version__
ModelSpec = _core.ModelSpec
RunSpec = _core.RunSpec


class IntegrationError(RuntimeError):
    """A model run that failed (the solver gave up, the state diverged, or sigma reached 0 with
    negative_stress='reject'). ``str(e)`` is the library's one-line reason; ``e.t`` the time
    reached; ``e.state`` the last good state (dict: t, y, sigma, w, gdot, unknowns); ``e.result``
    what integrate would have returned (summary, series, checkpoint: the last good state is
    checkpointed where the run was given output=DIR)."""

    def __init__(self, reason: str, result: dict):
        super().__init__(reason)
        self.reason = reason
        self.result = result
        self.state = result.get("state")
        self.t = result.get("t_end")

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


_RUN_KEYS = ("phi", "sigma", "bc", "plate_mass", "rate", "length", "t_end", "initial", "perturbation", "amplitude",
             "mode", "seed", "points", "scheme", "integrator", "linear_solver", "krylov_dimension", "rtol", "atol",
             "max_step", "output_interval")


def _run_spec(**kwargs: Any) -> RunSpec:
    """A RunSpec from run keyword arguments (None: the default); a wrong type raises TypeError."""
    spec = RunSpec()
    for key, value in kwargs.items():
        if key == "initial" and isinstance(value, os.PathLike):
            value = os.fspath(value)
        if value is None and key == "rate":
            continue
        setattr(spec, key, value)
    return spec


def _attach(exception: BaseException, result: dict) -> BaseException:
    """The result reached (and its state, time and checkpoint) as attributes of an exception."""
    exception.result = result
    exception.state = result.get("state")
    exception.t = result.get("t_end")
    exception.checkpoint = result.get("checkpoint")
    return exception


def _raise_interrupt(result: dict) -> dict:
    """Raises what stopped a run (KeyboardInterrupt, an observer's exception) with the result
    attached; returns the result if nothing did."""
    interrupt = result.pop("interrupt", None)
    if interrupt is not None:
        raise _attach(interrupt, result)
    return result


def integrate(phi: float = 0.7975, sigma: float = 0.17, bc: str = "walls", plate_mass: float = 1.0,
              rate: Optional[float] = None, length: float = 10.0, t_end: float = 100.0,
              initial: Union[str, "os.PathLike[str]"] = "flow", perturbation: str = "random",
              amplitude: float = 1e-3, mode: int = 1, seed: int = 1, points: int = 200, scheme: str = "fd2",
              integrator: str = "cvode", linear_solver: str = "auto", krylov_dimension: int = 10,
              rtol: float = 1e-6, atol: float = 1e-9, max_step: float = 0.0, output_interval: float = 1.0,
              output: Union[str, "os.PathLike[str]", None] = None, field_every: int = 1,
              checkpoint_interval: float = 60.0, resume: bool = False, force: bool = False, fields: int = 0,
              observer: Optional[Callable[[dict], Any]] = None, start_from: Optional[dict] = None,
              **model_kwargs: Any) -> dict:
    """Integrates the sigma-w model in time, as ``rheochaos integrate`` with the same flags.

    Physics: ``phi``; imposed stress ``sigma``; ``bc`` walls | top | plate | rate (``plate_mass``
    M of the plate, ``rate`` the imposed mean strain rate of bc='rate'); system size ``length``;
    final time ``t_end``; ``initial`` 'flow' | 'jammed' | path of a profile (fields.h5 or a table
    of [y,] sigma, w); ``perturbation`` random | mode | none of ``amplitude`` (stress units),
    ``mode`` number, ``seed``. Numerics: ``points`` grid nodes, ``scheme`` fd2 | fd4 | spectral,
    ``integrator`` cvode | ida, ``linear_solver`` auto | band | dense | gmres
    (``krylov_dimension``), ``rtol``, ``atol``, ``max_step`` (0: unlimited); an output every
    ``output_interval``. Model keyword arguments: see the module docstring.

    Files: with ``output=DIR`` the run writes what the CLI writes there (time_series.csv,
    fields.h5 every ``field_every``-th output, checkpoint.h5 every ``checkpoint_interval``
    wall-clock seconds and at the end, summary.json); ``resume=True`` continues the run in DIR
    from its checkpoint (give the same arguments; a later ``t_end`` extends it), ``force=True``
    starts over in a DIR that holds a run. Without a directory, ``start_from=result`` continues
    an earlier result's final state (e.g. ``KeyboardInterrupt``'s ``.result``).

    Returns a dict: the fields of ``rheochaos integrate --json`` (t_end reached,
    t_end_requested, stopped, status, failure, mean_gdot, std_gdot, samples, steps, rhs_evals,
    jac_evals, resumed_from, phi, sigma, gamma, bc, scheme, integrator, parameter_fingerprint,
    output) plus ``series`` (NumPy arrays per output time, named like time_series.csv's
    columns: t, mean_gdot, wall_velocity, sigma_min, sigma_max, gdot_min, gdot_max, steps,
    rhs_evals, jac_evals), ``fields`` with ``fields=k`` > 0 (t, y and (time, node) arrays
    sigma, w, gdot of every k-th output), ``state`` (the final state: t, y, sigma, w, gdot,
    unknowns), ``checkpoint`` (its path or None) and ``warnings``.

    ``observer(sample)`` is called at every output time with a dict (t, mean_gdot,
    wall_velocity, sigma_min, sigma_max, gdot_min, gdot_max, and arrays y, sigma, w, gdot). The
    integration runs with the GIL released; it takes the GIL only for the observer and to check
    for signals at each output time.

    Raises ValueError for bad input (the CLI's message), TypeError for a wrong type,
    IntegrationError when the integration fails (with ``.state``, ``.t``, ``.result``).
    Ctrl-C (or an exception raised by the observer) stops the run at the next output time,
    writes its checkpoint when ``output`` was given (continue with ``resume=True``), and
    raises KeyboardInterrupt (or the observer's exception) with ``.result``, ``.state``, ``.t``
    and ``.checkpoint`` attached.
    """
    import numpy as np

    model_spec, _ = _split(dict(model_kwargs))
    spec = _run_spec(phi=phi, sigma=sigma, bc=bc, plate_mass=plate_mass, rate=rate, length=length, t_end=t_end,
                     initial=initial, perturbation=perturbation, amplitude=amplitude, mode=mode, seed=seed,
                     points=points, scheme=scheme, integrator=integrator, linear_solver=linear_solver,
                     krylov_dimension=krylov_dimension, rtol=rtol, atol=atol, max_step=max_step,
                     output_interval=output_interval)
    if observer is not None and not callable(observer):
        raise TypeError(f"observer must be callable, not {type(observer).__name__}")
    unknowns = resume_t = earlier_t = earlier_gdot = None
    if start_from is not None:
        try:
            state, earlier = start_from["state"], start_from.get("series", {})
            unknowns, resume_t = state["unknowns"], float(state["t"])
        except (KeyError, TypeError) as e:
            raise TypeError("start_from must be a result of integrate (with 'state': t and unknowns)") from e
        if "t" in earlier and "mean_gdot" in earlier:
            earlier_t, earlier_gdot = earlier["t"], earlier["mean_gdot"]
    result = _core._integrate(model_spec, spec, "" if output is None else os.fspath(output), bool(resume),
                              bool(force), field_every, checkpoint_interval, fields, observer, unknowns,
                              0.0 if resume_t is None else resume_t, earlier_t, earlier_gdot)
    if start_from is not None and earlier_t is not None:
        keep = np.asarray(earlier_t) <= resume_t
        result["series"] = {name: np.concatenate([np.asarray(start_from["series"][name])[keep], values])
                            for name, values in result["series"].items() if name in start_from["series"]}
    _raise_interrupt(result)
    if result["status"] == "failed":
        raise IntegrationError(result["failure"], result)
    return result


_LYAPUNOV_DOC = """    Lyapunov settings (None: the command's default): ``exponents`` K, ``transient`` time
    discarded first, ``t_max`` / ``t_min`` longest / shortest averaging time, ``tolerance`` and
    ``absolute_tolerance`` (stop when every error <= max(tolerance |lambda|, absolute_tolerance)),
    ``qr_interval`` (0: chosen in the transient), ``blocks`` batch means for the error bars."""


def _lyapunov_args(**kwargs: Any) -> Any:
    args = _core.LyapunovArgs()
    for key, value in kwargs.items():
        setattr(args, key, value)
    return args


def lyapunov(phi: float = 0.7975, sigma: float = 0.17, bc: str = "walls", plate_mass: float = 1.0,
             rate: Optional[float] = None, length: float = 10.0, initial: str = "flow", perturbation: str = "random",
             amplitude: float = 1e-3, mode: int = 1, seed: int = 1, points: int = 200, scheme: str = "fd2",
             rtol: float = 1e-6, atol: float = 1e-9, max_step: float = 0.0, system: str = "model", size: int = 40,
             forcing: float = 8.0, exponents: Optional[int] = None, transient: Optional[float] = None,
             t_max: Optional[float] = None, t_min: Optional[float] = None, tolerance: Optional[float] = None,
             absolute_tolerance: Optional[float] = None, qr_interval: Optional[float] = None,
             blocks: Optional[int] = None, observer: Optional[Callable[[dict], Any]] = None,
             **model_kwargs: Any) -> dict:
    """The K largest Lyapunov exponents of a model run (integrate's run arguments) or of a
    validation ``system`` ('lorenz', or 'lorenz96' of ``size`` variables and ``forcing``), as
    ``rheochaos lyapunov --json``: lambda (largest first), lambda_err, kaplan_yorke,
    t_transient, t_average, t_end, qr_interval, intervals, blocks, trace_average, lambda_sum,
    converged, stopped, steps, rhs_evals (and for the model phi, sigma, gamma, length, points).

{doc}

    ``observer(progress)`` is called after every QR interval with a dict (t, transient,
    t_average, qr_interval, lambda, lambda_err); the run releases the GIL. Ctrl-C (or an
    exception of the observer) ends it at the next interval and raises KeyboardInterrupt (or
    that exception) with the estimates so far as ``.result``. Bad input raises ValueError.
    """
    model_spec, _ = _split(dict(model_kwargs))
    spec = _run_spec(phi=phi, sigma=sigma, bc=bc, plate_mass=plate_mass, rate=rate, length=length, initial=initial,
                     perturbation=perturbation, amplitude=amplitude, mode=mode, seed=seed, points=points,
                     scheme=scheme, rtol=rtol, atol=atol, max_step=max_step)
    args = _lyapunov_args(exponents=exponents, transient=transient, t_max=t_max, t_min=t_min, tolerance=tolerance,
                          absolute_tolerance=absolute_tolerance, qr_interval=qr_interval, blocks=blocks)
    return _raise_interrupt(_core._lyapunov(model_spec, spec, args, system, size, forcing, observer))


def classify(phi: float = 0.7975, sigma: float = 0.17, bc: str = "walls", plate_mass: float = 1.0,
             rate: Optional[float] = None, length: float = 10.0, initial: str = "flow", perturbation: str = "random",
             amplitude: float = 1e-3, mode: int = 1, seed: int = 1, points: int = 200, scheme: str = "fd2",
             rtol: float = 1e-6, atol: float = 1e-9, max_step: float = 0.0, sample_interval: float = 0.0,
             exponents: Optional[int] = None, transient: Optional[float] = None, t_max: Optional[float] = None,
             t_min: Optional[float] = None, tolerance: Optional[float] = None,
             absolute_tolerance: Optional[float] = None, qr_interval: Optional[float] = None,
             blocks: Optional[int] = None, observer: Optional[Callable[[dict], Any]] = None,
             **model_kwargs: Any) -> dict:
    """Classifies a model run (integrate's run arguments) as stationary, jammed, periodic,
    quasi-periodic or chaotic, as ``rheochaos classify --json``: class, period, multiplicity,
    lambda, lambda_err, zero_one_K, return_time, maxima, mean, std, notes, omega_peak,
    mean_gdot, std_gdot, sample_interval, samples, t_transient, t_average, lyapunov (the
    Lyapunov run), phi, sigma, gamma, length, points; plus ``mean_gdot_series`` (NumPy: <gdot>
    every sample_interval over the averaging window). ``sample_interval`` 0: 2 pi/(20 onset
    frequency).

{doc}

    ``observer``, Ctrl-C and errors as for lyapunov().
    """
    model_spec, _ = _split(dict(model_kwargs))
    spec = _run_spec(phi=phi, sigma=sigma, bc=bc, plate_mass=plate_mass, rate=rate, length=length, initial=initial,
                     perturbation=perturbation, amplitude=amplitude, mode=mode, seed=seed, points=points,
                     scheme=scheme, rtol=rtol, atol=atol, max_step=max_step)
    args = _lyapunov_args(exponents=exponents, transient=transient, t_max=t_max, t_min=t_min, tolerance=tolerance,
                          absolute_tolerance=absolute_tolerance, qr_interval=qr_interval, blocks=blocks)
    return _raise_interrupt(_core._classify(model_spec, spec, args, sample_interval, observer))


lyapunov.__doc__ = lyapunov.__doc__.replace("{doc}", _LYAPUNOV_DOC)
classify.__doc__ = classify.__doc__.replace("{doc}", _LYAPUNOV_DOC)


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


__all__ = ["__version__", "ModelSpec", "RunSpec", "IntegrationError", "model", "stability", "flowcurve",
           "phase_diagram", "spectrum", "integrate", "lyapunov", "classify"]
