#pragma once
// The semi-discrete σ–w model: the right-hand side, the implicit residual and their analytic
// Jacobians, usable without any ODE library (CVODE and IDA wrap it; the tangent-linear
// equations of a Lyapunov computation can use jacobian()).
//
// Continuum equations, written in the odd variable s (σ = s|s|, in which the flow curve is a
// polynomial and regular at σ = 0):
//   (a + 4c|s|³) ∂ₜs − ∂ₜw = ∂ᵧ²σ,    γ̇ = a s + c s|s|³ − w,    ∂ₜw = −R(γ̇)(w − bσ),
// with the relaxation rate R(γ̇) of model::RelaxationRate. The local terms (γ̇, the mass factor,
// ẇ and their derivatives) are model::LocalDynamics'; this class adds the discrete ∂ᵧ²σ and the
// boundary conditions. The mass factor a + 4c|s|³ ≥ a is bounded away from 0 for a > 0
// (φ < φ_η); σ < 0 is evaluated with the odd extension of the flow curve. NegativeStress::reject is enforced by the integrator (it stops at
// the first zero crossing of σ); this class always evaluates the odd extension.
//
// Unknown vector u (size()): nodes in increasing y, each contributing s_j (unknown nodes only)
// then w_j; for the plate condition the plate velocity V is the last entry. So s and w are
// interleaved and every Jacobian of a finite-difference scheme is banded with small
// bandwidth. Explicit form:
//   ṡ_j = (Δσ_j + ẇ_j) / (a + 4c|s_j|³),   ẇ_j = −R(γ̇_j)(w_j − bσ_j),   V̇ = (σ₀ − σ(L))/M.
// Implicit (residual) form, F(u, u̇) = 0:
//   F_s = (a + 4c|s|³) ṡ − ẇ − Δσ,   F_w = ẇ + R(γ̇)(w − bσ),   F_V = V̇ − (σ₀ − σ(L))/M.
//
// Discrete flux balance (fd2, trapezoid weights): d/dt Σ_j ω_j γ̇_j equals the discrete
// ∂ᵧσ(L) − ∂ᵧσ(0) exactly; for the plate, V(t) = Σ_j ω_j γ̇_j(t) is preserved.
#include <Eigen/Dense>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "rheochaos/base/drive.hpp"
#include "rheochaos/model/flow_curve.hpp"
#include "rheochaos/model/local_dynamics.hpp"
#include "rheochaos/model/model_parameters.hpp"
#include "rheochaos/pde/discretisation.hpp"

namespace rheochaos::pde {

// Nodal fields of one state.
struct Fields {
  std::vector<double> sigma, w, gdot;  // at every node
  double plate_velocity = 0.0;         // V (plate condition), else 0
};

// Immutable after construction: every member function is const and keeps no work buffers, so
// any number of threads may call one object at once.
class SemiDiscreteSystem {
 public:
  // dynamics: the local equations at the chosen φ (a ≥ 0); drive: the driving stress σ₀(t)
  // (walls, top, plate; ignored by the periodic rate condition). Throws std::invalid_argument
  // for bad values.
  SemiDiscreteSystem(model::LocalDynamics dynamics, std::shared_ptr<const Discretisation> grid,
                     base::Drive drive);
  // fc: flow curve at the chosen φ; Gamma > 0.
  SemiDiscreteSystem(model::FlowCurve fc, double Gamma, model::RelaxationRate relaxation,
                     std::shared_ptr<const Discretisation> grid, base::Drive drive);
  // Constant drive σ₀(t) = sigma0.
  SemiDiscreteSystem(model::FlowCurve fc, double Gamma, model::RelaxationRate relaxation,
                     std::shared_ptr<const Discretisation> grid, double sigma0);

  [[nodiscard]] int size() const { return size_; }
  [[nodiscard]] const Discretisation& discretisation() const { return *grid_; }
  [[nodiscard]] std::shared_ptr<const Discretisation> discretisation_ptr() const { return grid_; }
  [[nodiscard]] const model::LocalDynamics& local_dynamics() const { return dynamics_; }
  [[nodiscard]] const model::FlowCurve& flow_curve() const { return dynamics_.flow_curve(); }
  [[nodiscard]] double Gamma() const { return dynamics_.Gamma(); }
  [[nodiscard]] base::Drive drive() const { return drive_; }
  // σ₀(t).
  [[nodiscard]] double driving_stress(double t) const { return drive_.at(t); }
  [[nodiscard]] model::RelaxationRate relaxation_rate() const { return dynamics_.relaxation_rate(); }

  // Index of s_j in u, or −1 if node j has no stress unknown.
  [[nodiscard]] int s_index(int node) const { return s_index_[node]; }
  [[nodiscard]] int w_index(int node) const { return w_index_[node]; }
  // Index of V in u (plate), or −1.
  [[nodiscard]] int plate_index() const { return plate_index_; }
  // Per-unknown names "s[j]", "w[j]", "V" (for checkpoints and error messages).
  [[nodiscard]] std::vector<std::string> unknown_names() const;

  // Explicit right-hand side u̇ = f(t, u). Pointers to size() doubles.
  void rhs(double t, const double* u, double* udot) const;
  // Implicit residual F(t, u, u̇).
  void residual(double t, const double* u, const double* udot, double* res) const;

