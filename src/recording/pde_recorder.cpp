#include "rheochaos/recording/pde_recorder.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "rheochaos/base/validation.hpp"
#include "rheochaos/io/checkpoint.hpp"
#include "rheochaos/io/hdf5_field_writer.hpp"
#include "rheochaos/io/numeric_attributes.hpp"
#include "rheochaos/io/time_series_writer.hpp"

namespace rheochaos::recording {
namespace {

using base::format_value;
using Clock = std::chrono::steady_clock;

std::string initial_text(const pde::InitialCondition& initial) {
  switch (initial.state) {
    case pde::InitialState::stationary_flow: return "flow";
    case pde::InitialState::jammed: return "jammed";
    case pde::InitialState::profile: break;
  }
  io::Metadata values;
  for (std::size_t i = 0; i < initial.sigma.size() && i < initial.w.size(); ++i) {
    values.emplace_back(std::to_string(i), format_value(initial.sigma[i]) + " " + format_value(initial.w[i]));
  }
  return "profile " + io::parameter_fingerprint(values);
}

std::int64_t counter(const io::Checkpoint& c, const std::string& name) {
  const auto value = io::find_attribute(c.run, name);
  if (!value) return 0;
  if (const auto* i = std::get_if<std::int64_t>(&*value)) return *i;
  if (const auto* d = std::get_if<double>(&*value)) return static_cast<std::int64_t>(*d);
  return 0;
}

}  // namespace

void PdeOutputSettings::validate() const {
  if (field_every < 0) throw std::invalid_argument("field every = " + std::to_string(field_every) + " must be >= 0");
  base::require_positive("checkpoint interval", checkpoint_interval);
  if (start == io::StartMode::resume && directory.empty()) throw std::invalid_argument("resume needs an output directory");
}

io::Metadata run_parameters(const pde::Run& run) {
  const auto& p = run.problem;
  const auto& m = p.model;
  const auto& perturbation = p.initial.perturbation;
  io::Metadata out{{"phi", format_value(p.phi)},
                   {"sigma", p.drive.is_constant() ? format_value(p.drive.value) : p.drive.description()},
                   {"gamma", format_value(m.Gamma)},
                   {"b", format_value(m.b)},
                   {"c", format_value(m.c)},
                   {"law", m.packing_law->description()},
                   {"negative_stress", model::to_string(m.negative_stress)},
                   {"relaxation", model::to_string(m.relaxation_rate)},
                   {"length", format_value(run.grid.length)},
                   {"points", std::to_string(run.grid.points)},
                   {"scheme", std::string(pde::to_string(run.grid.scheme))},
                   {"bc", std::string(model::to_string(p.bc))},
                   {"integrator", std::string(pde::to_string(run.solver.integrator))},
                   {"rtol", format_value(run.solver.rtol)},
                   {"atol", format_value(run.solver.atol)},
                   {"max_step", format_value(run.solver.max_step)},
                   {"t_start", format_value(run.output.t_start)},
                   {"output_interval", format_value(run.output.interval)},
                   {"perturbation", std::string(pde::to_string(perturbation.kind))},
                   {"amplitude", format_value(perturbation.amplitude)},
                   {"seed", std::to_string(perturbation.seed)},
                   {"mode", std::to_string(perturbation.mode)},
                   {"initial", initial_text(p.initial)}};
  // Only where used, so that the files and fingerprints of runs with the sharp brake (and the
  // other rates) stay as they were.
  if (m.effective_brake_width() > 0) out.emplace_back("brake_width", format_value(m.brake_width));
  if (!run.output.times.empty()) {
    io::Metadata times;
    for (std::size_t i = 0; i < run.output.times.size(); ++i) {
      times.emplace_back(std::to_string(i), format_value(run.output.times[i]));
    }
    out.emplace_back("output_times", io::parameter_fingerprint(times));
  }
  if (perturbation.w_ratio) out.emplace_back("perturbation_w_ratio", format_value(*perturbation.w_ratio));
  if (p.bc == model::BoundaryCondition::massive_plate) out.emplace_back("plate_mass", format_value(p.plate_mass));
  if (p.bc == model::BoundaryCondition::periodic_rate) out.emplace_back("rate", format_value(p.rate));
  return out;
}

struct PdeRecorder::Impl {
  PdeOutputSettings out;
  io::RunDirectory directory;
  std::string description;
  pde::OutputSchedule schedule;
  std::optional<pde::Resume> resume;
  RunCounters offset, last;  // before this process; at the last recorded output
  std::optional<io::TimeSeriesWriter> series;
  std::optional<io::Hdf5FieldWriter> fields;
  std::vector<std::string> warnings;
  std::size_t rows = 0;  // time-series rows of the whole run
  long new_rows = 0;
  double checkpointed_t = -std::numeric_limits<double>::infinity();
  Clock::time_point last_checkpoint = Clock::now();

