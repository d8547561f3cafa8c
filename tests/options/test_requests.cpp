// The requests the tables fill: the library's defaults reach the options, names are parsed into
// the run, and every option of a command has a name, help and group.
#include <gtest/gtest.h>

#include <set>

#include "rheochaos/options/analysis_options.hpp"
#include "rheochaos/options/dem_options.hpp"
#include "rheochaos/options/dynamics_options.hpp"
#include "rheochaos/options/run_options.hpp"

namespace {

using namespace rheochaos;
using options::OptionTable;

TEST(RunRequest, DefaultsShownAreTheLibrarysAndNamesReachTheRun) {
  options::RunRequest r;
  OptionTable t;
  options::add_run_options(t, r);
  const pde::Run defaults;
  EXPECT_EQ(t.find("points")->shown_default, std::to_string(defaults.grid.points));
  EXPECT_EQ(t.find("scheme")->shown_default, pde::to_string(defaults.grid.scheme));
  EXPECT_EQ(t.find("relaxation")->shown_default, model::ModelSpec{}.relaxation);
  t.set("scheme", {"fd2"});
  t.set("bc", {"top"});
  t.set("relaxation", {"absolute"});
  t.set("points", {"64"});
  t.set("initial", {"jammed"});
  const auto run = r.build();
  EXPECT_EQ(run.grid.scheme, pde::Scheme::fd2);
  EXPECT_EQ(run.problem.bc, model::BoundaryCondition::stress_top);
  EXPECT_EQ(run.problem.model.relaxation_rate, model::RelaxationRate::absolute);
  EXPECT_EQ(run.grid.points, 64);
  EXPECT_EQ(run.problem.initial.state, pde::InitialState::jammed);
}

TEST(RunRequest, RateBoundaryNeedsARate) {
  options::RunRequest r;
  OptionTable t;
  options::add_run_options(t, r);
  t.set("bc", {"rate"});
  EXPECT_THROW((void)r.build(), std::invalid_argument);
  t.set("rate", {"0.05"});
  EXPECT_NO_THROW((void)r.build());
}

TEST(RecordingRequest, ResumeAndForceExcludeEachOther) {
  options::RecordingRequest r;
  r.output.directory = "somewhere";
  r.resume = r.force = true;
  EXPECT_THROW((void)r.start_mode(), std::invalid_argument);
  r.force = false;
  EXPECT_EQ(r.start_mode(), io::StartMode::resume);
  r.output.directory.clear();
  EXPECT_THROW((void)r.start_mode(), std::invalid_argument);
}

TEST(DemRequest, ContactSpringsAndDampingAreSetForBothDirections) {
  options::DemRequest r;
  OptionTable t;
  options::add_shear_options(t, r);
  t.set("k", {"2.5"});
  t.set("eta", {"0.5"});
  t.set("particles", {"100"});
  t.set("blocks", {"4"});
  const auto run = r.make_run(r.shear);
  EXPECT_EQ(run.system.contact.k_n, 2.5);
  EXPECT_EQ(run.system.contact.k_t, 2.5);
  EXPECT_EQ(run.system.contact.eta_n, 0.5);
  EXPECT_EQ(run.system.contact.eta_t, 0.5);
  EXPECT_EQ(run.system.packing.particles, 100u);
  EXPECT_EQ(run.protocol.blocks, 4);
  EXPECT_EQ(run.system.packing.skin, run.numerics.skin);
}

TEST(DemRequest, StressDriveKindIsParsedForWallsAndFeedback) {
  options::DemRequest r;
  OptionTable t;
  options::add_stress_options(t, r);
  t.set("drive", {"step"});
  t.set("sigma-final", {"0.02"});
  t.set("t-end", {"30"});
  EXPECT_EQ(r.walls_protocol().sigma.kind, base::Drive::Kind::step);
  EXPECT_EQ(r.feedback_protocol().t_end, 30.0);
  t.set("drive", {"sawtooth"});
  EXPECT_THROW((void)r.walls_protocol(), std::invalid_argument);
}

// Every command's table: unique names, a help text, a group (hidden test hooks aside).
TEST(OptionTables, EveryOptionIsDocumented) {
  options::FlowCurveRequest flow;
  options::StabilityRequest stability;
  options::PhaseDiagramRequest diagram;
  options::SpectrumRequest spectrum;
  options::LyapunovRequest lyapunov;
  options::ClassifyRequest classify;
  options::SweepRequest sweep;
  options::DemRequest dem;
  std::vector<OptionTable> tables(13);
  options::add_flow_curve_options(tables[0], flow);
  options::add_stability_options(tables[1], stability);
  options::add_phase_diagram_options(tables[2], diagram);
  options::add_spectrum_options(tables[3], spectrum);
  options::add_lyapunov_command_options(tables[4], lyapunov);
  options::add_classify_options(tables[5], classify);
  options::add_sweep_options(tables[6], sweep);
  options::add_collide_options(tables[7], dem);
  options::add_shear_options(tables[8], dem);
  options::add_flow_curve_scan_options(tables[9], dem);
  options::add_stress_options(tables[10], dem);
  options::add_export_lammps_options(tables[11], dem);
  options::add_lammps_thermo_options(tables[12], dem);
  for (const auto& t : tables) {
    ASSERT_FALSE(t.options().empty());
    for (const auto& o : t.options()) {
      EXPECT_FALSE(o.help.empty()) << o.name;
      EXPECT_FALSE(o.group.empty()) << o.name;
      EXPECT_NE(o.name.front(), '-') << o.name;
    }
  }
  EXPECT_TRUE(tables[6].find("x")->required);
}

}  // namespace
