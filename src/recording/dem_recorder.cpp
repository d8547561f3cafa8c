#include "rheochaos/recording/dem_recorder.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "rheochaos/base/hash.hpp"
#include "rheochaos/base/validation.hpp"
#include "rheochaos/dem/fields.hpp"
#include "rheochaos/io/hdf5_field_writer.hpp"
#include "rheochaos/io/hdf5_map_writer.hpp"
#include "rheochaos/io/numeric_attributes.hpp"
#include "rheochaos/io/run_directory.hpp"
#include "rheochaos/recording/dem_checkpoint_file.hpp"
#include "rheochaos/recording/dem_time_series.hpp"
#include "rheochaos/recording/flow_curve_file.hpp"

namespace rheochaos::recording {
namespace {

using base::format_value;

bool is_scan(dem::Protocol p) { return p == dem::Protocol::rate_scan || p == dem::Protocol::stress_scan; }

std::string list_text(const std::vector<double>& values) {
  std::string text;
  for (double v : values) {
    if (!text.empty()) text += ' ';
    text += format_value(v);
  }
  return text;
}

// Identifies a given configuration by its content (box and disks), not by a file name.
std::string configuration_hash(const dem::Packing& p) {
  base::Fnv1a hash;
  const std::vector<double> box{p.box.lx, p.box.ly};
  hash.add(box);
  hash.add(p.particles.x);
  hash.add(p.particles.y);
  hash.add(p.particles.radius);
  hash.add(p.particles.mass);
  return hash.hex();
}

double packing_fraction(const dem::Packing& p) {
  double area = 0.0;
  for (double r : p.particles.radius) area += std::numbers::pi * r * r;
  return area / (p.box.lx * p.box.ly);
}

io::Metadata system_parameters(dem::Protocol protocol, const dem::SystemSettings& s, const dem::NumericsSettings& n,
                               const dem::OutputSchedule& schedule) {
  io::Metadata m{{"protocol", std::string(dem::to_string(protocol))}};
  if (s.configuration) {
    m.emplace_back("configuration", configuration_hash(*s.configuration));
    m.emplace_back("particles", std::to_string(s.configuration->particles.size()));
  } else {
    m.emplace_back("particles", std::to_string(s.packing.particles));
    m.emplace_back("phi", format_value(s.packing.phi));
    m.emplace_back("seed", std::to_string(s.packing.seed));
    if (s.packing.skin != n.skin) m.emplace_back("packing_skin", format_value(s.packing.skin));
  }
  const auto& c = s.contact;
  m.emplace_back("k_n", format_value(c.k_n));
  m.emplace_back("k_t", format_value(c.k_t));
  m.emplace_back("eta_n", format_value(c.eta_n));
  m.emplace_back("eta_t", format_value(c.eta_t));
  m.emplace_back("mu", format_value(c.mu));
  m.emplace_back("clip_attractive", c.clip_attractive ? "1" : "0");
  m.emplace_back("dt", format_value(n.dt));
  m.emplace_back("skin", format_value(n.skin));
  m.emplace_back("sample_every", std::to_string(schedule.sample_every));
  return m;
}

void add_field_parameters(io::Metadata& m, const dem::OutputSchedule& schedule, const DemOutputSettings& out) {
  if (!(schedule.fields_every > 0.0)) return;
  m.emplace_back("fields_every", format_value(schedule.fields_every));
  m.emplace_back("field_bins", std::to_string(out.field_bins));
  m.emplace_back("map_cells", std::to_string(out.map_cells));
}

// The DEM's y-profiles in the field-file format; files before format version 2 held the sliding
// fraction under the model's name w.
const std::vector<io::FieldQuantity>& profile_quantities() {
  static const std::vector<io::FieldQuantity> quantities{
      {"sigma", "shear stress sigma_xy(t, y), coarse-grained in bins across the gap", {}},
      {"sliding_fraction", "fraction of the contacts at the Coulomb limit (sliding) in each bin", {"w"}},
      {"gdot", "local strain rate dv_x/dy(t, y)", {}}};
  return quantities;
}

const std::vector<std::string>& map_quantities() {
  static const std::vector<std::string> names{"sigma_xy", "pressure"};
  return names;
}

}  // namespace

void DemOutputSettings::validate() const {
  if (resume && directory.empty()) throw std::invalid_argument("resume needs an output directory");
  if (resume && force) throw std::invalid_argument("resume and force exclude each other");
  if (field_bins < 2) throw std::invalid_argument("field bins = " + std::to_string(field_bins) + " must be >= 2");
  if (map_cells < 0) throw std::invalid_argument("map cells = " + std::to_string(map_cells) + " must be >= 0");
}

io::Metadata run_parameters(const dem::Run<dem::ShearProtocol>& run, const DemOutputSettings& output) {
  auto m = system_parameters(dem::Protocol::shear, run.system, run.numerics, run.output);
  m.emplace_back("rate", format_value(run.protocol.rate));
  m.emplace_back("transient_strain", format_value(run.protocol.transient_strain));
  add_field_parameters(m, run.output, output);
  return m;
}

io::Metadata run_parameters(const dem::Run<dem::WallsProtocol>& run, const DemOutputSettings& output) {
  auto m = system_parameters(dem::Protocol::walls, run.system, run.numerics, run.output);
  m.emplace_back("sigma", run.protocol.sigma.description());
  m.emplace_back("layer", format_value(run.protocol.layer));
  m.emplace_back("wall_mass", format_value(run.protocol.wall_mass));
  add_field_parameters(m, run.output, output);
  return m;
}

io::Metadata run_parameters(const dem::Run<dem::FeedbackProtocol>& run, const DemOutputSettings& output) {
  auto m = system_parameters(dem::Protocol::feedback, run.system, run.numerics, run.output);
  m.emplace_back("sigma", run.protocol.sigma.description());
  m.emplace_back("feedback_time", format_value(run.protocol.feedback_time));
  m.emplace_back("initial_rate", format_value(run.protocol.initial_rate));
  add_field_parameters(m, run.output, output);
  return m;
}

io::Metadata run_parameters(const dem::Run<dem::RateScan>& run, const DemOutputSettings&) {
  auto m = system_parameters(dem::Protocol::rate_scan, run.system, run.numerics, run.output);
  m.emplace_back("rates", list_text(run.protocol.rates));
  m.emplace_back("strain", format_value(run.protocol.strain));
  m.emplace_back("transient_strain", format_value(run.protocol.transient_strain));
  m.emplace_back("blocks", std::to_string(run.protocol.blocks));
  return m;
}

io::Metadata run_parameters(const dem::Run<dem::StressScan>& run, const DemOutputSettings&) {
  auto m = system_parameters(dem::Protocol::stress_scan, run.system, run.numerics, run.output);
  m.emplace_back("sigmas", list_text(run.protocol.sigmas));
  m.emplace_back("time_per_point", format_value(run.protocol.time_per_point));
  m.emplace_back("feedback_time", format_value(run.protocol.feedback_time));
  m.emplace_back("initial_rate", format_value(run.protocol.initial_rate));
  m.emplace_back("blocks", std::to_string(run.protocol.blocks));
  return m;
}

struct DemRecorder::Impl {
  DemOutputSettings out;
  dem::Protocol protocol = dem::Protocol::shear;
  io::Metadata parameters;
  io::Metadata metadata;  // parameters, the run's description and settings (no provenance)
  double fields_every = 0.0;
  std::string clock_name;
  std::string gdot_source;
  SummaryContext summary;
  std::optional<dem::RunState> resume;
  std::optional<io::RunDirectory> directory;
  std::optional<DemTimeSeriesWriter> series;
  std::optional<io::Hdf5FieldWriter> fields;
  std::optional<io::Hdf5MapWriter> maps;

