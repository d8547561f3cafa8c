// Bad settings are rejected with std::invalid_argument naming the value.
#include <gtest/gtest.h>

#include <string>

#include "pde_test_support.hpp"

using namespace rheochaos;
using pde_test::base_run;

namespace {

void expect_rejected(const pde::Run& run, const std::string& fragment) {
  try {
    run.validate();
    ADD_FAILURE() << "accepted settings, expected a message containing '" << fragment << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(PdeSettings, DefaultsAreValid) { EXPECT_NO_THROW(base_run().validate()); }

TEST(PdeSettings, GridTooCoarseForTheScheme) {
  auto run = base_run();
  run.grid.points = 2;
  expect_rejected(run, "2 points");
  run.grid.points = 8;
  run.grid.scheme = pde::Scheme::fd4;
  expect_rejected(run, "8 points");
  run.grid.points = 9;
  EXPECT_NO_THROW(run.validate());
  run.grid.scheme = pde::Scheme::spectral;
  run.grid.points = 4;
  expect_rejected(run, "4 points");
  run.grid.points = 2000;
  expect_rejected(run, "too fine");
  run.grid.scheme = pde::Scheme::fd2;
  run.grid.points = 100'000'000;  // would allocate gigabytes before the first step
  expect_rejected(run, "too fine");
}

TEST(PdeSettings, LengthAndTimes) {
  auto run = base_run();
  run.grid.length = 0;
  expect_rejected(run, "L = 0");
  run.grid.length = -3;
  expect_rejected(run, "L = -3");
  run = base_run();
  run.output.t_end = 0;
  expect_rejected(run, "t_end = 0");
  run.output.t_end = -1;
  expect_rejected(run, "t_end = -1");
  run = base_run();
  run.output.interval = 0;
  expect_rejected(run, "output interval = 0");
  run = base_run();
  run.output.times = {0.5, 0.4};
  expect_rejected(run, "output time 0.4");
}

TEST(PdeSettings, Tolerances) {
  auto run = base_run();
  run.solver.rtol = 0;
  expect_rejected(run, "rtol = 0");
  run.solver.rtol = 0.5;
  expect_rejected(run, "rtol = 0.5");
  run.solver.rtol = 1e-15;
  expect_rejected(run, "rtol = 1e-15");
  run = base_run();
  run.solver.atol = -1e-8;
  expect_rejected(run, "atol = -1e-08");
  run.solver.atol = std::nan("");
  expect_rejected(run, "atol = nan");
  run = base_run();
  run.solver.max_order = 6;
  expect_rejected(run, "max order = 6");
  run = base_run();
  run.solver.max_step = -1;
  expect_rejected(run, "max step = -1");
}

TEST(PdeSettings, NoFlowingStateForAFlowingInitialCondition) {
  // φ = 0.8035 (path 2), σ inside the jammed window: γ̇(σ) < 0.
  auto run = base_run(0.8035, 0.2);
  ASSERT_LT(run.problem.model.flow_curve(0.8035).strain_rate(0.2), 0);
  expect_rejected(run, "sigma0 = 0.2");
  run.problem.initial.state = pde::InitialState::jammed;
  EXPECT_NO_THROW(run.validate());
  // The integrator refuses too (it validates).
  run.problem.initial.state = pde::InitialState::stationary_flow;
  EXPECT_THROW((void)pde::integrate(run), std::invalid_argument);
}

TEST(PdeSettings, BoundaryConditionSpecificValues) {
  auto run = base_run();
  run.problem.bc = model::BoundaryCondition::massive_plate;
  run.problem.plate_mass = 0;
  expect_rejected(run, "plate mass M = 0");
  run = base_run();
  run.problem.bc = model::BoundaryCondition::periodic_rate;
  expect_rejected(run, "rate = nan");
  run.problem.rate = 0.05;
  EXPECT_NO_THROW(run.validate());
  run.problem.initial.state = pde::InitialState::jammed;
  expect_rejected(run, "jammed");
  run = base_run();
  run.problem.drive = base::Drive::constant(-0.1);
  expect_rejected(run, "sigma0 = -0.1");
}

TEST(PdeSettings, BadProfileAndResumeState) {
  auto run = base_run();
  run.problem.initial.state = pde::InitialState::profile;
  run.problem.initial.sigma.assign(5, 0.17);
  run.problem.initial.w.assign(5, 0.17);
  EXPECT_THROW((void)pde::integrate(run), std::invalid_argument);
  run = base_run();
  run.resume = pde::Resume{pde::State{0.5, std::vector<double>(3, 0.1)}, {}};
  EXPECT_THROW((void)pde::integrate(run), std::invalid_argument);
}

TEST(PdeSettings, NamesRoundTrip) {
  for (auto s : {pde::Scheme::fd2, pde::Scheme::fd4, pde::Scheme::spectral})
    EXPECT_EQ(pde::parse_scheme(pde::to_string(s)), s);
  EXPECT_THROW((void)pde::parse_scheme("fd3"), std::invalid_argument);
  EXPECT_EQ(pde::parse_integrator("ida"), pde::IntegratorKind::ida);
  EXPECT_THROW((void)pde::parse_integrator("euler"), std::invalid_argument);
  for (auto k : {pde::PerturbationKind::none, pde::PerturbationKind::random, pde::PerturbationKind::mode})
    EXPECT_EQ(pde::parse_perturbation_kind(pde::to_string(k)), k);
  EXPECT_THROW((void)pde::parse_perturbation_kind("noise"), std::invalid_argument);
}
