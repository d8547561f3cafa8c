#pragma once
// The Lyapunov flags of the lyapunov, classify and sweep commands (--exponents, --transient,
// --t-max, --t-min, --tolerance, --absolute-tolerance, --qr-interval, --blocks) as
// rheochaos._core.LyapunovArgs; None keeps the command's default.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>

#include "rheochaos/analysis/lyapunov.hpp"

namespace rheochaos::python {

struct LyapunovArgs {
  std::optional<int> exponents;
  std::optional<double> transient, t_max, t_min, tolerance, absolute_tolerance, qr_interval;
  std::optional<int> blocks;

  void apply(analysis::LyapunovSettings& s) const {
    if (exponents) s.exponents = *exponents;
    if (transient) s.transient = *transient;
    if (t_max) s.max_time = *t_max;
    if (t_min) s.min_time = *t_min;
    if (tolerance) s.relative_tolerance = *tolerance;
    if (absolute_tolerance) s.absolute_tolerance = *absolute_tolerance;
    if (qr_interval) s.qr_interval = *qr_interval;
    if (blocks) s.blocks = *blocks;
  }
};

inline void bind_lyapunov_args(pybind11::module_& m) {
  pybind11::class_<LyapunovArgs>(m, "LyapunovArgs")
      .def(pybind11::init<>())
      .def_readwrite("exponents", &LyapunovArgs::exponents)
      .def_readwrite("transient", &LyapunovArgs::transient)
      .def_readwrite("t_max", &LyapunovArgs::t_max)
      .def_readwrite("t_min", &LyapunovArgs::t_min)
      .def_readwrite("tolerance", &LyapunovArgs::tolerance)
      .def_readwrite("absolute_tolerance", &LyapunovArgs::absolute_tolerance)
      .def_readwrite("qr_interval", &LyapunovArgs::qr_interval)
      .def_readwrite("blocks", &LyapunovArgs::blocks);
}

}  // namespace rheochaos::python