  [[nodiscard]] bool enabled() const { return !out.directory.empty(); }
  [[nodiscard]] std::filesystem::path file(const char* name) const { return out.directory / name; }

  template <class P>
  void init(const dem::Run<P>& run, DemOutputSettings settings, io::Metadata extra) {
    run.validate();
    out = std::move(settings);
    out.validate();
    protocol = dem::protocol_of(run.protocol);
    fields_every = run.output.fields_every;
    if (fields_every > 0.0 && !enabled()) {
      throw std::invalid_argument("fields every " + format_value(fields_every) + " need an output directory");
    }
    if (run.output.checkpoint_every > 0.0 && !enabled()) {
      throw std::invalid_argument("checkpoints every " + format_value(run.output.checkpoint_every) +
                                  " need an output directory");
    }
    if (out.map_cells > 0 && !(fields_every > 0.0)) {
      throw std::invalid_argument("stress maps (" + std::to_string(out.map_cells) +
                                  " cells) are written at the field times: they need a fields interval");
    }
    parameters = run_parameters(run, out);
    metadata = out.metadata;
    if (run.system.configuration) metadata.emplace_back("phi", format_value(packing_fraction(*run.system.configuration)));
    for (const auto& p : parameters) metadata.push_back(p);
    for (auto& e : extra) metadata.push_back(std::move(e));
    const auto mode = out.resume ? io::StartMode::resume : out.force ? io::StartMode::force : io::StartMode::fresh;
    const auto path = file("checkpoint.h5");
    directory.emplace(out.directory, mode, parameters,
                      std::vector<std::string>{"time_series.csv", "fields.h5", "stress_maps.h5", "flowcurve.csv",
                                               "checkpoint.h5", "summary.json"},
                      is_scan(protocol) ? std::vector<std::string>{} : std::vector<std::string>{"time_series.csv"},
                      [&](const io::Checkpoint& c) { (void)dem_state(c, path); });
    if (directory->checkpoint()) resume = dem_state(*directory->checkpoint(), path);
  }

