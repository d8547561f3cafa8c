// stability::discrete_spectrum against the eigenvalues of the semi-discrete system's own
// Jacobian (pde::SemiDiscreteSystem::jacobian, in the odd variable s) at a homogeneous stationary
// state: two assemblies of the same linearisation, for every scheme, boundary condition and
// relaxation rate (flow) and for the literal rate's jammed state.
//
// The Jacobian's unknowns are (s_j, w_j) at unknown nodes, w_j at fixed and dependent nodes and,
// for the plate, V. About a homogeneous state δσ = 2s δs is a similarity transform, so the
// (s, w) block at the unknown nodes has exactly discrete_spectrum's eigenvalues, with D the
// discrete Laplacian on the unknown nodes (the stencils, boundary condition substituted). The w
// of a fixed or dependent node and V feed back into nothing: they add the eigenvalue f_w = ∂ẇ/∂w
// (flow −g/Γ, jammed +g/Γ) once per such node and 0 for V. Under the periodic rate condition D
// annihilates the constant mode and the mean rate ⟨γ̇⟩ is conserved: both sides carry its
// eigenvalue 0 — simple about flow; about the jammed state a double, defective one (δ⟨γ̇⟩
// drives δw secularly, δẇ = −(g/Γ) δγ̇), which an eigensolver resolves only to ~(ε‖A‖)^½. Those
// are checked against 0 at that accuracy, the rest pairwise to 1e-8.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "rheochaos/model/local_dynamics.hpp"
#include "rheochaos/model/model_parameters.hpp"
#include "rheochaos/pde/discretisation.hpp"
#include "rheochaos/pde/semi_discrete_system.hpp"
#include "rheochaos/stability/discrete_spectrum.hpp"

using namespace rheochaos;
using model::BoundaryCondition;
using model::RelaxationRate;
using stability::StationaryState;

namespace {

using Complex = std::complex<double>;

// Largest mismatch, relative to 1 + |λ|, of a greedy nearest pairing of two eigenvalue lists.
double worst_mismatch(std::vector<Complex> a, std::vector<Complex> b) {
  EXPECT_EQ(a.size(), b.size());
  double worst = 0;
  for (Complex x : a) {
    std::size_t best = 0;
    for (std::size_t j = 1; j < b.size(); ++j)
      if (std::abs(b[j] - x) < std::abs(b[best] - x)) best = j;
    if (b.empty()) return INFINITY;
    worst = std::max(worst, std::abs(b[best] - x) / (1 + std::abs(x)));
    b.erase(b.begin() + static_cast<std::ptrdiff_t>(best));
  }
  return worst;
}

std::vector<Complex> eigenvalues(const Eigen::MatrixXd& A) {
  Eigen::EigenSolver<Eigen::MatrixXd> solver(A, false);
  EXPECT_EQ(solver.info(), Eigen::Success);
  return {solver.eigenvalues().begin(), solver.eigenvalues().end()};
}

// The discrete ∂ᵧ² on the unknown nodes' stresses, read off the discretisation's stencils.
Eigen::MatrixXd laplacian_matrix(const pde::Discretisation& g) {
  std::vector<int> unknown, row_of(g.node_count(), -1);
  for (int j = 0; j < g.node_count(); ++j) {
    if (g.kind(j) == pde::NodeKind::unknown) {
      row_of[j] = static_cast<int>(unknown.size());
      unknown.push_back(j);
    }
  }
  const auto n = static_cast<Eigen::Index>(unknown.size());
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const pde::Stencil& st = g.laplacian(unknown[i]);
    for (std::size_t k = 0; k < st.node.size(); ++k) D(i, row_of[st.node[k]]) += st.weight[k];
  }
  return D;
}

struct Case {
  pde::Scheme scheme;
  BoundaryCondition bc;
  RelaxationRate relaxation;
  StationaryState state;
  double phi, sigma;
};

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  const Case& c = info.param;
  return std::string(pde::to_string(c.scheme)) + "_" + std::string(model::to_string(c.bc)) + "_" +
         model::to_string(c.relaxation) + (c.state == StationaryState::flow ? "_flow_" : "_jammed_") +
         std::to_string(info.index);
}

std::vector<Case> all_cases() {
  std::vector<Case> cases;
  for (auto scheme : {pde::Scheme::fd2, pde::Scheme::fd4, pde::Scheme::spectral}) {
    for (auto bc : {BoundaryCondition::stress_both_walls, BoundaryCondition::stress_top,
                    BoundaryCondition::massive_plate, BoundaryCondition::periodic_rate}) {
      for (auto r : {RelaxationRate::literal, RelaxationRate::absolute, RelaxationRate::positive, RelaxationRate::braked}) {
        cases.push_back({scheme, bc, r, StationaryState::flow, 0.7975, 0.17});  // unstable flow
      }
      cases.push_back({scheme, bc, RelaxationRate::absolute, StationaryState::flow, 0.7975, 0.03});  // stable
      cases.push_back({scheme, bc, RelaxationRate::literal, StationaryState::jammed, 0.8035, 0.3});  // g < 0
      cases.push_back({scheme, bc, RelaxationRate::braked, StationaryState::jammed, 0.8035, 0.3});  // g < 0: literal there
      cases.push_back({scheme, bc, RelaxationRate::literal, StationaryState::jammed, 0.7975, 0.17});  // g > 0
    }
  }
  return cases;
}

}  // namespace

