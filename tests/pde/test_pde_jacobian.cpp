// Analytic Jacobians of the semi-discrete system against central difference quotients, for
// every scheme, boundary condition and relaxation-rate form.
#include <gtest/gtest.h>

#include <random>

#include "pde_test_support.hpp"

using namespace rheochaos;
using pde_test::base_run;

namespace {

struct Case {
  pde::Scheme scheme;
  model::BoundaryCondition bc;
  model::RelaxationRate relaxation;
};

std::vector<double> perturbed_state(const pde::SemiDiscreteSystem& sys, std::uint64_t seed) {
  // A state far from stationarity, with σ < 0 at some nodes and γ̇ of both signs.
  const int nodes = sys.discretisation().node_count();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> sig(-0.05, 0.4), ww(0.0, 0.3);
  std::vector<double> sigma(nodes), w(nodes);
  for (int j = 0; j < nodes; ++j) {
    sigma[j] = sig(rng);
    w[j] = ww(rng);
  }
  return sys.pack(sigma, w, 0.3);
}

class JacobianTest : public ::testing::TestWithParam<Case> {};

TEST_P(JacobianTest, AnalyticMatchesDifferenceQuotient) {
  const Case c = GetParam();
  auto run = base_run();
  run.grid.scheme = c.scheme;
  run.problem.bc = c.bc;
  run.problem.rate = 0.05;
  run.grid.points = c.scheme == pde::Scheme::spectral ? 13 : 15;
  run.problem.model.relaxation_rate = c.relaxation;
  const pde::SemiDiscreteSystem sys = pde::make_system(run);
  const int n = sys.size();
  for (std::uint64_t seed : {1u, 2u}) {
    const std::vector<double> u = perturbed_state(sys, seed);
    const Eigen::MatrixXd J = sys.jacobian(0.0, u);
    Eigen::MatrixXd Jfd(n, n);
    std::vector<double> up(u), um(u), fp(n), fm(n);
    for (int k = 0; k < n; ++k) {
      const double h = 1e-6 * std::max(1.0, std::fabs(u[k]));
      up = u;
      um = u;
      up[k] += h;
      um[k] -= h;
      sys.rhs(0.0, up.data(), fp.data());
      sys.rhs(0.0, um.data(), fm.data());
      for (int i = 0; i < n; ++i) Jfd(i, k) = (fp[i] - fm[i]) / (2 * h);
    }
    const double scale = Jfd.cwiseAbs().maxCoeff();
    EXPECT_LT((J - Jfd).cwiseAbs().maxCoeff(), 1e-6 * scale) << "seed " << seed;
    // Tangent-linear product equals the dense Jacobian times a vector.
    {
      Eigen::VectorXd v = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
      std::vector<double> Jv(n);
      sys.jacobian_vector_product(0.0, u.data(), v.data(), Jv.data());
      const Eigen::VectorXd expected = J * v;
      for (int i = 0; i < n; ++i) EXPECT_NEAR(Jv[i], expected[i], 1e-12 * (1 + J.cwiseAbs().maxCoeff()));
    }
    // Every nonzero of the difference quotient lies in the declared pattern.
    Eigen::MatrixXd in_pattern = Eigen::MatrixXd::Zero(n, n);
    for (auto [r, col] : sys.jacobian_pattern()) in_pattern(r, col) = 1;
    for (int i = 0; i < n; ++i) {
      for (int k = 0; k < n; ++k) {
        if (in_pattern(i, k) == 0) {
          EXPECT_LT(std::fabs(Jfd(i, k)), 1e-7 * scale) << i << "," << k;
        }
      }
    }

    // Residual Jacobian ∂F/∂u + cj ∂F/∂u̇ at an arbitrary u̇.
    std::vector<double> udot(n);
    std::mt19937_64 rng(seed + 10);
    std::normal_distribution<double> normal;
    for (double& v : udot) v = normal(rng);
    const double cj = 37.0;
    std::vector<double> values(sys.jacobian_pattern().size());
    sys.residual_jacobian_values(0.0, u.data(), udot.data(), cj, values.data());
    Eigen::MatrixXd R = Eigen::MatrixXd::Zero(n, n);
    for (std::size_t k = 0; k < values.size(); ++k)
      R(sys.jacobian_pattern()[k].first, sys.jacobian_pattern()[k].second) += values[k];
    Eigen::MatrixXd Rfd(n, n);
    std::vector<double> rp(n), rm(n), vp(udot), vm(udot);
    for (int k = 0; k < n; ++k) {
      const double h = 1e-6 * std::max(1.0, std::fabs(u[k]));
      up = u;
      um = u;
      up[k] += h;
      um[k] -= h;
      sys.residual(0.0, up.data(), udot.data(), rp.data());
      sys.residual(0.0, um.data(), udot.data(), rm.data());
      for (int i = 0; i < n; ++i) Rfd(i, k) = (rp[i] - rm[i]) / (2 * h);
      vp = udot;
      vm = udot;
      vp[k] += 1e-6;
      vm[k] -= 1e-6;
      sys.residual(0.0, u.data(), vp.data(), rp.data());
      sys.residual(0.0, u.data(), vm.data(), rm.data());
      for (int i = 0; i < n; ++i) Rfd(i, k) += cj * (rp[i] - rm[i]) / 2e-6;
    }
    const double rscale = Rfd.cwiseAbs().maxCoeff();
    EXPECT_LT((R - Rfd).cwiseAbs().maxCoeff(), 1e-6 * rscale) << "seed " << seed;
    // Residual and right-hand side describe the same system: F(u, f(u)) = 0.
    std::vector<double> f(n), res(n);
    sys.rhs(0.0, u.data(), f.data());
    sys.residual(0.0, u.data(), f.data(), res.data());
    double fmax = 0;
    for (double v : f) fmax = std::max(fmax, std::fabs(v));
    for (int i = 0; i < n; ++i) EXPECT_LT(std::fabs(res[i]), 1e-10 * (1 + fmax)) << i;
  }
}

std::vector<Case> all_cases() {
  std::vector<Case> cases;
  for (auto scheme : {pde::Scheme::fd2, pde::Scheme::fd4, pde::Scheme::spectral})
    for (auto bc : {model::BoundaryCondition::stress_both_walls, model::BoundaryCondition::stress_top,
                    model::BoundaryCondition::massive_plate, model::BoundaryCondition::periodic_rate})
      for (auto r : {model::RelaxationRate::literal, model::RelaxationRate::absolute, model::RelaxationRate::positive,
                     model::RelaxationRate::braked})
        cases.push_back({scheme, bc, r});
  return cases;
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  return std::string(pde::to_string(info.param.scheme)) + "_" +
         std::string(model::to_string(info.param.bc)) + "_" +
         model::to_string(info.param.relaxation);
}

}  // namespace

INSTANTIATE_TEST_SUITE_P(AllSchemes, JacobianTest, ::testing::ValuesIn(all_cases()), case_name);

TEST(Bandwidth, FiniteDifferencesAreBandedWithSmallWidth) {
  auto run = base_run();
  run.grid.points = 201;
  for (auto scheme : {pde::Scheme::fd2, pde::Scheme::fd4}) {
    run.grid.scheme = scheme;
    const auto sys = pde::make_system(run);
    EXPECT_LE(sys.lower_bandwidth(), scheme == pde::Scheme::fd2 ? 2 : 9);
    EXPECT_LE(sys.upper_bandwidth(), scheme == pde::Scheme::fd2 ? 2 : 9);
  }
}