  [[nodiscard]] io::Metadata file_metadata() const {
    auto m = io::provenance();
    m.emplace_back("source", "dem");
    for (const auto& e : metadata) m.push_back(e);
    return m;
  }

  void open_fields(const dem::Simulation& sim) {
    const auto profiles = dem::gradient_profiles(sim, out.field_bins);
    auto attributes = io::numeric_attributes(metadata);
    attributes.push_back({"time_axis", "t is the " + clock_name});
    if (resume && std::filesystem::exists(file("fields.h5"))) {
      fields.emplace(io::Hdf5FieldWriter::reopen(file("fields.h5"), resume->clock, profiles.y.size(),
                                                 profile_quantities()));
    } else {
      fields.emplace(file("fields.h5"), profiles.y, attributes, profile_quantities());
    }
    if (out.map_cells == 0) return;
    const auto n = static_cast<std::size_t>(out.map_cells);
    if (resume && std::filesystem::exists(file("stress_maps.h5"))) {
      maps.emplace(io::Hdf5MapWriter::reopen(file("stress_maps.h5"), resume->clock, n, n, map_quantities()));
      return;
    }
    const auto m = dem::stress_map(sim, out.map_cells, out.map_cells);
    std::vector<double> x(n), y(n);
    for (std::size_t i = 0; i < n; ++i) {
      x[i] = m.x0 + (static_cast<double>(i) + 0.5) * m.dx;
      y[i] = m.y0 + (static_cast<double>(i) + 0.5) * m.dy;
    }
    attributes.push_back({"maps", std::string("sigma_xy = local shear stress, pressure = local pressure "
                                              "(coarse-grained on map_cells x map_cells cells)")});
    maps.emplace(file("stress_maps.h5"), x, y, map_quantities(), attributes);
  }