  // Structural nonzeros (row, col) of ∂f/∂u, shared by ∂F/∂u + c ∂F/∂u̇, fixed at construction.
  [[nodiscard]] const std::vector<std::pair<int, int>>& jacobian_pattern() const { return pattern_; }
  // Values of ∂f/∂u at (t, u), in pattern order (values: jacobian_pattern().size() doubles).
  void jacobian_values(double t, const double* u, double* values) const;
  // Values of ∂F/∂u + cj ∂F/∂u̇ at (t, u, u̇), in pattern order.
  void residual_jacobian_values(double t, const double* u, const double* udot, double cj,
                                double* values) const;
  // Band widths of the pattern (max row − col and col − row).
  [[nodiscard]] int lower_bandwidth() const { return lower_; }
  [[nodiscard]] int upper_bandwidth() const { return upper_; }

  // Dense ∂f/∂u (for tests, small systems, tangent-linear dynamics).
  [[nodiscard]] Eigen::MatrixXd jacobian(double t, const std::vector<double>& u) const;
  // Tangent-linear right-hand side: Jv = (∂f/∂u)(t, u) · v (pointers to size()): O(nonzeros),
  // or O(n log n) where the grid has a fast ∂ᵧ² (periodic spectral: FFT).
  void jacobian_vector_product(double t, const double* u, const double* v, double* Jv) const;

  // Whether jacobian_values(), residual_jacobian_values() and jacobian() exist: not on grids
  // without stencils (periodic spectral above Discretisation::dense_stencil_limit nodes), whose
  // jacobian_pattern() then holds only the local (s_j, w_j) entries. J·v exists everywhere.
  [[nodiscard]] bool has_assembled_jacobian() const { return grid_->has_stencils(); }

  // What the products J·v at one (t, u) share, for matrix-free Newton–Krylov solvers: made once
  // by linearise(), then each linearised_product() costs one ∂ᵧ² application (FFT or
  // stencils) and O(n). Owned by the caller (e.g. the integrator's workspace), so the system
  // itself stays immutable and shareable.
  struct Linearisation {
    double t = 0.0;
    std::vector<double> u;             // the state it was made at
    std::vector<double> slope;         // per node: dσ/ds = 2|s| at unknown nodes, else 0
    std::vector<double> inverse_mass;  // per node: 1/m(s) at unknown nodes
    std::vector<double> ss, sw, ws, ww;
    std::vector<double> dependent;     // per node: ∂ẇ/∂σ at dependent nodes
  };
  void linearise(double t, const double* u, Linearisation& out) const;
  // Jv = (∂f/∂u)(t, u)·v at the linearisation's (t, u).
  void linearised_product(const Linearisation& l, const double* v, double* Jv) const;

  // State from nodal fields: sigma and w at every node (sigma at fixed/dependent nodes is
  // ignored: it follows from the unknowns); V for the plate.
  [[nodiscard]] std::vector<double> pack(const std::vector<double>& sigma,
                                         const std::vector<double>& w,
                                         double plate_velocity = 0.0) const;
  // Fields of the state u at time t (σ at fixed and dependent nodes follows σ₀(t)).
  [[nodiscard]] Fields fields(double t, const std::vector<double>& u) const;
  // Nodal stresses only (node_count() doubles).
  void stresses(double t, const double* u, double* sigma) const;
  // ∫₀ᴸ γ̇ dy (quadrature): velocity of the top relative to the bottom (periodic: over a period).
  [[nodiscard]] double integrated_strain_rate(double t, const std::vector<double>& u) const;
  // d/dt ∫γ̇ dy along the trajectory, from the right-hand side and dσ₀/dt (flux-balance checks).
  [[nodiscard]] double integrated_strain_rate_derivative(double t, const std::vector<double>& u) const;

 private:
  model::LocalDynamics dynamics_;
  std::shared_ptr<const Discretisation> grid_;
  base::Drive drive_;
  int size_ = 0, plate_index_ = -1, lower_ = 0, upper_ = 0;
  std::vector<int> s_index_, w_index_;
  std::vector<std::pair<int, int>> pattern_;
  // Positions into pattern_ for one node's rows, built once.
  struct RowPlan {
    NodeKind kind = NodeKind::unknown;
    std::vector<int> stencil_pos;  // unknown: (s_j, s_k) per Laplacian entry; dependent: (w_j, s_k)
    int ss = -1, sw = -1, ws = -1, ww = -1;
  };
  std::vector<RowPlan> plan_;
  std::vector<int> plate_pos_;
  int plate_diag_ = -1;
  void stresses_at(double sigma0, const double* u, double* sigma) const;
  void require_assembled_jacobian() const;
  // s at node j: the unknown, or the odd square root of σ_j at fixed and dependent nodes.
  [[nodiscard]] double node_s(int j, const double* u, const double* sigma) const {
    return s_index_[j] >= 0 ? u[s_index_[j]] : model::odd_sqrt(sigma[j]);
  }
  template <class Add>
  void assemble(double t, const double* u, const double* udot, double cj, bool residual_form,
                Add&& add) const;
};

}  // namespace rheochaos::pde
