"""No argument from Python crashes the interpreter: every public function, every parameter,
given NaN, infinities, negative and zero sizes, None, strings, arrays of the wrong shape or
dtype, empty containers. Each call must return or raise ValueError / TypeError (or the
package's IntegrationError / FitError, or RuntimeError for a computation that failed, the CLI's
exit code 1 — e.g. sigma = 1e30 integrates into a solver failure); a run that starts anyway is
stopped by its observer.
Each function is exercised in its own interpreter, so a crash names the function."""
import inspect
import os
import subprocess
import sys
import textwrap

import pytest

import rheochaos

BASES = {
    "stability": "dict(k_points=4)",
    "flowcurve": "dict(points=5)",
    "phase_diagram": "dict(phi_points=5, path_points=5, length=[2.0])",
    "spectrum": "dict(x=np.sin(np.arange(64.0)), dt=0.5)",
    "integrate": "dict(t_end=2.0, points=20, observer=stop)",
    "lyapunov": "dict(points=20, transient=1.0, t_max=2.0, observer=stop)",
    "classify": "dict(points=20, transient=1.0, t_max=2.0, t_min=1.0, observer=stop)",
    "fit_flowcurve": "dict(curves=[dict(sigma=np.geomspace(0.01, 1, 8), gdot=np.geomspace(0.1, 1, 8))])",
    "fit_gamma": "dict(t=np.linspace(0.01, 0.1, 8), gdot=np.full(8, 0.2), sigma_before=0.3, sigma=0.4, phi=0.78, length=1.0, points=9)",
    "fit_gamma_statistics": "dict(t=np.arange(64.0), gdot=np.full(64, 0.2), sigma=0.3, phi=0.78, length=1.0, points=9, transient=1.0, gamma_min=0.01, gamma_max=0.1, scan_points=3)",
    "dem_collide": "dict(steps_per_contact=200.0)",
    "dem_particles": "dict(checkpoint='missing')",
    "dem_export_lammps": "dict(output='deck', particles=60, strain=0.01)",
    "dem_lammps_thermo": "dict(log='missing.log')",
    "dem_shear": "dict(particles=60, threads=1, strain=0.02, transient=0.01, observer=stop)",
    "dem_flowcurve": "dict(particles=60, threads=1, rates=[0.05], strain=0.02, transient=0.01, observer=stop)",
    "dem_stress": "dict(particles=100, threads=1, t_end=0.5, observer=stop)",
    "sweep": "dict(x='sigma:0.1:0.2:2', output='out', points=20, transient=1.0, t_max=2.0, t_min=1.0, threads=1, observer=stop)",
}

SCRIPT = """
import math, sys
import numpy as np
import rheochaos

class Stop(Exception):
    pass

def stop(_):
    raise Stop

BAD = [math.nan, math.inf, -math.inf, -1, -2.5, 0, 10**30, None, "bogus", np.zeros((2, 2)), np.array(["a", "b"]),
       np.array([math.nan]), [], {{}}, object()]
ALLOWED = (ValueError, TypeError, OverflowError, RuntimeError, Stop)  # IntegrationError, FitError: RuntimeErrors
f = getattr(rheochaos, {name!r})
base = {base}
calls = 0
for parameter in {parameters!r}:
    for value in BAD:
        kwargs = {{**base, parameter: value}}
        try:
            f(**kwargs)
        except ALLOWED as e:
            if not isinstance(e, Stop) and not str(e):
                sys.exit(f"{name}({{parameter}}={{value!r}}) raised {{type(e).__name__}} without a message")
        except Exception as e:
            sys.exit(f"{name}({{parameter}}={{value!r}}) raised {{type(e).__name__}}: {{e}}")
        calls += 1
print(calls)
"""

# Left out: the observer (its exception is what stops the run) and **model_kwargs (a few model
# arguments are added for the functions that take them). The output directory is kept: the
# script runs in a temporary directory.
SKIP = {"observer", "model_kwargs"}
MODEL_ARGUMENTS = ["gamma", "b", "phi_eta", "relaxation", "law"]
TAKES_MODEL = {"stability", "flowcurve", "phase_diagram", "integrate", "lyapunov", "classify", "sweep"}


@pytest.mark.parametrize("name", sorted(BASES))
def test_no_argument_crashes_the_interpreter(name, tmp_path):
    parameters = [p for p in inspect.signature(getattr(rheochaos, name)).parameters if p not in SKIP]
    if name in TAKES_MODEL:
        parameters += MODEL_ARGUMENTS
    script = SCRIPT.format(name=name, base=BASES[name], parameters=parameters)
    result = subprocess.run([sys.executable, "-c", textwrap.dedent(script)], cwd=tmp_path, capture_output=True,
                            text=True, env=os.environ, timeout=120)
    assert result.returncode == 0, f"exit {result.returncode}\n{result.stdout}\n{result.stderr}"
