// Linear regime: a small single-mode perturbation of a homogeneous stationary state, started on
// an eigenvector of the linearisation, grows or decays at the rate and frequency the stability
// analysis predicts (stability::flow_growth_rates / jammed_growth_rates), evaluated at the
// discrete effective wavenumber of the scheme (NUMERICS.md).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

#include "pde_test_support.hpp"
#include "rheochaos/stability/linear_stability.hpp"

using namespace rheochaos;
using stability::Complex;
using pde_test::base_run;

namespace {

struct LinearCase {
  const char* name;
  double phi, sigma;
  pde::InitialState state;
  pde::Scheme scheme;
  model::BoundaryCondition bc;
  int points;
  int mode;
  pde::IntegratorKind integrator = pde::IntegratorKind::cvode;
};

// The mode's continuum wavenumber.
double mode_wavenumber(model::BoundaryCondition bc, int m, double L) {
  constexpr double pi = std::numbers::pi;
  switch (bc) {
    case model::BoundaryCondition::stress_both_walls: return m * pi / L;
    case model::BoundaryCondition::stress_top: return (m - 0.5) * pi / L;
    case model::BoundaryCondition::periodic_rate: return 2 * pi * m / L;
    default: return 0;
  }
}

// Prony: for samples x_k = Re(A e^{Ω k dt}) of one complex pair, x_{k+1} = p x_k + q x_{k−1};
// least squares for (p, q), then Ω = log(z)/dt with z² − p z − q = 0.
Complex prony(const std::vector<double>& x, double dt) {
  double a11 = 0, a12 = 0, a22 = 0, b1 = 0, b2 = 0;
  for (std::size_t k = 1; k + 1 < x.size(); ++k) {
    a11 += x[k] * x[k];
    a12 += x[k] * x[k - 1];
    a22 += x[k - 1] * x[k - 1];
    b1 += x[k + 1] * x[k];
    b2 += x[k + 1] * x[k - 1];
  }
  const double det = a11 * a22 - a12 * a12;
  const double p = (b1 * a22 - b2 * a12) / det, q = (a11 * b2 - a12 * b1) / det;
  const Complex z = 0.5 * (p + std::sqrt(Complex(p * p + 4 * q)));
  return std::log(z) / dt;
}

class LinearRegime : public ::testing::TestWithParam<LinearCase> {};

TEST_P(LinearRegime, GrowthRateAndFrequencyMatchTheDispersionRelation) {
  const LinearCase c = GetParam();
  auto run = base_run(c.phi, c.sigma);
  run.grid.scheme = c.scheme;
  run.problem.bc = c.bc;
  run.grid.points = c.points;
  run.problem.initial.state = c.state;
  run.problem.model.relaxation_rate = model::RelaxationRate::literal;  // the analysis' linearisation
  run.solver.integrator = c.integrator;
  run.solver.rtol = 1e-12;
  run.solver.atol = 1e-16;
  const model::FlowCurve fc = run.problem.model.flow_curve(c.phi);
  const double Gamma = run.problem.model.Gamma;
  const auto grid = pde::make_discretisation(run.grid.scheme, run.problem.bc, run.grid.length,
                                             pde::intervals_for_points(run.problem.bc, run.grid.points));
  const double k = mode_wavenumber(c.bc, c.mode, run.grid.length);
  const double k_eff = grid->effective_wavenumber(k);
  const bool flow = c.state == pde::InitialState::stationary_flow;
  const stability::GrowthRates rates = flow ? stability::flow_growth_rates(fc, Gamma, c.sigma, k_eff)
                                           : stability::jammed_growth_rates(fc, Gamma, c.sigma, k_eff);
  // The branch that dominates (largest real part; for a complex pair the one with Im > 0).
  Complex omega = rates.hydrodynamic.real() >= rates.relaxational.real() ? rates.hydrodynamic
                                                                           : rates.relaxational;
  if (omega.imag() < 0) omega = std::conj(omega);
  // Eigenvector ratio δw/δσ (discrete_spectrum.hpp): flow δw = r b δσ/(Ω + r);
  // jammed δw = −q m δσ/(Ω − q), with r = q = γ̇(σ)/Γ, m = dγ̇₀/dσ.
  const double g = fc.strain_rate(c.sigma), r = g / Gamma, m = fc.frictionless_slope(c.sigma);
  const Complex ratio = flow ? r * fc.b / (omega + r) : -r * m / (omega - r);
  run.problem.initial.perturbation.kind = pde::PerturbationKind::mode;
  run.problem.initial.perturbation.mode = c.mode;
  run.problem.initial.perturbation.amplitude = 1e-8;
  run.problem.initial.perturbation.w_ratio = ratio.real();  // start on Re(eigenvector)

  // (The trajectory check below allows 1% of the envelope; the rate agreement actually reached is
  // printed: ~1e-5 relative for flow, ~5e-4 for the slowly decaying jammed modes, where the
  // tolerance rtol·|state| is not small against the 1e-8 perturbation over many steps.)
  // About 3 e-foldings, or 3 periods, whichever is shorter, sampled 60 times.
  const double T = std::min(3.0 / std::max(std::fabs(omega.real()), 1e-12),
                            omega.imag() > 0 ? 3 * 2 * std::numbers::pi / omega.imag() : 1e300);
  run.output.t_end = T;
  run.output.interval = T / 60;
  pde_test::Recorder rec;
  (void)pde::integrate(run, {&rec});

  // Project δσ on the mode shape at the unknown nodes.
  std::vector<double> shape;
  std::vector<int> idx;
  for (int j = 0; j < grid->node_count(); ++j) {
    if (grid->kind(j) != pde::NodeKind::unknown) continue;
    const double y = grid->nodes()[j];
    shape.push_back(c.bc == model::BoundaryCondition::stress_both_walls ? std::sin(k * y) : std::cos(k * y));
    idx.push_back(j);
  }
  std::vector<double> amplitude;
  for (const auto& sigma : rec.sigma) {
    double num = 0, den = 0;
    for (std::size_t i = 0; i < idx.size(); ++i) {
      num += shape[i] * (sigma[idx[i]] - c.sigma);
      den += shape[i] * shape[i];
    }
    amplitude.push_back(num / den);
  }
  ASSERT_NEAR(amplitude.front(), 1e-8, 1e-11);
  const double dt = run.output.interval;
  if (omega.imag() == 0.0) {
    const double measured = std::log(amplitude.back() / amplitude.front()) / (rec.t.back() - rec.t.front());
    std::printf("%s: predicted Omega = %.10g, measured %.10g\n", c.name, omega.real(), measured);
    EXPECT_NEAR(measured, omega.real(), 0.01 * std::fabs(omega.real()))
        << "predicted " << omega << " (k = " << k << ", k_h = " << k_eff << ")";
    // The state follows the single exponential at every output.
    for (std::size_t i = 0; i < amplitude.size(); ++i)
      EXPECT_NEAR(amplitude[i] / amplitude[0], std::exp(omega.real() * rec.t[i]),
                  1e-2 * std::exp(omega.real() * rec.t[i]));
  } else {
    const Complex measured = prony(amplitude, dt);
    std::printf("%s: predicted Omega = %.10g %+.10gi, measured %.10g %+.10gi\n", c.name, omega.real(),
                omega.imag(), measured.real(), measured.imag());
    EXPECT_NEAR(measured.real(), omega.real(), 0.01 * std::abs(omega)) << "predicted " << omega;
    EXPECT_NEAR(std::fabs(measured.imag()), omega.imag(), 0.01 * omega.imag()) << "predicted " << omega;
    for (std::size_t i = 0; i < amplitude.size(); ++i) {
      const double envelope = std::exp(omega.real() * rec.t[i]);
      EXPECT_NEAR(amplitude[i] / amplitude[0], envelope * std::cos(omega.imag() * rec.t[i]), 1e-2 * envelope);
    }
  }
  RecordProperty("predicted_re", std::to_string(omega.real()));
  RecordProperty("predicted_im", std::to_string(omega.imag()));
}

using model::BoundaryCondition;
using pde::InitialState;
using pde::Scheme;

const LinearCase cases[] = {
    // stable flow below the unstable window (φ = 0.7975, Γ = 1e-3)
    {"stable_fd2_walls", 0.7975, 0.03, InitialState::stationary_flow, Scheme::fd2, BoundaryCondition::stress_both_walls, 101, 2},
    // unstable flow mid-window
    {"unstable_fd2_walls", 0.7975, 0.17, InitialState::stationary_flow, Scheme::fd2, BoundaryCondition::stress_both_walls, 101, 1},
    {"unstable_fd2_top", 0.7975, 0.17, InitialState::stationary_flow, Scheme::fd2, BoundaryCondition::stress_top, 101, 1},
    {"unstable_fd2_walls_ida", 0.7975, 0.17, InitialState::stationary_flow, Scheme::fd2, BoundaryCondition::stress_both_walls, 101, 1, pde::IntegratorKind::ida},
    {"unstable_fd4_walls", 0.7975, 0.17, InitialState::stationary_flow, Scheme::fd4, BoundaryCondition::stress_both_walls, 101, 1},
    {"unstable_spectral_walls", 0.7975, 0.17, InitialState::stationary_flow, Scheme::spectral, BoundaryCondition::stress_both_walls, 33, 1},
    {"unstable_spectral_top", 0.7975, 0.17, InitialState::stationary_flow, Scheme::spectral, BoundaryCondition::stress_top, 33, 1},
    // jammed state where γ̇(σ) < 0 (φ = 0.8035): stable
    {"jammed_fd2_walls", 0.8035, 0.2, InitialState::jammed, Scheme::fd2, BoundaryCondition::stress_both_walls, 101, 1},
    {"jammed_spectral_walls", 0.8035, 0.2, InitialState::jammed, Scheme::spectral, BoundaryCondition::stress_both_walls, 33, 2},
};

}  // namespace

