// Consistency of the integrator: stationary states stay stationary, CVODE and IDA agree,
// finite differences and spectral agree, discrete flux balance (plate velocity = ∫γ̇ dy,
// conserved mean rate under rate control), checkpoint/resume, negative-stress rejection, NaN
// detection, the stop flag.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <algorithm>
#include <cstdio>
#include <numbers>

#include "pde_test_support.hpp"

using namespace rheochaos;
using model::BoundaryCondition;
using pde_test::base_run;
using pde_test::max_abs_diff;
using pde_test::Recorder;

namespace {

constexpr BoundaryCondition all_bcs[] = {BoundaryCondition::stress_both_walls, BoundaryCondition::stress_top,
                                         BoundaryCondition::massive_plate, BoundaryCondition::periodic_rate};
constexpr pde::Scheme all_schemes[] = {pde::Scheme::fd2, pde::Scheme::fd4, pde::Scheme::spectral};

// A smooth non-stationary profile compatible with every boundary condition: σ = σ₀,
// w = bσ₀ + B sin²(πy/L) (w − bσ vanishes at the ends, even about them).
void smooth_profile(pde::Run& run, double B) {
  const auto grid = pde::make_discretisation(run.grid.scheme, run.problem.bc, run.grid.length,
                                             pde::intervals_for_points(run.problem.bc, run.grid.points), run.problem.plate_mass);
  const model::FlowCurve fc = run.problem.model.flow_curve(run.problem.phi);
  double sigma0 = run.problem.drive.value;
  run.problem.initial.state = pde::InitialState::profile;
  run.problem.initial.sigma.clear();
  run.problem.initial.w.clear();
  for (double y : grid->nodes()) {
    const double s = std::sin(std::numbers::pi * y / run.grid.length);
    run.problem.initial.sigma.push_back(sigma0);
    run.problem.initial.w.push_back(fc.b * sigma0 + B * s * s);
  }
}

}  // namespace

TEST(Stationary, HomogeneousStatesStayStationary) {
  for (auto bc : all_bcs) {
    for (auto scheme : all_schemes) {
      for (auto state : {pde::InitialState::stationary_flow, pde::InitialState::jammed}) {
        if (state == pde::InitialState::jammed && bc == BoundaryCondition::periodic_rate) continue;
        // flow: stable σ on path 1; jammed: stable jammed state on path 2
        auto run = state == pde::InitialState::stationary_flow ? base_run(0.7975, 0.03) : base_run(0.8035, 0.2);
        run.problem.initial.state = state;
        run.problem.bc = bc;
        run.grid.scheme = scheme;
        run.problem.rate = run.problem.model.flow_curve(run.problem.phi).strain_rate(0.03);
        run.grid.points = scheme == pde::Scheme::spectral ? 25 : 41;
        run.problem.model.relaxation_rate = model::RelaxationRate::literal;
        run.output.t_end = 50;
        run.output.interval = 10;
        Recorder rec;
        (void)pde::integrate(run, {&rec});
        const std::vector<double> expected(rec.sigma.front().size(), run.problem.drive.value);
        for (std::size_t i = 0; i < rec.t.size(); ++i) {
          EXPECT_LT(max_abs_diff(rec.sigma[i], expected), 1e-9)
              << model::to_string(bc) << " " << pde::to_string(scheme) << " t=" << rec.t[i];
          EXPECT_LT(max_abs_diff(rec.w[i], rec.w.front()), 1e-9);
        }
      }
    }
  }
}