  Impl(const pde::Run& run, PdeOutputSettings settings)
      : out((settings.validate(), std::move(settings))),
        directory(out.directory, out.start, run_parameters(run),
                  {"time_series.csv", "fields.h5", "checkpoint.h5", "summary.json"}, {"time_series.csv"}),
        description(pde::state_description(run)),
        schedule(run.output) {}

  [[nodiscard]] RunCounters totals(const pde::SolverStats& s) const {
    return {offset.steps + s.steps, offset.rhs_evals + s.rhs_evals, offset.jac_evals + s.jac_evals};
  }

  void load_resume(const pde::Run& run) {
    const auto& c = *directory.checkpoint();
    const auto path = directory.checkpoint_path();
    const auto stored = io::find_attribute(c.run, "state_description");
    if (stored && io::to_text(*stored) != description) {
      throw io::DifferentRunError("checkpoint '" + path.string() + "' is from a different run: state description '" +
                                  io::to_text(*stored) + "' there, '" + description + "' here");
    }
    const auto unknowns = static_cast<std::size_t>(pde::make_system(run).size());
    if (c.state.size() != unknowns) {
      throw std::invalid_argument("checkpoint '" + path.string() + "' has " + std::to_string(c.state.size()) +
                                  " unknowns, this run " + std::to_string(unknowns));
    }
    std::vector<io::TimeSeriesRow> stored_rows;
    try {
      stored_rows = io::read_time_series(directory.file("time_series.csv"));
    } catch (const std::runtime_error& e) {
      throw std::invalid_argument(std::string("cannot resume: ") + e.what());
    }
    resume = pde::Resume{pde::State{c.t, c.state}, {}};
    for (const auto& row : stored_rows) {
      if (!(row.t <= c.t)) break;
      resume->earlier.push_back({row.t, row.mean_gdot});
    }
    offset = {counter(c, "steps"), counter(c, "rhs_evals"), counter(c, "jac_evals")};
    last = offset;
    checkpointed_t = c.t;
  }

  [[nodiscard]] io::Attributes field_attributes(std::optional<double> from) const {
    auto a = io::numeric_attributes(directory.parameters());
    a.push_back({"state_description", description});
    a.push_back({"parameter_fingerprint", io::parameter_fingerprint(directory.parameters())});
    a.push_back({"field_every", static_cast<std::int64_t>(out.field_every)});
    if (from) a.push_back({"fields_start_t", *from});
    return a;
  }

  void open(const std::vector<double>& y) {
    if (resume) {
      // The field file first: if it is damaged nothing has been modified yet.
      const double t = resume->state.t;
      const auto path = directory.file("fields.h5");
      if (out.field_every > 0 && std::filesystem::exists(path)) {
        try {
          fields.emplace(io::Hdf5FieldWriter::reopen(path, t, y.size()));
        } catch (const std::runtime_error& e) {
          throw std::invalid_argument(std::string("cannot resume: ") + e.what() +
                                      " (move it away to continue with a new field file from t = " + format_value(t) + ")");
        }
      } else if (out.field_every > 0) {
        warnings.push_back(path.string() + " is missing; a new field file starts at t = " + format_value(t));
        fields.emplace(path, y, field_attributes(t));
      }
      try {
        series.emplace(io::TimeSeriesWriter::resume(directory.file("time_series.csv"), t));
      } catch (const std::runtime_error& e) {
        throw std::invalid_argument(std::string("cannot resume: ") + e.what());
      }
      rows = series->rows();
      return;
    }
    auto meta = io::provenance();
    for (const auto& e : out.metadata) meta.push_back(e);
    meta.emplace_back("source", "model");
    for (const auto& e : io::library_versions()) meta.push_back(e);
    for (const auto& e : directory.parameters()) meta.push_back(e);
    meta.emplace_back("state_description", description);
    series.emplace(directory.file("time_series.csv"), meta);
    if (out.field_every > 0) fields.emplace(directory.file("fields.h5"), y, field_attributes(std::nullopt));
  }

