// The rheochaos Python module's compiled core. The public functions, with their keyword
// arguments named like the CLI's flags and their docstrings, are in python/rheochaos/__init__.py;
// they call these, which call the same library entry points as the CLI.
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "rheochaos/version.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_core, m) {
  m.doc() = "Compiled core of the rheochaos package (use the rheochaos module).";
  m.attr("__version__") = rheochaos::build_info::version;
  m.attr("__git_describe__") = rheochaos::build_info::git_describe;
  rheochaos::python::bind_model(m);
  rheochaos::python::bind_run_spec(m);
  rheochaos::python::bind_stability(m);
  rheochaos::python::bind_spectrum(m);
  rheochaos::python::bind_integrate(m);
  rheochaos::python::bind_analysis(m);
  rheochaos::python::bind_fit(m);
  rheochaos::python::bind_dem(m);
  rheochaos::python::bind_collision(m);
  rheochaos::python::bind_dem_snapshots(m);
  rheochaos::python::bind_sweep(m);
}