TEST(Agreement, CvodeAndIdaAgree) {
  struct Combo {
    BoundaryCondition bc;
    pde::Scheme scheme;
  };
  std::vector<Combo> combos;
  for (auto bc : all_bcs) combos.push_back({bc, pde::Scheme::fd2});
  combos.push_back({BoundaryCondition::stress_both_walls, pde::Scheme::fd4});
  combos.push_back({BoundaryCondition::massive_plate, pde::Scheme::fd4});
  combos.push_back({BoundaryCondition::stress_top, pde::Scheme::spectral});
  combos.push_back({BoundaryCondition::periodic_rate, pde::Scheme::spectral});
  for (auto [bc, scheme] : combos) {
    auto run = base_run(0.7975, 0.17);
    run.problem.bc = bc;
    run.grid.scheme = scheme;
    run.problem.rate = 0.05;
    run.grid.points = scheme == pde::Scheme::spectral ? 33 : 51;
    run.output.t_end = 5;
    run.output.interval = 0.5;
    run.solver.rtol = 1e-9;
    run.solver.atol = 1e-12;
    smooth_profile(run, 0.02);
    Recorder cv, ida;
    (void)pde::integrate(run, {&cv});
    run.solver.integrator = pde::IntegratorKind::ida;
    (void)pde::integrate(run, {&ida});
    ASSERT_EQ(cv.t.size(), ida.t.size());
    double change = max_abs_diff(cv.sigma.back(), cv.sigma.front());
    ASSERT_GT(change, 1e-4) << "the test run must actually evolve";
    for (std::size_t i = 0; i < cv.t.size(); ++i) {
      EXPECT_LT(max_abs_diff(cv.sigma[i], ida.sigma[i]), 1e-6) << model::to_string(bc) << " " << pde::to_string(scheme) << " t=" << cv.t[i];
      EXPECT_LT(max_abs_diff(cv.gdot[i], ida.gdot[i]), 1e-6) << model::to_string(bc) << " " << pde::to_string(scheme) << " t=" << cv.t[i];
    }
  }
}

TEST(Agreement, FiniteDifferencesConvergeToSpectral) {
  // A smooth relaxation (stable σ₀ = 0.03): σ(L/2, t) and ∫γ̇ dy from fd2 and fd4 on 161 points
  // against Chebyshev/Fourier collocation on 33/32 points.
  for (auto bc : all_bcs) {
    auto run = base_run(0.7975, 0.03);
    run.problem.bc = bc;
    run.problem.rate = 0.05;
    run.output.t_end = 3;
    run.output.interval = 1;
    run.solver.rtol = 1e-11;
    run.solver.atol = 1e-14;
    const bool periodic = bc == BoundaryCondition::periodic_rate;
    auto solve = [&](pde::Scheme scheme, int points) {
      run.grid.scheme = scheme;
      run.grid.points = points;
      smooth_profile(run, 0.01);
      Recorder rec;
      (void)pde::integrate(run, {&rec});
      std::vector<double> mid;
      // Copied: the system is a temporary and its nodes die with it.
      const std::vector<double> y = pde::make_system(run).discretisation().nodes();
      const auto j = static_cast<std::size_t>(std::find_if(y.begin(), y.end(), [&](double v) {
                                                 return std::fabs(v - 0.5 * run.grid.length) < 1e-9;
                                               }) - y.begin());
      EXPECT_LT(j, y.size());
      for (const auto& sigma : rec.sigma) mid.push_back(sigma[j]);
      return std::make_pair(mid, rec.wall_velocity);
    };
    const auto spec = solve(pde::Scheme::spectral, periodic ? 32 : 33);
    const auto fd4 = solve(pde::Scheme::fd4, periodic ? 160 : 161);
    const auto fd2 = solve(pde::Scheme::fd2, periodic ? 160 : 161);
    ASSERT_GT(std::fabs(spec.first.back() - spec.first.front()), 1e-4);
    double e4 = 0, e2 = 0, v4 = 0, v2 = 0;
    for (std::size_t i = 1; i < spec.first.size(); ++i) {
      e4 = std::max(e4, std::fabs(fd4.first[i] - spec.first[i]));
      e2 = std::max(e2, std::fabs(fd2.first[i] - spec.first[i]));
      v4 = std::max(v4, std::fabs(fd4.second[i] - spec.second[i]));
      v2 = std::max(v2, std::fabs(fd2.second[i] - spec.second[i]));
    }
    std::printf("%s: |fd4 - spectral| sigma(L/2) %.2e, velocity %.2e; |fd2 - spectral| %.2e, %.2e\n",
                std::string(model::to_string(bc)).c_str(), e4, v4, e2, v2);
    EXPECT_LT(e2, 1e-5) << model::to_string(bc);
    EXPECT_LT(e4, 1e-8) << model::to_string(bc);
    EXPECT_LT(e4, 0.01 * e2) << model::to_string(bc);
    if (!periodic) {
      EXPECT_LT(v2, 1e-4) << model::to_string(bc);
      EXPECT_LT(v4, 1e-7) << model::to_string(bc);
    }
  }
}

