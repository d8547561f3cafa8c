// What the relaxation rate does to a jammed start inside the jammed region (φ = 0.81, σ₀ = 0.3,
// where γ̇(σ₀) = −0.134 < 0), with the default perturbation (random δσ, amplitude 1e-3, seed 1)
// on the default grid (L = 10, 200 points): `positive` (no rearrangement without forward shear)
// stays jammed — max over y of |γ̇| within 10× its initial value up to t = 1000 — while
// `absolute` drifts into backward flow, and `literal` (the paper's linearisation: the jammed
// state is stable where γ̇(σ₀) < 0) decays back to rest.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>

#include "pde_test_support.hpp"

using namespace rheochaos;

namespace {

// max over y of |γ̇| at every output; raises the stop flag once it exceeds `factor` × its
// initial value.
struct StrainRateWatch : pde::IntegrationObserver {
  double factor = 10.0;
  std::atomic<bool>* stop = nullptr;
  double initial = NAN, largest = 0.0, last = NAN, last_mean = NAN, last_min = NAN;
  void on_output(const pde::Snapshot& s) override {
    const double m = std::max(std::fabs(s.min_gdot), std::fabs(s.max_gdot));
    if (std::isnan(initial)) initial = m;
    largest = std::max(largest, m);
    last = m;
    last_mean = s.mean_gdot;
    last_min = s.min_gdot;
    if (m > factor * initial && stop != nullptr) stop->store(true);
  }
};

pde::Run jammed_start(model::RelaxationRate relaxation) {
  pde::Run run;  // walls, fd2, L = 10, 200 points, default random perturbation
  run.grid.scheme = pde::Scheme::fd2;  // pinned (the former default grid)
  run.grid.points = 200;
  run.problem.phi = 0.81;
  run.problem.drive = rheochaos::base::Drive::constant(0.3);
  run.problem.initial.state = pde::InitialState::jammed;
  run.problem.model.relaxation_rate = relaxation;
  run.output.t_end = 1000.0;
  run.output.interval = 1.0;
  return run;
}

}  // namespace

TEST(JammedStart, PositiveRateStaysJammed) {
  const auto run = jammed_start(model::RelaxationRate::positive);
  ASSERT_LT(run.problem.model.flow_curve(run.problem.phi).strain_rate(run.problem.drive.value), 0.0);  // inside the jammed region
  StrainRateWatch watch;
  const auto summary = pde::integrate(run, {&watch});
  EXPECT_EQ(summary.t_reached, 1000.0);
  EXPECT_GT(watch.initial, 5e-4);  // the perturbation's own strain rate
  EXPECT_LE(watch.largest, 10 * watch.initial);
}

TEST(JammedStart, AbsoluteRateDriftsIntoBackwardFlow) {
  std::atomic<bool> stop{false};
  StrainRateWatch watch;
  watch.stop = &stop;
  const auto summary = pde::integrate(jammed_start(model::RelaxationRate::absolute), {&watch}, &stop);
  ASSERT_EQ(summary.status, pde::RunStatus::stopped) << "max |gdot| stayed within 10x its initial value up to t = " << summary.t_reached;
  EXPECT_LT(summary.t_reached, 1000.0);
  // Backward flow: the whole layer shears against the imposed stress.
  EXPECT_LT(watch.last_mean, -10 * watch.initial);
  EXPECT_LT(watch.last_min, -10 * watch.initial);
}

TEST(JammedStart, LiteralRateRelaxesBackToRest) {
  StrainRateWatch watch;
  const auto summary = pde::integrate(jammed_start(model::RelaxationRate::literal), {&watch});
  EXPECT_EQ(summary.t_reached, 1000.0);
  EXPECT_LE(watch.largest, watch.initial);
  EXPECT_LT(watch.last, 1e-6 * watch.initial);
}

TEST(JammedStart, BrakedRateRelaxesBackToRestAtPathTwo) {
  // Path 2 (φ = 0.8035) at σ₀ = 0.3, inside the jammed region: `positive` locks in the backward
  // strain rate a transient left (w frozen where γ̇ < 0), `braked` brakes it back to rest.
  for (const auto r : {model::RelaxationRate::braked, model::RelaxationRate::positive}) {
    auto run = jammed_start(r);
    run.problem.phi = 0.8035;
    run.grid.points = 64;
    run.output.t_end = 400.0;
    StrainRateWatch watch;
    const auto summary = pde::integrate(run, {&watch});
    EXPECT_EQ(summary.t_reached, 400.0);
    EXPECT_GT(watch.initial, 5e-4) << model::to_string(r);
    if (r == model::RelaxationRate::braked) {
      EXPECT_LE(watch.largest, 10 * watch.initial);
      EXPECT_LT(watch.last, 1e-3 * watch.initial);
    } else {
      EXPECT_LT(watch.last_mean, -0.5 * watch.initial);  // the locked-in backward rate
    }
  }
}
