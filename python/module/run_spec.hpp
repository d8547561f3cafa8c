#pragma once
// rheochaos._core.RunSpec: one model run as the `integrate` command's run flags state it (the
// same names, the defaults of pde::Run), shared by integrate, lyapunov and classify. Its typed
// attributes refuse a wrong type (TypeError); to_run validates the values (ValueError naming
// them, as the CLI).
#include <pybind11/pybind11.h>

#include <cstdint>
#include <optional>
#include <string>

#include "rheochaos/model/model_spec.hpp"
#include "rheochaos/pde/run.hpp"

namespace rheochaos::python {

struct RunSpec {
  RunSpec();  // the defaults of a default pde::Run
  double phi, sigma, plate_mass, rate, length, amplitude, rtol, atol, max_step, t_end, output_interval;
  std::string bc, initial, perturbation, scheme, integrator, linear_solver;
  int mode, points, krylov_dimension;
  std::uint64_t seed;
};

// The run these settings describe, validated (std::invalid_argument naming the value).
[[nodiscard]] pde::Run to_run(const model::ModelSpec& model, const RunSpec& spec);

// The run as the options `rheochaos integrate` would have been given (the text a CLI run stores
// in its checkpoint, so that `integrate --resume` continues a run Python started), set through
// the library's option table and so checked as the CLI checks its flags. None for a table law
// (Python reads its file; the CLI would need --law-table).
[[nodiscard]] std::optional<std::string> stored_run_options(const model::ModelSpec& model, const RunSpec& spec);

void bind_run_spec(pybind11::module_& m);

}  // namespace rheochaos::python
