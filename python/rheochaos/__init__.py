"""rheochaos: the hydrodynamic model of frictional granular flow of Grob, Zippelius and
Heussinger, "Rheological chaos of frictional grains", from Python.

Every function calls the same library entry points as the ``rheochaos`` command-line tool; its
keyword arguments are named like the command's flags (``--plate-mass`` -> ``plate_mass``) and it
returns a dict with the fields of the command's ``--json`` output.

    stability, flowcurve, phase_diagram     linear stability (stability, flowcurve, phase-diagram)
    integrate                               a run of the model in time (integrate)
    lyapunov, classify                      Lyapunov exponents, classification of a run
    sweep                                   classified runs over a grid (sweep)
    spectrum                                power spectrum of a time series (spectrum)
    series_statistics                       mean, std and frequencies with batch-means errors (fit gamma --from statistics)
    fit_flowcurve, fit_gamma                fits to data (fit flowcurve, fit gamma)
    fit_gamma_statistics                    Gamma from a stress-controlled run (fit gamma --from statistics)
    model_units                             the model's units (b = c = 1) in a fit's data units
    dem_shear, dem_flowcurve, dem_stress    DEM protocols (dem shear, dem flowcurve, dem stress)

Runs return their series and states as NumPy arrays too, take ``observer`` callables, release
the GIL while they run and stop on Ctrl-C (KeyboardInterrupt, with the result reached attached
as ``.result``; checkpointed where an ``output`` directory was given). A failed integration
raises IntegrationError, a fit without a valid model FitError.

Model keyword arguments, accepted by every function that uses the model (defaults in brackets):
    b [1], c [1], gamma [1e-3]      flow curve gdot = a(phi) sigma^1/2 - b sigma + c sigma^2,
                                    relaxation constant Gamma
    law ['power'] | 'table' | 'constant'   the a(phi) law (constant when a is given)
    a                               constant law: a(phi) = a at every phi
    a_c [critical a of b, c], phi_c [0.795], phi_sigma [0.8003], phi_eta [0.819], beta [from phi_sigma]
                                    power law a = a_c ((phi_eta - phi)/(phi_eta - phi_c))^beta
    law_table                       table law: path of a file of (phi, a) rows
    negative_stress ['odd'] | 'reject'
    relaxation ['braked'] | 'absolute' | 'literal' | 'positive'
    brake_width [1e-4]              braked: width of its rounded corners (0: sharp)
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
               "law_table", "negative_stress", "relaxation", "brake_width")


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


class FitError(RuntimeError):
    """A fit that gave no valid model (did not converge, or c ran to its bound 0): what the CLI
    reports with exit code 1. ``e.result`` is the dict of the best point (the command's --json)."""

    def __init__(self, message: str, result: dict):
        super().__init__(message)
        self.result = result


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
              amplitude: float = 1e-3, mode: int = 1, seed: int = 1, points: int = 100, scheme: str = "fd4",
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
        state = start_from.get("state") if isinstance(start_from, dict) else None
        if not isinstance(state, dict) or "unknowns" not in state or "t" not in state:
            raise TypeError("start_from must be a result of integrate (a dict with 'state': t and unknowns)")
        unknowns, resume_t = np.ascontiguousarray(state["unknowns"], dtype=float), float(state["t"])
        earlier = start_from.get("series")
        if isinstance(earlier, dict) and "t" in earlier and "mean_gdot" in earlier:
            earlier_t = np.ascontiguousarray(earlier["t"], dtype=float)
            earlier_gdot = np.ascontiguousarray(earlier["mean_gdot"], dtype=float)
    result = _core._integrate(model_spec, spec, "" if output is None else os.fspath(output), bool(resume),
                              bool(force), field_every, checkpoint_interval, fields, observer, unknowns,
                              0.0 if resume_t is None else resume_t, earlier_t, earlier_gdot)
    if earlier_t is not None:
        keep = earlier_t <= resume_t
        try:
            result["series"] = {name: np.concatenate([np.asarray(earlier[name], dtype=float)[keep], values])
                                for name, values in result["series"].items() if name in earlier}
        except (IndexError, ValueError):  # an earlier series of another shape: this call's only
            pass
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
             amplitude: float = 1e-3, mode: int = 1, seed: int = 1, points: int = 100, scheme: str = "fd4",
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
             amplitude: float = 1e-3, mode: int = 1, seed: int = 1, points: int = 100, scheme: str = "fd4",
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

    ``observer``, Ctrl-C (KeyboardInterrupt with ``.result``) and errors as for lyapunov().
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


def _read_sweep_file(path: str) -> dict:
    """The rows of a sweep file as columns: NumPy arrays of its numbers, lists of its texts."""
    import numpy as np

    columns = list(_core._sweep_columns())
    rows = []
    with open(path, encoding="utf-8") as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            cells = line.rstrip("\n").split(",")
            if cells == columns:
                continue
            rows.append(cells)
    table = {}
    for k, name in enumerate(columns):
        values = [r[k] for r in rows]
        try:
            table[name] = np.array([float(v) for v in values])
        except ValueError:
            table[name] = values
    return table


def sweep(x: str, y: Optional[str] = None, output: Union[str, "os.PathLike[str]", None] = None, seeds: int = 1,
          resume: bool = False, threads: int = 0, task_index: int = 0, task_count: int = 1, merge: bool = False,
          phi: float = 0.7975, sigma: float = 0.17, bc: str = "walls", plate_mass: float = 1.0,
          rate: Optional[float] = None, length: float = 10.0, initial: str = "flow", perturbation: str = "random",
          amplitude: float = 1e-3, mode: int = 1, seed: int = 1, points: int = 100, scheme: str = "fd4",
          rtol: float = 1e-6, atol: float = 1e-9, max_step: float = 0.0, sample_interval: float = 0.0,
          max_steps: Optional[int] = None, exponents: Optional[int] = None, transient: Optional[float] = None,
          t_max: Optional[float] = None, t_min: Optional[float] = None, tolerance: Optional[float] = None,
          absolute_tolerance: Optional[float] = None, qr_interval: Optional[float] = None,
          blocks: Optional[int] = None, observer: Optional[Callable[[dict], Any]] = None,
          **model_kwargs: Any) -> dict:
    """Classifies the model's runs over a grid, as ``rheochaos sweep --json``: axes ``x`` and
    optionally ``y`` as 'NAME:FIRST:LAST:POINTS[:lin|log]' (NAME phi | sigma | gamma | length),
    ``seeds`` initial conditions per point; every parameter not on an axis from the run
    arguments (those of classify; ``initial='jammed'`` starts every point jammed, otherwise
    stationary flow where it exists). Rows go into ``output``/sweep.csv as they finish
    (``resume=True`` keeps the rows there and computes the others), on ``threads`` worker
    threads (0: every core); a job array: ``task_index`` of ``task_count``, then ``merge=True``.

{doc}

    Returns the command's --json fields (file, fingerprint, tasks, resumed, computed,
    complete, stopped, workers, seconds, classes, ...) plus ``rows``: the file's columns (task,
    point, ix, iy, seed, phi, sigma, gamma, length, initial, status, class, period, lambda1,
    ..., notes) as NumPy arrays (numbers) or lists (texts). ``observer(row)`` is called as each
    row is written (a dict, from one worker thread at a time, with the GIL taken for it).
    Ctrl-C stops the sweep after the rows under way (they are in the file: continue with
    ``resume=True``) and raises KeyboardInterrupt with ``.result``.
    """
    if output is None:
        raise ValueError("sweep needs output=DIR (the rows go into DIR/sweep.csv)")
    model_spec, _ = _split(dict(model_kwargs))
    spec = _run_spec(phi=phi, sigma=sigma, bc=bc, plate_mass=plate_mass, rate=rate, length=length, initial=initial,
                     perturbation=perturbation, amplitude=amplitude, mode=mode, seed=seed, points=points,
                     scheme=scheme, rtol=rtol, atol=atol, max_step=max_step)
    args = _lyapunov_args(exponents=exponents, transient=transient, t_max=t_max, t_min=t_min, tolerance=tolerance,
                          absolute_tolerance=absolute_tolerance, qr_interval=qr_interval, blocks=blocks)
    result = _core._sweep(model_spec, spec, args, sample_interval, max_steps, x, "" if y is None else y, seeds,
                          os.fspath(output), bool(resume), task_index, task_count, bool(merge), threads, observer)
    if result.get("file") and os.path.isfile(result["file"]):
        result["rows"] = _read_sweep_file(result["file"])
    return _raise_interrupt(result)


sweep.__doc__ = sweep.__doc__.replace("{doc}", _LYAPUNOV_DOC)


def _curve_input(curve: Any, phi: Optional[float]) -> Any:
    import numpy as np

    c = _core.CurveInput()
    if isinstance(curve, (str, os.PathLike)):
        c.file = os.fspath(curve)
    elif isinstance(curve, dict):
        unknown = sorted(set(curve) - {"sigma", "gdot", "sigma_err", "gdot_err", "phi", "jammed"})
        if unknown:
            raise TypeError(f"unknown flow-curve key(s): {', '.join(unknown)}")
        for key in ("sigma", "gdot", "sigma_err", "gdot_err"):
            if curve.get(key) is not None:
                setattr(c, key, np.ascontiguousarray(curve[key], dtype=float))
        if curve.get("phi") is not None:
            c.phi = curve["phi"]
        if curve.get("jammed") is not None:
            c.jammed = [bool(j) for j in curve["jammed"]]
    else:
        raise TypeError(f"a flow curve is a file path or a dict of arrays (sigma, gdot, ...), not {type(curve).__name__}")
    if phi is not None:
        c.phi = phi
    return c


def fit_flowcurve(curves: Sequence[Any], phi: Optional[Sequence[float]] = None, ignore_errors: bool = False,
                  drop_unestimated: bool = False, no_law: bool = False, density: Optional[float] = None,
                  jammed_below: Optional[float] = None, constraint_tolerance: Optional[float] = None,
                  format: str = "auto", transient: float = 0.3, blocks: int = 10,
                  output: Optional[Union[str, os.PathLike]] = None) -> dict:
    """Fits the flow curve gdot = a(phi) sigma^1/2 - b sigma + c sigma^2 to measured curves, a per
    curve and b, c shared, as ``rheochaos fit flowcurve --json``: sources, phi, a, a_err, b,
    b_err, c, c_err, sigma_c, chi2, chi2_dof, dof, points, converged, why, correlation,
    residuals, warnings, ...; with three or more packings the a(phi) power law (law_K, phi_eta,
    beta, phi_c, phi_sigma, a_c, ...); with b > 0 the model's units (stress_unit, rate_unit,
    time_unit, length_unit with ``density``, ...). Plus ``valid_model`` and
    ``dropped_unestimated``.

    Each curve is a file (the DEM's flowcurve.csv, or a CSV with sigma, gdot[, sigma_err,
    gdot_err]), a LAMMPS log of a rate-controlled run (``dem export-lammps --rate``: one point,
    the imposed rate and the mean shear stress v_sigma_xy after ``transient`` strain with its
    error from ``blocks`` blocks; the logs of one phi form one flow curve), or a dict of arrays
    sigma, gdot (and sigma_err, gdot_err, phi). ``format``: auto (a LAMMPS log by its banner),
    csv or lammps. ``phi``: the packing fraction of each curve, in order (default: the file's
    '# phi:' line, or the LAMMPS log's deck title).
    ``ignore_errors``: unit weights; ``drop_unestimated``: drop points whose error is NaN;
    ``no_law``: no a(phi) law. Jammed points (the file's ``jammed`` column, a dict's ``jammed``
    flags, or every point with rate <= ``jammed_below``) enter as constraints g(sigma) <= 0 held
    to ``constraint_tolerance`` (default 1e-3 x the median flowing rate), as ``--jammed-below``
    and ``--constraint-tolerance``; the result lists them (``constraints``,
    ``active_constraints``). ``output``: a directory to write as ``--output`` does (fit.json,
    residuals.csv, model.toml; the residual plot: ``rheochaos_plot/flow_curve_fit.py DIR``),
    also when the fit gives no valid model. Raises ValueError for bad data, FitError (with
    ``.result``) when the fit gives no valid model.
    """
    import warnings

    if isinstance(curves, (str, os.PathLike, dict)):
        curves = [curves]
    curves = list(curves)
    if phi is not None:
        phi = [float(p) for p in phi]
        if len(phi) != len(curves):
            raise ValueError(f"phi given {len(phi)} times for {len(curves)} curves (give it once per curve, in order)")
    inputs = [_curve_input(c, None if phi is None else phi[k]) for k, c in enumerate(curves)]
    result = _core._fit_flowcurve(inputs, bool(ignore_errors), bool(drop_unestimated), bool(no_law), density,
                                  jammed_below, constraint_tolerance, format, float(transient), int(blocks),
                                  None if output is None else os.fspath(output))
    if result["dropped_unestimated"]:
        warnings.warn(f"dropped {result['dropped_unestimated']} point(s) whose error is nan", stacklevel=2)
    if not result["valid_model"]:
        why = "c ran to its bound 0: no valid model" if result["converged"] else "the fit did not converge: " + result["why"]
        raise FitError(why, result)
    return result


def fit_gamma(data: Any = None, *, sigma_before: float, sigma: float, t: Any = None, gdot: Any = None,
              gdot_err: Any = None, t_step: float = 0.0, phi: float = 0.7975, bc: str = "walls",
              length: float = 10.0, points: int = 65, plate_mass: float = 1.0, gamma_min: float = 1e-5,
              gamma_max: float = 1.0, format: str = "auto", errors: str = "ar1", **model_kwargs: Any) -> dict:
    """Fits Gamma to the mean strain rate after a stress step from ``sigma_before`` to ``sigma``
    at ``t_step``, as ``rheochaos fit gamma --json``: gamma, gamma_err, gamma_at_bound,
    gamma_profile_lo, gamma_profile_hi, chi2, chi2_dof, dof, points, errors_given, converged,
    why, integrations, t, gdot, gdot_model, residuals, warnings, gamma_err_from,
    gamma_err_independent, residual_lag1, residual_correlation_samples, error_variance_ratio.

    ``data``: a time_series.csv (model or DEM run; a ``mean_gdot_err`` column weights the
    points) or a LAMMPS log of the stress-control deck (``dem export-lammps --sigma``, with
    ``--sigma-final --t-change`` for a step: Time, v_gdot; ``format`` auto | csv | lammps as in
    fit_flowcurve), or give arrays ``t``, ``gdot`` (optionally ``gdot_err``); rows up to ``t_step`` are
    dropped. The model integrated: ``phi``, ``bc`` (walls | top | plate), ``length``,
    ``points``, ``plate_mass`` and the model keyword arguments (except gamma); the starting
    scan of Gamma spans [``gamma_min``, ``gamma_max``], and Gamma is not fitted below
    ``gamma_min`` (``gamma_at_bound`` says when it ends there). ``errors``: ``ar1``
    (default; residuals correlated in time, as a single run's) or ``independent``, as ``--errors``.
    Raises ValueError for bad input, FitError (with ``.result``) when the fit does not converge.
    """
    import numpy as np

    if "gamma" in model_kwargs:
        raise TypeError("fit_gamma fits gamma: it takes no gamma argument")
    model_spec, _ = _split(dict(model_kwargs))
    spec = _run_spec(phi=phi, sigma=sigma, bc=bc, length=length, points=points, plate_mass=plate_mass)
    file = None if data is None else os.fspath(data)
    arrays = [None if a is None else np.ascontiguousarray(a, dtype=float) for a in (t, gdot, gdot_err)]
    result = _core._fit_gamma(model_spec, spec, file, *arrays, sigma_before, t_step, gamma_min, gamma_max, format,
                              errors)
    if not result["converged"]:
        raise FitError("the Gamma fit did not converge: " + result["why"], result)
    return result


def fit_gamma_statistics(data: Any = None, *, sigma: float, t: Any = None, gdot: Any = None, t_start: float = 0.0,
                         transient: float = 100.0, phi: float = 0.7975, bc: str = "walls", length: float = 10.0,
                         points: int = 65, plate_mass: float = 1.0, seed: int = 1, gamma_min: float = 1e-4,
                         gamma_max: float = 1.0, scan_points: int = 13, frequency: str = "peak", blocks: int = 8,
                         correlated: bool = True, omega_min: float = 0.0, omega_max: float = 0.0,
                         format: str = "auto", **model_kwargs: Any) -> dict:
    """Fits Gamma to the statistics of a stress-controlled run at ``sigma`` (mean and standard
    deviation of the mean strain rate, and a frequency of its spectrum: ``frequency`` "peak",
    the largest peak, "centroid", the spectral centroid — continuous, for chaotic runs — or
    "none"; ``blocks``: the batch-means blocks of their errors; ``correlated``: chi2 with the
    statistics' joint block covariance, False: as independent; ``omega_min``, ``omega_max``: the
    band both frequencies are taken in, 0 for no upper limit — below the collisional noise of
    particle data), as
    ``rheochaos fit gamma --from statistics --json``: gamma, gamma_err, gamma_at_bound,
    gamma_profile_lo, gamma_profile_hi, chi2, chi2_dof, dof, converged, why, integrations,
    statistics (name, data, data_err, model, model_err, pull), data_statistics (as
    series_statistics returns them), omega_min, omega_max (None: no limit), profile_gamma,
    profile_chi2, dt,
    t, gdot, gdot_model, warnings.

    ``data``: a time_series.csv (columns t, mean_gdot; uniformly sampled) or a LAMMPS log of
    the stress-control deck (``format`` as in fit_gamma), or arrays ``t``,
    ``gdot``; rows up to ``t_start`` are dropped. The model runs: ``phi``, ``bc``, ``length``,
    ``points``, ``plate_mass``, the perturbation ``seed`` and the model keyword arguments
    (except gamma), sampled as the data from ``transient`` on; Gamma is scanned over
    [``gamma_min``, ``gamma_max``] with ``scan_points`` points, then refined by Brent's method.
    Raises ValueError for bad input, FitError (with ``.result``) when the fit does not converge
    (e.g. its minimum is at the end of the scan).
    """
    import numpy as np

    if "gamma" in model_kwargs:
        raise TypeError("fit_gamma_statistics fits gamma: it takes no gamma argument")
    model_spec, _ = _split(dict(model_kwargs))
    spec = _run_spec(phi=phi, sigma=sigma, bc=bc, length=length, points=points, plate_mass=plate_mass, seed=seed)
    file = None if data is None else os.fspath(data)
    arrays = [None if a is None else np.ascontiguousarray(a, dtype=float) for a in (t, gdot)]
    result = _core._fit_gamma_statistics(model_spec, spec, file, *arrays, t_start, transient, gamma_min, gamma_max,
                                         scan_points, frequency, blocks, correlated, omega_min, omega_max, format)
    if not result["converged"]:
        raise FitError("the Gamma fit did not converge: " + result["why"], result)
    return result


def model_units(b: float, c: float, density: Optional[float] = None) -> dict:
    """The model's units (b = c = 1, density 1) in the units of data fitted with ``b``, ``c``
    (``fit::model_units``, as ``fit flowcurve --density`` reports them): ``stress_unit`` b/c,
    ``rate_unit`` b^2/c, ``time_unit``; with the data's mass ``density`` (the DEM's
    phi/(pi <r^2>)) also ``length_unit`` sqrt(S/rho)/R and ``plate_mass_unit`` rho * length, the
    unit of ``plate_mass`` for a top plate of mass M per unit area (NaN without a density).
    b or c not > 0, or a density not > 0: ValueError naming the value."""
    return _core.model_units(float(b), float(c), None if density is None else float(density))


_DEM_DOC = """    System (None: the command's default): ``particles`` [2000] disks of diameters 0.7, 0.8,
    0.9, 1 at packing fraction ``phi`` [0.8] from ``seed`` [1], or the configuration file
    ``input``; contacts ``k`` [1], ``eta`` [1] (normal and tangential), ``mu`` [2],
    ``clip_attractive``; ``dt`` [0.05], ``skin`` [0.3], ``threads`` [0: all; results do not
    depend on it]; a sample every ``sample_every`` [20] steps, ``blocks`` [10] for the error bars.
    With ``output=DIR`` the run writes the CLI's files there (time_series.csv, summary.json,
    checkpoint.h5, ...; single runs also fields.h5 every ``fields_every`` with ``field_bins``
    bins and ``map_cells`` stress maps); ``resume=True`` continues it bit for bit, ``force=True``
    starts over.

    Returns the command's --json fields plus ``series`` (NumPy arrays per sample: step, time,
    strain, gamma_dot, wall_velocity, wall_displacement, sigma_imposed, sigma_xy,
    sigma_xy_contact, pressure, coordination, sliding_fraction, point), ``checkpoint`` and
    ``warnings``. ``observer(sample)`` gets each sample as a dict; the run releases the GIL.
    Ctrl-C (or an exception of the observer) stops it at the next sample, checkpoints with
    ``output``, and raises KeyboardInterrupt (or that exception) with ``.result`` attached.
    Bad input raises ValueError with the CLI's message."""


def _dem(command: str, output: Any, resume: bool, force: bool, observer: Any, **kwargs: Any) -> dict:
    args = _core.DemArgs()
    for key, value in kwargs.items():
        if value is None:
            continue
        if key == "input":
            value = os.fspath(value)
        if key in ("rates", "sigmas"):
            value = [float(v) for v in value]
        setattr(args, key, value)
    result = _core._dem(command, args, "" if output is None else os.fspath(output), bool(resume), bool(force), observer)
    return _raise_interrupt(result)


def dem_shear(rate: Optional[float] = None, strain: Optional[float] = None, transient: Optional[float] = None,
              particles: Optional[int] = None, phi: Optional[float] = None, seed: Optional[int] = None,
              input: Optional[str] = None, k: Optional[float] = None, eta: Optional[float] = None,
              mu: Optional[float] = None, clip_attractive: Optional[bool] = None, dt: Optional[float] = None,
              skin: Optional[float] = None, threads: Optional[int] = None, sample_every: Optional[int] = None,
              blocks: Optional[int] = None, checkpoint_strain: Optional[float] = None,
              fields_every: Optional[float] = None, field_bins: Optional[int] = None,
              map_cells: Optional[int] = None, output: Optional[str] = None, resume: bool = False,
              force: bool = False, observer: Optional[Callable[[dict], Any]] = None) -> dict:
    """Lees-Edwards simple shear at a fixed ``rate`` [0.01] up to ``strain`` [2], averaging after
    ``transient`` [0.5], as ``rheochaos dem shear --json`` (sigma_xy, pressure, coordination,
    sliding fraction with error bars, ...); ``checkpoint_strain``: checkpoint every this strain.

{doc}
    """
    return _dem("shear", output, resume, force, observer, rate=rate, shear_strain=strain, shear_transient=transient,
                particles=particles, phi=phi, seed=seed, input=input, k=k, eta=eta, mu=mu,
                clip_attractive=clip_attractive, dt=dt, skin=skin, threads=threads, sample_every=sample_every,
                blocks=blocks, checkpoint_every=checkpoint_strain, fields_every=fields_every, field_bins=field_bins,
                map_cells=map_cells)


def dem_flowcurve(rates: Optional[Sequence[float]] = None, strain: Optional[float] = None,
                  transient: Optional[float] = None, sigmas: Optional[Sequence[float]] = None,
                  feedback_time: Optional[float] = None, time_per_point: Optional[float] = None,
                  initial_rate: Optional[float] = None, control_every: Optional[int] = None,
                  particles: Optional[int] = None, phi: Optional[float] = None,
                  seed: Optional[int] = None, input: Optional[str] = None, k: Optional[float] = None,
                  eta: Optional[float] = None, mu: Optional[float] = None, clip_attractive: Optional[bool] = None,
                  dt: Optional[float] = None, skin: Optional[float] = None, threads: Optional[int] = None,
                  sample_every: Optional[int] = None, blocks: Optional[int] = None, output: Optional[str] = None,
                  resume: bool = False, force: bool = False,
                  observer: Optional[Callable[[dict], Any]] = None) -> dict:
    """A DEM flow curve, as ``rheochaos dem flowcurve --json`` (``points``: one dict per
    completed point): the stress at imposed ``rates`` [1e-3, 3e-3, 1e-2, 3e-2, 0.1], each for
    ``strain`` [1] after ``transient`` [0.3] and continuing the last; or, with ``sigmas``, the
    rate at imposed stresses by rate feedback (d rate/dt = (sigma - sigma_xy)/``feedback_time``
    [2], every ``control_every`` [20] steps, ``time_per_point`` [500], second half averaged, from
    ``initial_rate`` [1e-3]).

{doc}
    """
    if rates is not None and sigmas is not None:
        raise ValueError("give rates or sigmas, not both")
    return _dem("flowcurve", output, resume, force, observer, rates=rates, scan_strain=strain,
                scan_transient=transient, sigmas=sigmas, scan_feedback_time=feedback_time,
                time_per_point=time_per_point, scan_initial_rate=initial_rate, scan_control_every=control_every,
                particles=particles, phi=phi,
                seed=seed, input=input, k=k, eta=eta, mu=mu, clip_attractive=clip_attractive, dt=dt, skin=skin,
                threads=threads, sample_every=sample_every, blocks=blocks)


def dem_stress(sigma: Optional[float] = None, drive: Optional[str] = None, sigma_final: Optional[float] = None,
               t_change: Optional[float] = None, ramp_duration: Optional[float] = None, cycles: Optional[int] = None,
               amplitude: Optional[float] = None, angular_frequency: Optional[float] = None,
               t_end: Optional[float] = None, layer: Optional[float] = None, wall_mass: Optional[float] = None,
               feedback_time: Optional[float] = None, initial_rate: Optional[float] = None,
               control_every: Optional[int] = None,
               particles: Optional[int] = None, phi: Optional[float] = None, seed: Optional[int] = None,
               input: Optional[str] = None, k: Optional[float] = None, eta: Optional[float] = None,
               mu: Optional[float] = None, clip_attractive: Optional[bool] = None, dt: Optional[float] = None,
               skin: Optional[float] = None, threads: Optional[int] = None, sample_every: Optional[int] = None,
               blocks: Optional[int] = None, checkpoint_time: Optional[float] = None,
               fields_every: Optional[float] = None, field_bins: Optional[int] = None,
               map_cells: Optional[int] = None, output: Optional[str] = None, resume: bool = False,
               force: bool = False, observer: Optional[Callable[[dict], Any]] = None) -> dict:
    """Stress control sigma(t), as ``rheochaos dem stress --json``: a frozen rough bottom and a top
    wall (``layer`` [1.5] largest diameters thick, ``wall_mass`` [0: its disks']) driven by
    sigma Lx up to ``t_end`` [100]; or with ``feedback_time`` > 0 a Lees-Edwards cell whose rate
    follows d rate/dt = (sigma - sigma_xy)/feedback_time from ``initial_rate``, updated every
    ``control_every`` [20] steps (its own clock: ``sample_every`` does not change the run). The drive
    ``drive`` constant | step | ramp | oscillation: ``sigma`` [0.01] (before the change; the
    mean of an oscillation), ``sigma_final``, ``t_change``, ``ramp_duration``, ``cycles``,
    ``amplitude``, ``angular_frequency``. ``checkpoint_time``: checkpoint every this time.

{doc}
    """
    return _dem("stress", output, resume, force, observer, sigma=sigma, drive=drive, sigma_final=sigma_final,
                t_change=t_change, ramp_duration=ramp_duration, cycles=cycles, amplitude=amplitude,
                angular_frequency=angular_frequency, t_end=t_end, layer=layer, wall_mass=wall_mass,
                feedback_time=feedback_time, initial_rate=initial_rate, control_every=control_every,
                particles=particles, phi=phi, seed=seed,
                input=input, k=k, eta=eta, mu=mu, clip_attractive=clip_attractive, dt=dt, skin=skin,
                threads=threads, sample_every=sample_every, blocks=blocks, checkpoint_every=checkpoint_time,
                fields_every=fields_every, field_bins=field_bins, map_cells=map_cells)


for _f in (dem_shear, dem_flowcurve, dem_stress):
    _f.__doc__ = _f.__doc__.replace("{doc}", _DEM_DOC)


def dem_collide(k: float = 1.0, eta: float = 1.0, clip_attractive: bool = False, speed: float = 0.1,
                steps_per_contact: float = 2000.0) -> dict:
    """A head-on collision of two unit-mass disks of diameter 1 with the full DEM machinery (pair
    list, contact law, velocity Verlet), as ``rheochaos dem collide --json``: ``restitution``
    (normal coefficient of restitution), ``contact_time`` (first touch to separation), their
    closed forms ``restitution_closed_form`` and ``contact_time_closed_form`` (None when the
    contact is not underdamped), ``m_eff``, ``dt``. ``k``, ``eta``: spring constant and damping
    rate (normal and tangential); ``clip_attractive``: the contact ends where the normal force
    reaches 0, not the overlap; ``speed``: approach speed; ``steps_per_contact``: resolution.
    Bad input raises ValueError with the CLI's message."""
    return _core._dem_collide(float(k), float(eta), bool(clip_attractive), float(speed), float(steps_per_contact))


def dem_export_lammps(output: Union[str, "os.PathLike[str]"], rate: Optional[float] = None,
                      strain: Optional[float] = None, thermo_every: Optional[int] = None,
                      sigma: Optional[float] = None, t_end: Optional[float] = None, layer: Optional[float] = None,
                      particles: Optional[int] = None, phi: Optional[float] = None, seed: Optional[int] = None,
                      input: Optional[str] = None, k: Optional[float] = None, eta: Optional[float] = None,
                      mu: Optional[float] = None, clip_attractive: Optional[bool] = None, dt: Optional[float] = None,
                      skin: Optional[float] = None, sigma_final: Optional[float] = None,
                      t_change: Optional[float] = None) -> dict:
    """A LAMMPS deck (in.dem) and data file (data.dem) in ``output`` for the same system and
    protocol, as ``rheochaos dem export-lammps --json`` (data, input, steps, particles,
    configuration for shear, gap for stress control): shear at ``rate`` [0.01] up to ``strain``
    [1], thermo rows every ``thermo_every`` [20] steps; or, with ``sigma``, the stress-control deck
    (walls, boundary layer ``layer`` [1.5] largest diameters) up to ``t_end`` [100], with
    ``sigma_final`` a stress step to it at ``t_change`` (the Gamma fit's experiment). The system
    arguments are dem_shear's; None means the CLI's default. Run it with ``cd output && lmp -in
    in.dem`` and read the log back with :func:`dem_lammps_thermo`."""
    args = _core.DemArgs()
    for key, value in dict(particles=particles, phi=phi, seed=seed, k=k, eta=eta, mu=mu,
                           clip_attractive=clip_attractive, dt=dt, skin=skin).items():
        if value is not None:
            setattr(args, key, value)
    if input is not None:
        args.input = os.fspath(input)
    return _core._dem_export_lammps(args, os.fspath(output), rate, strain, thermo_every, sigma, t_end, layer,
                                    sigma_final, t_change)


def dem_lammps_thermo(log: Union[str, "os.PathLike[str]"], transient: float = 0.0, blocks: int = 10,
                      output: Optional[str] = None) -> dict:
    """A LAMMPS log's thermo table read back, as ``rheochaos dem lammps-thermo LOG --json``: the
    shear stress block-averaged (``blocks``) after ``transient`` strain (or time without a
    v_strain column) — sigma_xy, sigma_err, sigma_xy_contact, ... — and ``columns``; plus
    ``table`` (a NumPy array per column) and ``warnings``. With ``output=DIR`` it writes what the
    CLI writes there (lammps_thermo.csv, time_series.csv when the log has a Time column,
    summary.json). Raises ValueError for a file that is unreadable or holds no thermo table."""
    return _core._dem_lammps_thermo(os.fspath(log), float(transient), int(blocks),
                                    "" if output is None else os.fspath(output))


def dem_particles(checkpoint: Union[str, "os.PathLike[str]"]) -> dict:
    """The disks of a DEM run's state with their stresses (``dem::particle_stresses``): the
    snapshot where the run in ``checkpoint`` (a run directory or its checkpoint.h5) ended. Run
    ``dem_stress(..., output=DIR)`` up to each time wanted, continuing with ``resume=True`` and
    a larger ``t_end`` (bit for bit the uninterrupted run), to take snapshots at chosen times.

    Returns ``time``, ``clock`` (the run's: time or strain), ``protocol``, the box ``lx``,
    ``ly``, ``y_range`` (where the free disks live: the box, or between the walls' faces) and
    NumPy arrays per disk: ``x``, ``y``, ``radius``, ``group`` (0 free, 1 frozen bottom, 2 top
    wall), ``area`` (its share a_i of the area), ``sigma_xy`` and ``pressure``: disk i's
    contact stress (half of r_ij F_ij of each of its contacts) plus, for a free disk, its
    kinetic stress m u u (relative to the linear profile), over a_i — the area-weighted mean over
    the free disks is the free layer's stress (a periodic box's global stress).
    Raises ValueError for a missing file or a checkpoint that is not a DEM run's.
    """
    path = os.fspath(checkpoint)
    if os.path.isdir(path):
        path = os.path.join(path, "checkpoint.h5")
    return _core._dem_particles(path)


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


def series_statistics(x, t=None, dt: Optional[float] = None, blocks: int = 8, frequency_blocks: int = 4,
                      omega_min: float = 0.0, omega_max: float = 0.0, t_min: Optional[float] = None) -> dict:
    """Summary statistics of a uniformly sampled series x (at times t, or every dt), each with a
    batch-means error (``analysis::series_statistics``, the statistics ``fit gamma --from
    statistics`` compares; its JSON ``data_statistics``): ``mean``, ``std`` (over ``blocks``
    blocks), ``omega_peak`` (the largest spectral peak, its error from ``frequency_blocks``
    blocks; None where the blocks do not share it), ``omega_centroid`` (the spectral centroid),
    each with ``…_err``; the block values ``block_mean``, ``block_std``, ``block_centroid``;
    ``samples_per_period``, ``sampling_warning``, ``samples``, ``dt``. ``omega_min``,
    ``omega_max`` confine both frequencies to a band (0: no upper limit), e.g. below the
    collisional noise of particle data. ``t_min`` drops the samples before it (needs t).
    Non-uniform t is refused; errors are ValueError naming the value.
    """
    import numpy as np

    x = np.ascontiguousarray(x, dtype=float)
    if t is not None:
        t = np.ascontiguousarray(t, dtype=float)
        if t_min is not None:
            keep = t >= t_min
            t, x = np.ascontiguousarray(t[keep]), np.ascontiguousarray(x[keep])
    elif t_min is not None:
        raise ValueError("t_min needs the sample times t")
    return _core._series_statistics(x, t, dt, blocks, frequency_blocks, omega_min, omega_max)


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
           "phase_diagram", "spectrum", "integrate", "lyapunov", "classify",
           "fit_flowcurve", "fit_gamma", "fit_gamma_statistics", "FitError", "series_statistics",
           "dem_collide", "dem_particles", "dem_shear", "dem_flowcurve", "dem_stress", "dem_export_lammps",
           "dem_lammps_thermo", "sweep"]