  void save(const pde::State& state, const RunCounters& counters) {
    io::Checkpoint c;
    c.t = state.t;
    c.state = state.unknowns;
    c.run = {{"steps", counters.steps},
             {"rhs_evals", counters.rhs_evals},
             {"jac_evals", counters.jac_evals},
             {"rows", static_cast<std::int64_t>(rows)},
             {"state_description", description}};
    for (const auto& a : out.checkpoint_extras) c.run.push_back(a);
    directory.save_checkpoint(std::move(c));
    checkpointed_t = state.t;
    last_checkpoint = Clock::now();
  }
};

PdeRecorder::PdeRecorder(const pde::Run& run, PdeOutputSettings output)
    : impl_(std::make_unique<Impl>(run, std::move(output))) {
  if (impl_->directory.checkpoint()) impl_->load_resume(run);
}

PdeRecorder::~PdeRecorder() = default;

const std::optional<pde::Resume>& PdeRecorder::resume() const { return impl_->resume; }
bool PdeRecorder::writes_files() const { return impl_->directory.enabled(); }
std::filesystem::path PdeRecorder::checkpoint_path() const { return impl_->directory.checkpoint_path(); }
const io::Metadata& PdeRecorder::parameters() const { return impl_->directory.parameters(); }
RunCounters PdeRecorder::earlier_counters() const { return impl_->offset; }

void PdeRecorder::on_start(const pde::RunInfo& info) {
  auto& s = *impl_;
  if (!s.directory.enabled()) return;
  s.directory.create();
  s.open(info.system.discretisation().nodes());
}

void PdeRecorder::on_output(const pde::Snapshot& snap) {
  auto& s = *impl_;
  if (!s.series) return;
  const RunCounters now = s.totals(snap.stats);
  s.last = now;
  s.series->write({snap.t, snap.mean_gdot, snap.wall_velocity, snap.min_sigma, snap.max_sigma, snap.min_gdot,
                   snap.max_gdot, static_cast<double>(now.steps), static_cast<double>(now.rhs_evals),
                   static_cast<double>(now.jac_evals)});
  if (s.fields && (s.rows % static_cast<std::size_t>(s.out.field_every) == 0 || s.schedule.is_end(snap.t))) {
    s.fields->append(snap.t, snap.sigma, snap.w, snap.gdot);
  }
  ++s.rows;
  ++s.new_rows;
  const double since = std::chrono::duration<double>(Clock::now() - s.last_checkpoint).count();
  if (s.new_rows == 1 || since >= s.out.checkpoint_interval) s.save(pde::State{snap.t, snap.unknowns}, now);
}

PdeRecord PdeRecorder::finish(const pde::RunOutcome& outcome) {
  auto& s = *impl_;
  PdeRecord r;
  if (s.resume) r.resumed_from = s.resume->state.t;
  r.parameter_fingerprint = io::parameter_fingerprint(s.directory.parameters());
  r.totals = outcome.status == pde::RunStatus::failed ? s.last : s.totals(outcome.stats);
  if (s.series) {
    const bool failed = outcome.status == pde::RunStatus::failed;
    if (!failed || outcome.final_state.t > s.checkpointed_t) {
      s.save(outcome.final_state, r.totals);
      r.checkpoint = s.directory.checkpoint_path();
    }
  }
  if (s.fields) {
    s.fields->set_attribute({"t_reached", outcome.t_reached});
    s.fields->close();
  }
  r.warnings = s.warnings;
  return r;
}

}  // namespace rheochaos::recording