TEST(FluxBalance, PlateVelocityEqualsIntegratedStrainRate) {
  // V obeys M dV/dt = σ₀ − σ(L) on its own; ∫γ̇ dy follows d/dt ∫γ̇ = ∂ᵧσ(L) − ∂ᵧσ(0) with the
  // bottom at rest. fd2 (trapezoid) balances exactly, so V = ∫γ̇ to the integration tolerance.
  for (auto scheme : all_schemes) {
    auto run = base_run(0.7975, 0.03);
    run.problem.bc = BoundaryCondition::massive_plate;
    run.problem.plate_mass = 0.5;
    run.grid.scheme = scheme;
    run.grid.points = scheme == pde::Scheme::spectral ? 33 : 81;
    run.output.t_end = 5;
    run.output.interval = 0.5;
    run.solver.rtol = 1e-10;
    run.solver.atol = 1e-13;
    smooth_profile(run, 0.02);
    Recorder rec;
    (void)pde::integrate(run, {&rec});
    ASSERT_GT(std::fabs(rec.plate_velocity.back() - rec.plate_velocity.front()), 1e-3);
    const double tol = scheme == pde::Scheme::fd2 ? 1e-8 : (scheme == pde::Scheme::fd4 ? 1e-5 : 1e-7);
    for (std::size_t i = 0; i < rec.t.size(); ++i) {
      EXPECT_NEAR(rec.plate_velocity[i], rec.wall_velocity[i], tol) << pde::to_string(scheme) << " t=" << rec.t[i];
    }
  }
}

TEST(FluxBalance, RateControlConservesTheMeanStrainRate) {
  for (auto scheme : all_schemes) {
    auto run = base_run(0.7975, 0.17);
    run.problem.bc = BoundaryCondition::periodic_rate;
    run.problem.rate = 0.05;  // with a profile the imposed mean rate is the profile's
    run.grid.scheme = scheme;
    run.grid.points = scheme == pde::Scheme::spectral ? 32 : 80;
    run.output.t_end = 5;
    run.output.interval = 0.5;
    run.solver.rtol = 1e-10;
    run.solver.atol = 1e-13;
    smooth_profile(run, 0.02);
    Recorder rec;
    (void)pde::integrate(run, {&rec});
    ASSERT_GT(max_abs_diff(rec.sigma.back(), rec.sigma.front()), 1e-4);
    for (std::size_t i = 0; i < rec.t.size(); ++i)
      EXPECT_NEAR(rec.mean_gdot[i], rec.mean_gdot.front(), 1e-8) << pde::to_string(scheme) << " t=" << rec.t[i];
  }
}

TEST(FluxBalance, DerivativeOfIntegratedStrainRateEqualsBoundaryFluxes) {
  // Spectral walls: d/dt ∫γ̇ dy (from the right-hand side) against ∂ᵧσ(L) − ∂ᵧσ(0) from an
  // independent Chebyshev differentiation of the nodal stresses (barycentric derivative).
  auto run = base_run(0.7975, 0.03);
  run.grid.scheme = pde::Scheme::spectral;
  run.grid.points = 33;
  run.output.t_end = 1;
  smooth_profile(run, 0.02);
  Recorder rec;
  (void)pde::integrate(run, {&rec});
  const auto sys = pde::make_system(run);
  const auto& y = sys.discretisation().nodes();
  const int n = static_cast<int>(y.size()) - 1;
  auto derivative_at = [&](const std::vector<double>& f, int i) {
    // Lagrange derivative at node i with barycentric weights (−1)^j, halved at the ends.
    auto wgt = [&](int j) { return ((j % 2) ? -1.0 : 1.0) * ((j == 0 || j == n) ? 0.5 : 1.0); };
    double d = 0;
    for (int j = 0; j <= n; ++j)
      if (j != i) d += wgt(j) / wgt(i) * (f[j] - f[i]) / (y[i] - y[j]);
    return d;
  };
  for (std::size_t k = 1; k < rec.t.size(); ++k) {
    const double flux = derivative_at(rec.sigma[k], n) - derivative_at(rec.sigma[k], 0);
    const double ddt = sys.integrated_strain_rate_derivative(rec.t[k], rec.unknowns[k]);
    EXPECT_NEAR(ddt, flux, 1e-8 * (1 + std::fabs(flux))) << "t=" << rec.t[k];
    EXPECT_GT(std::fabs(flux), 1e-5);
  }
}

