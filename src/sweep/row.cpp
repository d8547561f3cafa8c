#include "rheochaos/sweep/row.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "rheochaos/base/validation.hpp"
#include "rheochaos/io/row_log.hpp"

namespace rheochaos::sweep {
namespace {

using base::format_value;

std::string clean(const std::string& text) { return io::RowLog::sanitise_cell(text); }

double number(const std::vector<std::string>& cells, std::size_t i) {
  const std::string& s = cells[i];
  if (s == "nan") return std::nan("");
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size()) {
    throw std::invalid_argument("sweep row: " + row_columns()[i] + " '" + s + "' is not a number");
  }
  return v;
}

long integer(const std::vector<std::string>& cells, std::size_t i) {
  const double v = number(cells, i);
  if (!(v == std::floor(v)) || v < 0) {
    throw std::invalid_argument("sweep row: " + row_columns()[i] + " '" + cells[i] + "' is not a count");
  }
  return static_cast<long>(v);
}

}  // namespace

const std::vector<std::string>& row_columns() {
  static const std::vector<std::string> columns{
      "task",     "point",    "ix",          "iy",         "seed",     "phi",       "sigma",
      "gamma",    "length",   "initial",     "status",     "class",    "period",    "multiplicity",
      "lambda1",  "lambda1_err", "zero_one_K", "mean_gdot", "std_gdot", "omega_peak", "t_average",
      "notes"};
  return columns;
}

std::vector<std::string> to_cells(const Row& r) {
  return {std::to_string(r.task), std::to_string(r.point), std::to_string(r.ix), std::to_string(r.iy),
          std::to_string(r.seed), format_value(r.phi), format_value(r.sigma), format_value(r.gamma),
          format_value(r.length), clean(r.initial), clean(r.status), clean(r.kind), format_value(r.period),
          std::to_string(r.multiplicity), format_value(r.lambda1), format_value(r.lambda1_err),
          format_value(r.zero_one_K), format_value(r.mean_gdot), format_value(r.std_gdot),
          format_value(r.omega_peak), format_value(r.t_average), clean(r.notes)};
}

Row from_cells(const std::vector<std::string>& c) {
  if (c.size() != row_columns().size()) {
    throw std::invalid_argument("sweep row of " + std::to_string(c.size()) + " cells, not " +
                                std::to_string(row_columns().size()));
  }
  Row r;
  r.task = static_cast<std::size_t>(integer(c, 0));
  r.point = static_cast<std::size_t>(integer(c, 1));
  r.ix = static_cast<int>(integer(c, 2));
  r.iy = static_cast<int>(integer(c, 3));
  r.seed = static_cast<int>(integer(c, 4));
  r.phi = number(c, 5);
  r.sigma = number(c, 6);
  r.gamma = number(c, 7);
  r.length = number(c, 8);
  r.initial = c[9];
  r.status = c[10];
  r.kind = c[11];
  r.period = number(c, 12);
  r.multiplicity = static_cast<int>(integer(c, 13));
  r.lambda1 = number(c, 14);
  r.lambda1_err = number(c, 15);
  r.zero_one_K = number(c, 16);
  r.mean_gdot = number(c, 17);
  r.std_gdot = number(c, 18);
  r.omega_peak = number(c, 19);
  r.t_average = number(c, 20);
  r.notes = c[21];
  return r;
}

std::optional<Row> run_task(const Settings& settings, std::size_t index, const std::atomic<bool>* stop) {
  const Task task = settings.grid.task(index);
  const pde::Run run = settings.task_run(task);
  Row row;
  row.task = task.index;
  row.point = task.point;
  row.ix = task.ix;
  row.iy = task.iy;
  row.seed = task.seed;
  row.phi = run.problem.phi;
  row.sigma = run.problem.drive.value;
  row.gamma = run.problem.model.Gamma;
  row.length = run.grid.length;
  row.initial = run.problem.initial.state == pde::InitialState::jammed ? "jammed" : "flow";
  const double nan = std::nan("");
  try {
    const auto r = analysis::classify_run(run, settings.classification, {}, stop);
    if (r.lyapunov.stopped) return std::nullopt;
    const auto& c = r.classification;
    row.status = "ok";
    row.kind = std::string(analysis::to_string(c.kind));
    row.period = c.period.value_or(nan);
    row.multiplicity = c.multiplicity;
    row.lambda1 = r.lyapunov.lambda.front();
    row.lambda1_err = r.lyapunov.lambda_err.front();
    row.zero_one_K = c.zero_one_K.value_or(nan);
    row.mean_gdot = r.mean_gdot;
    row.std_gdot = r.std_gdot;
    row.omega_peak = r.omega_peak.value_or(nan);
    row.t_average = r.lyapunov.t_average;
    for (const auto& note : c.notes) row.notes += (row.notes.empty() ? "" : " | ") + note;
  } catch (const std::exception& e) {
    // A stop can end the run inside the classification of a cut-short series (which throws
    // std::invalid_argument): no row then. Anything else one point throws is that point's
    // failure, not the sweep's (the settings were validated before the first row).
    if (stop != nullptr && stop->load()) return std::nullopt;
    row.status = "failed";
    row.kind = "failed";
    row.period = row.lambda1 = row.lambda1_err = row.zero_one_K = nan;
    row.mean_gdot = row.std_gdot = row.omega_peak = row.t_average = nan;
    row.notes = e.what();
  }
  row.notes = clean(row.notes);
  return row;
}

}  // namespace rheochaos::sweep