  void save(const dem::RunState& state) {
    if (!enabled()) return;
    save_dem_checkpoint(file("checkpoint.h5"), state, parameters);
    if (is_scan(protocol)) write_flow_curve(file("flowcurve.csv"), state.points, protocol, file_metadata());
  }
};

namespace {

std::string clock_of(dem::Protocol p) {
  return p == dem::Protocol::shear || p == dem::Protocol::rate_scan ? "strain" : "time";
}

}  // namespace

DemRecorder::DemRecorder(const dem::Run<dem::ShearProtocol>& run, DemOutputSettings output)
    : impl_(std::make_unique<Impl>()) {
  impl_->init(run, std::move(output),
              {{"strain", format_value(run.protocol.strain)}, {"blocks", std::to_string(run.protocol.blocks)}});
  impl_->clock_name = clock_of(impl_->protocol);
  impl_->gdot_source = "mean_gdot = the imposed rate, wall_velocity = rate*ly (Lees-Edwards)";
  impl_->summary.settings = {{"rate", run.protocol.rate}, {"strain_requested", run.protocol.strain}};
}

DemRecorder::DemRecorder(const dem::Run<dem::WallsProtocol>& run, DemOutputSettings output)
    : impl_(std::make_unique<Impl>()) {
  impl_->init(run, std::move(output),
              {{"t_end", format_value(run.protocol.t_end)}, {"blocks", std::to_string(run.protocol.blocks)}});
  impl_->clock_name = clock_of(impl_->protocol);
  impl_->gdot_source = "mean_gdot = V_wall/H, wall_velocity = V_wall (rigid top wall over a frozen bottom)";
  impl_->summary.settings = {{"sigma", run.protocol.sigma.description()}, {"t_end_requested", run.protocol.t_end}};
}

DemRecorder::DemRecorder(const dem::Run<dem::FeedbackProtocol>& run, DemOutputSettings output)
    : impl_(std::make_unique<Impl>()) {
  impl_->init(run, std::move(output),
              {{"t_end", format_value(run.protocol.t_end)}, {"blocks", std::to_string(run.protocol.blocks)}});
  impl_->clock_name = clock_of(impl_->protocol);
  impl_->gdot_source = "mean_gdot = the feedback's rate, wall_velocity = rate*ly (Lees-Edwards)";
  impl_->summary.settings = {{"sigma", run.protocol.sigma.description()},
                             {"feedback_time", run.protocol.feedback_time},
                             {"t_end_requested", run.protocol.t_end}};
}

DemRecorder::DemRecorder(const dem::Run<dem::RateScan>& run, DemOutputSettings output)
    : impl_(std::make_unique<Impl>()) {
  impl_->init(run, std::move(output), {});
  impl_->clock_name = clock_of(impl_->protocol);
  impl_->summary.points_requested = run.protocol.rates.size();
}

DemRecorder::DemRecorder(const dem::Run<dem::StressScan>& run, DemOutputSettings output)
    : impl_(std::make_unique<Impl>()) {
  impl_->init(run, std::move(output), {});
  impl_->clock_name = clock_of(impl_->protocol);
  impl_->summary.points_requested = run.protocol.sigmas.size();
}

DemRecorder::~DemRecorder() = default;

const std::optional<dem::RunState>& DemRecorder::resume_state() const { return impl_->resume; }
bool DemRecorder::writes_files() const { return impl_->enabled(); }
std::filesystem::path DemRecorder::checkpoint_path() const { return impl_->file("checkpoint.h5"); }
const io::Metadata& DemRecorder::parameters() const { return impl_->parameters; }

void DemRecorder::on_start(const dem::Simulation& sim, bool) {
  auto& s = *impl_;
  if (!s.enabled()) return;
  s.directory->create();
  if (!is_scan(s.protocol)) {
    if (s.resume) {
      s.series.emplace(DemTimeSeriesWriter::resume(s.file("time_series.csv"), s.resume->simulation.time));
    } else {
      auto meta = s.file_metadata();
      meta.emplace_back("columns", s.gdot_source + "; sigma_min = sigma_max = mean_sigma = sigma_xy measured; steps = DEM steps; "
                                                   "sigma_imposed = the imposed stress (nan under rate control)");
      s.series.emplace(s.file("time_series.csv"), meta);
    }
  }
  if (s.fields_every > 0.0) s.open_fields(sim);
}

void DemRecorder::on_sample(const dem::Simulation&, const dem::Sample& sample) {
  if (impl_->series) impl_->series->write(sample);
}

void DemRecorder::on_fields(const dem::Simulation& sim, double clock) {
  auto& s = *impl_;
  if (!s.fields) return;
  const auto profiles = dem::gradient_profiles(sim, s.out.field_bins);
  s.fields->append(clock, profiles.sigma_xy, profiles.sliding, profiles.gamma_dot);
  if (s.maps) {
    const auto m = dem::stress_map(sim, s.out.map_cells, s.out.map_cells);
    s.maps->append(clock, {m.sigma_xy, m.pressure});
  }
}

void DemRecorder::on_checkpoint(const dem::RunState& state) { impl_->save(state); }

DemSummary DemRecorder::finish(const dem::RunOutcome& outcome) {
  auto& s = *impl_;
  s.save(outcome.state);
  if (s.fields) s.fields->set_attribute({"t_reached", outcome.clock});
  SummaryContext context = s.summary;
  if (s.resume) context.resumed_from = s.resume->clock;
  if (s.enabled()) context.checkpoint = s.file("checkpoint.h5").string();
  return summarize(outcome, context);
}

}  // namespace rheochaos::recording