TEST(Checkpoint, ResumeReproducesAnUninterruptedRun) {
  for (auto integrator : {pde::IntegratorKind::cvode, pde::IntegratorKind::ida}) {
    auto run = base_run(0.7975, 0.17);
    run.grid.points = 101;
    run.output.t_end = 20;
    run.output.interval = 1;
    run.solver.integrator = integrator;
    run.solver.rtol = 1e-9;
    run.solver.atol = 1e-12;
    run.problem.initial.perturbation = {pde::PerturbationKind::random, 1e-3, 42, 1, {}};
    Recorder full;
    (void)pde::integrate(run, {&full});
    // checkpoint at t = 8
    const std::size_t c = 8;
    ASSERT_DOUBLE_EQ(full.t[c], 8.0);
    run.resume = pde::Resume{pde::State{full.t[c], full.unknowns[c]}, {}};
    Recorder resumed;
    const auto summary = pde::integrate(run, {&resumed});
    ASSERT_EQ(resumed.t.size(), full.t.size() - c - 1) << "the resume point is not reported again";
    ASSERT_GT(max_abs_diff(full.sigma.back(), full.sigma[c]), 1e-3);
    for (std::size_t i = 0; i < resumed.t.size(); ++i) {
      EXPECT_DOUBLE_EQ(resumed.t[i], full.t[c + 1 + i]);
      EXPECT_LT(max_abs_diff(resumed.sigma[i], full.sigma[c + 1 + i]), 1e-6) << "t=" << resumed.t[i];
    }
    EXPECT_DOUBLE_EQ(summary.t_reached, 20.0);
  }
}