INSTANTIATE_TEST_SUITE_P(Modes, LinearRegime, ::testing::ValuesIn(cases),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(LinearRegimePlate, LowestPlateModeGrowsAtThePredictedRate) {
  // Plate of mass M: the lowest mode is cos(ky) with cot(kL) = M k
  // (stability::lowest_wavenumber); spectral collocation resolves it, so the continuum Ω(k)
  // applies. Unstable flow, φ = 0.7975, σ₀ = 0.17.
  for (double M : {0.2, 2.0}) {
    auto run = base_run(0.7975, 0.17);
    run.problem.bc = model::BoundaryCondition::massive_plate;
    run.problem.plate_mass = M;
    run.grid.scheme = pde::Scheme::spectral;
    run.grid.points = 41;
    run.problem.model.relaxation_rate = model::RelaxationRate::literal;
    run.solver.rtol = 1e-12;
    run.solver.atol = 1e-16;
    const model::FlowCurve fc = run.problem.model.flow_curve(run.problem.phi);
    const double k = stability::lowest_wavenumber(run.problem.bc, run.grid.length, M);
    const auto rates = stability::flow_growth_rates(fc, run.problem.model.Gamma, run.problem.drive.value, k);
    const Complex omega = rates.hydrodynamic.real() >= rates.relaxational.real() ? rates.hydrodynamic : rates.relaxational;
    ASSERT_EQ(omega.imag(), 0.0) << "expected a real unstable root here";
    ASSERT_GT(omega.real(), 0.0);
    const double r = fc.strain_rate(run.problem.drive.value) / run.problem.model.Gamma;
    const double ratio = r * fc.b / (omega.real() + r);
    const auto grid = pde::make_discretisation(run.grid.scheme, run.problem.bc, run.grid.length, run.grid.points - 1, M);
    run.problem.initial.state = pde::InitialState::profile;
    const double eps = 1e-8;
    for (double y : grid->nodes()) {
      run.problem.initial.sigma.push_back(run.problem.drive.value + eps * std::cos(k * y));
      run.problem.initial.w.push_back(fc.b * run.problem.drive.value + ratio * eps * std::cos(k * y));
    }
    run.output.t_end = 3.0 / omega.real();
    run.output.interval = run.output.t_end / 30;
    pde_test::Recorder rec;
    (void)pde::integrate(run, {&rec});
    auto amplitude = [&](const std::vector<double>& sigma) {
      double num = 0, den = 0;
      for (int j = 0; j < grid->node_count(); ++j) {
        if (grid->kind(j) != pde::NodeKind::unknown) continue;
        const double c = std::cos(k * grid->nodes()[j]);
        num += c * (sigma[j] - run.problem.drive.value);
        den += c * c;
      }
      return num / den;
    };
    const double measured = std::log(amplitude(rec.sigma.back()) / amplitude(rec.sigma.front())) / run.output.t_end;
    std::printf("plate M=%g: k=%.6f predicted Omega = %.10g, measured %.10g\n", M, k, omega.real(), measured);
    EXPECT_NEAR(measured, omega.real(), 0.01 * omega.real()) << "M = " << M;
  }
}