class SpectrumVersusJacobian : public ::testing::TestWithParam<Case> {};

TEST_P(SpectrumVersusJacobian, EigenvaluesAgree) {
  const Case c = GetParam();
  const model::ModelParameters params;  // Γ = 1e-3
  const model::LocalDynamics dynamics(params.flow_curve(c.phi), params.Gamma, c.relaxation);
  const int intervals = 12;
  const auto grid = pde::make_discretisation(c.scheme, c.bc, 3.0, intervals, 0.7);
  const pde::SemiDiscreteSystem system(dynamics, grid, base::Drive::constant(c.sigma));

  const int nodes = grid->node_count();
  const double w = c.state == StationaryState::flow ? dynamics.flowing_microstructure(c.sigma)
                                                    : dynamics.jammed_microstructure(c.sigma);
  const std::vector<double> u = system.pack(std::vector<double>(nodes, c.sigma), std::vector<double>(nodes, w), 0.1);
  // The state is stationary (so the Jacobian is the linearisation about a fixed point).
  std::vector<double> udot(system.size());
  system.rhs(0.0, u.data(), udot.data());
  for (int i = 0; i < system.size(); ++i) {
    if (i != system.plate_index()) {
      EXPECT_NEAR(udot[i], 0.0, 1e-9) << "unknown " << i;
    }
  }

  const Eigen::VectorXcd spectrum = stability::discrete_spectrum(c.state, dynamics, c.sigma, laplacian_matrix(*grid));
  std::vector<Complex> expected(spectrum.begin(), spectrum.end());
  const double g = dynamics.flow_curve().strain_rate(c.sigma);
  const double boundary_rate = (c.state == StationaryState::flow ? -g : g) / params.Gamma;
  for (int j = 0; j < nodes; ++j) {
    if (grid->kind(j) != pde::NodeKind::unknown) expected.emplace_back(boundary_rate);
  }
  if (system.plate_index() >= 0) expected.emplace_back(0.0);

  const Eigen::MatrixXd J = system.jacobian(0.0, u);
  std::vector<Complex> jacobian = eigenvalues(J);
  ASSERT_EQ(jacobian.size(), expected.size());
  if (c.bc == BoundaryCondition::periodic_rate) {
    const int invariant = c.state == StationaryState::flow ? 1 : 2;
    const double accuracy = 1e-6 * std::sqrt(J.cwiseAbs().maxCoeff());
    for (auto* values : {&jacobian, &expected}) {
      std::sort(values->begin(), values->end(), [](Complex x, Complex y) { return std::abs(x) < std::abs(y); });
      for (int i = 0; i < invariant; ++i) EXPECT_LT(std::abs((*values)[i]), accuracy) << (*values)[i];
      EXPECT_GT(std::abs((*values)[invariant]), 1e3 * accuracy);  // no other eigenvalue near 0
      values->erase(values->begin(), values->begin() + invariant);
    }
  }
  EXPECT_LT(worst_mismatch(jacobian, expected), 1e-8);
  EXPECT_LT(worst_mismatch(expected, jacobian), 1e-8);
}

INSTANTIATE_TEST_SUITE_P(EverySchemeAndBoundaryCondition, SpectrumVersusJacobian, ::testing::ValuesIn(all_cases()),
                         case_name);

TEST(SpectrumVersusJacobian, JammedStateOfAKinkedRateIsRefused) {
  // |γ̇| and max(γ̇, 0) are not differentiable at γ̇ = 0: no linear stability there.
  const model::ModelParameters params;
  const Eigen::MatrixXd D = -Eigen::MatrixXd::Identity(3, 3);
  {  // braked has its kink at the jammed states where g > 0 (w = γ̇₀ > bσ)
    const model::LocalDynamics braked(params.flow_curve(0.7975), params.Gamma, RelaxationRate::braked);
    EXPECT_THROW((void)stability::jammed_growth_rates(braked, 0.17, 1.0), std::invalid_argument);
  }
  for (auto r : {RelaxationRate::absolute, RelaxationRate::positive, RelaxationRate::braked}) {
    const model::LocalDynamics dynamics(params.flow_curve(0.8035), params.Gamma, r);
    if (r != RelaxationRate::braked) {
      EXPECT_THROW((void)stability::discrete_spectrum(StationaryState::jammed, dynamics, 0.3, D), std::invalid_argument);
      EXPECT_THROW((void)stability::jammed_growth_rates(dynamics, 0.3, 1.0), std::invalid_argument);
    }
    // Flow (γ̇ > 0) is the same for every rate.
    const model::LocalDynamics literal(params.flow_curve(0.7975), params.Gamma, RelaxationRate::literal);
    const model::LocalDynamics other(params.flow_curve(0.7975), params.Gamma, r);
    EXPECT_EQ(stability::flow_growth_rates(other, 0.17, 1.3).relaxational,
              stability::flow_growth_rates(literal, 0.17, 1.3).relaxational);
    EXPECT_EQ(stability::critical_wavenumber(other, 0.17), stability::critical_wavenumber(literal, 0.17));
  }
}