// Stopped by the flag, then resumed from the outcome (state and output series): the statistics
// are those of the uninterrupted run, also when the resume extends t_end (the window moves to
// the second half of the longer run). The old integrator averaged only the resumed call.
TEST(Checkpoint, StatisticsAfterStopAndResumeEqualTheUninterruptedRun) {
  struct StopAt : pde::Observer {
    std::atomic<bool>* flag;
    double t_stop;
    StopAt(std::atomic<bool>* f, double t) : flag(f), t_stop(t) {}
    void on_output(const pde::Snapshot& s) override {
      if (s.t >= t_stop) flag->store(true);
    }
  };
  auto run = base_run(0.7975, 0.15);  // the unstable window: <gdot> oscillates
  run.problem.model.relaxation_rate = model::RelaxationRate::absolute;
  run.grid.points = 48;
  run.output.t_end = 30;
  run.solver.rtol = 1e-9;
  run.solver.atol = 1e-11;
  run.problem.initial.perturbation = {pde::PerturbationKind::random, 1e-3, 1, 1, {}};
  const auto whole = pde::run(run);
  ASSERT_TRUE(whole.completed());
  ASSERT_EQ(whole.statistics.samples, 16);  // t = 15, 16, …, 30
  ASSERT_GT(whole.statistics.std_gdot, 1e-3) << "the case should oscillate";

  for (double t_stop : {7.0, 20.0}) {  // before and inside the window
    std::atomic<bool> stop{false};
    StopAt stopper(&stop, t_stop);
    const auto first = pde::run(run, {&stopper}, &stop);
    ASSERT_EQ(first.status, pde::RunStatus::stopped);
    ASSERT_EQ(first.t_reached, t_stop);
    auto rest = run;
    rest.resume = pde::Resume{first.final_state, first.samples};
    const auto second = pde::run(rest);
    ASSERT_TRUE(second.completed());
    EXPECT_EQ(second.samples.size(), whole.samples.size());
    EXPECT_EQ(second.statistics.samples, whole.statistics.samples) << "stopped at " << t_stop;
    // Resumed and uninterrupted trajectories differ by the restart's local errors (tolerance).
    EXPECT_NEAR(second.statistics.mean_gdot, whole.statistics.mean_gdot, 1e-6) << "stopped at " << t_stop;
    EXPECT_NEAR(second.statistics.std_gdot, whole.statistics.std_gdot, 1e-6) << "stopped at " << t_stop;
  }

  // A run to t = 15, extended to t = 30: the window becomes [15, 30], as for the whole run.
  auto shorter = run;
  shorter.output.t_end = 15;
  const auto first = pde::run(shorter);
  ASSERT_TRUE(first.completed());
  EXPECT_EQ(first.statistics.samples, 8);  // t = 7.5 … 15: 8, …, 15
  auto extended = run;
  extended.resume = pde::Resume{first.final_state, first.samples};
  const auto second = pde::run(extended);
  EXPECT_EQ(second.statistics.samples, whole.statistics.samples);
  EXPECT_NEAR(second.statistics.mean_gdot, whole.statistics.mean_gdot, 1e-6);
  EXPECT_NEAR(second.statistics.std_gdot, whole.statistics.std_gdot, 1e-6);
}

// Welford's update: no cancellation for a large mean with small fluctuations, where the old
// Σx²/n − mean² lost every digit.
TEST(Checkpoint, RunStatisticsAreNumericallyStable) {
  std::vector<pde::OutputSample> samples;
  for (int k = 0; k <= 100; ++k) samples.push_back({static_cast<double>(k), 1e6 + (k % 2 == 0 ? 1e-4 : -1e-4)});
  samples.insert(samples.begin() + 60, samples[59]);  // a resume point reported twice counts once
  pde::OutputSchedule schedule;
  schedule.t_end = 100;
  const auto s = pde::run_statistics(samples, schedule);
  EXPECT_EQ(s.samples, 51);
  EXPECT_NEAR(s.mean_gdot, 1e6 + 1e-4 / 51, 1e-9);  // 26 of the 51 samples (t = 50 … 100) are even
  EXPECT_NEAR(s.std_gdot, 1e-4 * std::sqrt(1.0 - 1.0 / (51.0 * 51.0)), 1e-9);
}

TEST(Checkpoint, StopFlagEndsTheRunCleanlyAtAnOutput) {
  struct Stopper : pde::IntegrationObserver {
    std::atomic<bool>* flag;
    explicit Stopper(std::atomic<bool>* f) : flag(f) {}
    void on_output(const pde::Snapshot& s) override {
      if (s.t >= 3) flag->store(true);
    }
  };
  std::atomic<bool> stop{false};
  Stopper stopper(&stop);
  auto run = base_run();
  run.output.t_end = 10;
  run.problem.initial.perturbation.kind = pde::PerturbationKind::random;
  const auto summary = pde::integrate(run, {&stopper}, &stop);
  EXPECT_TRUE((summary.status == pde::RunStatus::stopped));
  EXPECT_DOUBLE_EQ(summary.t_reached, 3.0);
  EXPECT_DOUBLE_EQ(summary.final_state.t, 3.0);
  EXPECT_EQ(static_cast<int>(summary.final_state.unknowns.size()), pde::make_system(run).size());
}

