#pragma once
// One bind_* per library area; module.cpp calls them in order.
#include <pybind11/pybind11.h>

namespace rheochaos::python {

void bind_model(pybind11::module_& m);
void bind_run_spec(pybind11::module_& m);
void bind_stability(pybind11::module_& m);
void bind_spectrum(pybind11::module_& m);
void bind_integrate(pybind11::module_& m);
void bind_analysis(pybind11::module_& m);
void bind_fit(pybind11::module_& m);
void bind_dem(pybind11::module_& m);
void bind_collision(pybind11::module_& m);
void bind_dem_snapshots(pybind11::module_& m);
void bind_sweep(pybind11::module_& m);

}  // namespace rheochaos::python