TEST(Errors, NegativeStressIsRejectedAtTheCrossingTime) {
  // A deep stress dip with the microstructure far above bσ: γ̇ < 0 there drives σ through 0.
  auto run = base_run(0.7975, 0.17);
  run.problem.model.relaxation_rate = model::RelaxationRate::absolute;  // keeps the dip flowing through sigma = 0
  run.grid.points = 101;
  run.output.t_end = 5;
  run.output.interval = 0.05;
  run.problem.initial.state = pde::InitialState::profile;
  const auto grid = pde::make_discretisation(run.grid.scheme, run.problem.bc, run.grid.length, 100);
  for (double y : grid->nodes()) {
    const double dip = std::exp(-(y - 5) * (y - 5));
    run.problem.initial.sigma.push_back(0.17 - 0.165 * dip);
    run.problem.initial.w.push_back(0.17 + 0.2 * dip);
  }
  Recorder odd;
  (void)pde::integrate(run, {&odd});
  double first_negative = -1;
  for (std::size_t i = 0; i < odd.t.size(); ++i)
    if (odd.min_sigma[i] < 0) {
      first_negative = odd.t[i];
      break;
    }
  ASSERT_GT(first_negative, 0) << "the odd extension run must reach sigma < 0";
  run.problem.model.negative_stress = model::NegativeStress::reject;
  try {
    (void)pde::integrate(run);
    FAIL() << "expected NegativeStressError";
  } catch (const pde::NegativeStressError& e) {
    EXPECT_LE(e.time(), first_negative);
    EXPECT_GT(e.time(), first_negative - 0.05 - 1e-12);
    const auto sys = pde::make_system(run);
    const auto f = sys.fields(e.last_good_state().t, e.last_good_state().unknowns);
    EXPECT_NEAR(*std::min_element(f.sigma.begin(), f.sigma.end()), 0.0, 1e-8);
    EXPECT_NE(std::string(e.what()).find("t = "), std::string::npos);
  }
}

TEST(Errors, NonFiniteStateStopsWithAnIntegrationError) {
  for (auto integrator : {pde::IntegratorKind::cvode, pde::IntegratorKind::ida}) {
    auto run = base_run();
    run.solver.integrator = integrator;
    run.problem.initial.state = pde::InitialState::profile;
    const int nodes = run.grid.points;
    run.problem.initial.sigma.assign(nodes, 0.17);
    run.problem.initial.w.assign(nodes, 0.17);
    run.problem.initial.sigma[nodes / 2] = 1e300;  // s|s|³ overflows: f(u) is not finite
    bool caught = false;
    try {
      (void)pde::integrate(run);
    } catch (const pde::IntegrationError& e) {
      caught = true;
      for (double v : e.last_good_state().unknowns) EXPECT_TRUE(std::isfinite(v));
    } catch (const std::invalid_argument&) {
      caught = true;  // IDA refuses the non-finite initial derivative up front
    }
    EXPECT_TRUE(caught) << pde::to_string(integrator);
  }
}

TEST(Errors, DivergingSolutionStopsWithTheLastGoodState) {
  // The guard compares max |σ|, |w|, |γ̇| with the limit at every output: a limit between the
  // initial fields (σ = w = 0.17) and a growing perturbation's peak must stop the run there.
  auto run = base_run(0.7975, 0.17);
  run.problem.initial.perturbation.kind = pde::PerturbationKind::mode;
  run.problem.initial.perturbation.mode = 1;
  run.problem.initial.perturbation.amplitude = 1e-3;
  run.output.t_end = 30;
  run.output.interval = 0.5;
  run.solver.divergence_limit = 0.18;
  Recorder seen;
  try {
    (void)pde::integrate(run, {&seen});
    FAIL() << "a solution beyond the divergence limit was reported as a result";
  } catch (const pde::IntegrationError& e) {
    EXPECT_NE(std::string(e.what()).find("diverging"), std::string::npos) << e.what();
    ASSERT_FALSE(seen.t.empty());
    EXPECT_DOUBLE_EQ(e.last_good_state().t, seen.t.back());  // the last state handed to observers
    EXPECT_GT(e.time(), e.last_good_state().t);
  }
  run.solver.divergence_limit = 0.0;
  EXPECT_THROW((void)pde::integrate(run), std::invalid_argument);
}
