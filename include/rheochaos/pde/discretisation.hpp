#pragma once
// Spatial discretisation of the 1D σ–w model on y ∈ [0, L], behind one interface.
//
// A discretisation is purely linear algebra on nodal stresses σ_j (j = 0 … node_count()−1):
// it says which nodes carry an unknown stress, and gives every other stress and the discrete
// ∂ᵧ²σ at the unknown nodes as linear combinations ("stencils") of the unknown-node stresses
// plus a multiple of the driving stress σ₀. The model (SemiDiscreteSystem) composes these with
// the local equations; nothing here knows about the flow curve.
//
// Node kinds:
//   unknown    σ_j evolves (its odd square root s_j is a state variable)
//   fixed      σ_j = σ₀ (a stress-controlled wall)
//   dependent  σ_j = a stencil of the unknown stresses (+ σ₀): a derivative boundary condition
//              imposed by "boundary bordering" (fd4, spectral)
// Every node carries a microstructure unknown w_j whatever its kind.
//
// Schemes and boundary conditions (h = L/n, n intervals):
//   fd2       y_j = j h. Conventions of numerics/finite_difference_laplacian.hpp:
//             walls: unknown j = 1…n−1, fixed 0 and n;
//             top:   unknown j = 0…n−1 (ghost σ₋₁ = σ₁), fixed n;
//             plate: unknown j = 0…n (ghost at 0; at n the ghost from the Robin condition
//                    ∂ᵧσ(L) = (σ₀ − σ_n)/M, i.e. row n = 2(σ_{n−1} − σ_n)/h² + (2/h)(σ₀−σ_n)/M);
//             rate:  periodic, n distinct nodes j = 0…n−1.
//             For walls/top/rate the continuum modes are exact eigenvectors with eigenvalue
//             −k_h², k_h² = (4/h²) sin²(kh/2) (effective_wavenumber()).
//             Quadrature: trapezoid (exact discrete flux balance, see SemiDiscreteSystem).
//   fd4       5-point centred stencil inside, 6-point one-sided 4th-order stencil at j = 1 and
//             n−1; ∂ᵧσ conditions by a 5-point one-sided 4th-order derivative at the boundary
//             node, which becomes dependent. walls: unknown 1…n−1; top: 0 dependent, n fixed;
//             plate: 0 and n dependent; rate: periodic 5-point. Quadrature: 4th-order Gregory
//             (periodic: uniform). Needs n ≥ 8 (bounded), n ≥ 5 (periodic).
//   spectral  Chebyshev–Gauss–Lobatto collocation y_j = L(1 − cos(πj/n))/2, j = 0…n, with the
//             boundary conditions by bordering (walls: 0, n fixed; top: 0 dependent, n fixed;
//             plate: 0 and n dependent), Clenshaw–Curtis quadrature; rate: Fourier collocation
//             on n uniform periodic nodes: dense stencils (the circulant second-derivative
//             matrix) up to dense_stencil_limit nodes, and at every n the same operator by FFT
//             (fast_laplacian(), O(n log n)), which the semi-discrete system uses for its
//             right-hand side and J·v. Above dense_stencil_limit only the FFT operator exists
//             (matrix-free solvers only). Needs n ≥ 4; Chebyshev n ≤ 1024.
//
// The plate boundary condition: the top plate (mass M per unit area, density of the fluid 1)
// obeys M dV/dt = σ₀ − σ(L); the fluid sticks to it, v(L) = V, and ∂ₜv = ∂ᵧσ, so
// ∂ᵧσ(L) = dV/dt = (σ₀ − σ(L))/M. The bottom is at rest: ∂ᵧσ(0) = 0.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "rheochaos/model/boundary_condition.hpp"
#include "rheochaos/pde/fourier_second_derivative.hpp"

namespace rheochaos::pde {

enum class Scheme { fd2, fd4, spectral };

// "fd2", "fd4", "spectral" — the CLI's --scheme names.
[[nodiscard]] std::string_view to_string(Scheme);
// Throws std::invalid_argument naming the text if it is none of the above.
[[nodiscard]] Scheme parse_scheme(std::string_view name);

enum class NodeKind { unknown, fixed, dependent };

// A linear combination  Σ_k weight[k] σ_{node[k]} + drive σ₀  over unknown nodes only.
struct Stencil {
  std::vector<int> node;
  std::vector<double> weight;
  double drive = 0.0;
  // sigma: nodal stresses indexed by node number (only the unknown ones are read).
  [[nodiscard]] double apply(const double* sigma, double sigma0) const;
};

class Discretisation {
 public:
  virtual ~Discretisation() = default;

  [[nodiscard]] virtual Scheme scheme() const = 0;
  [[nodiscard]] model::BoundaryCondition boundary_condition() const { return bc_; }
  [[nodiscard]] double length() const { return length_; }
  [[nodiscard]] int intervals() const { return intervals_; }
  [[nodiscard]] double plate_mass() const { return plate_mass_; }
  [[nodiscard]] bool periodic() const { return bc_ == model::BoundaryCondition::periodic_rate; }

  // Nodes y_j, ascending, in [0, L] (periodic: [0, L), L excluded).
  [[nodiscard]] const std::vector<double>& nodes() const { return y_; }
  [[nodiscard]] int node_count() const { return static_cast<int>(y_.size()); }
  [[nodiscard]] NodeKind kind(int node) const { return kind_[node]; }
  // Quadrature weights: ∫₀ᴸ f dy ≈ Σ_j weight_j f(y_j); they sum to L.
  [[nodiscard]] const std::vector<double>& quadrature_weights() const { return weights_; }

  // Grids above this many nodes have no dense stencils (periodic spectral; Chebyshev grids
  // are refused beyond it).
  static constexpr int dense_stencil_limit = 1024;
  // Whether laplacian() and boundary_stress() exist: every grid but periodic spectral ones
  // above dense_stencil_limit nodes, which have only fast_laplacian() (and so no assembled
  // Jacobian).
  [[nodiscard]] bool has_stencils() const { return !rows_.empty(); }
  // Discrete ∂ᵧ²σ at an unknown node (boundary conditions and dependent nodes substituted).
  // Throws std::logic_error on a grid without stencils.
  [[nodiscard]] const Stencil& laplacian(int node) const { return row(node); }
  // σ at a fixed (σ₀) or dependent node.
  [[nodiscard]] const Stencil& boundary_stress(int node) const { return row(node); }
  // Whether ∂ᵧ² has a fast transform: periodic spectral (FFT).
  [[nodiscard]] bool has_fast_laplacian() const { return fourier_ != nullptr; }
  // ∂ᵧ²σ at every node from all nodal stresses (node_count() values each, may alias) in
  // O(n log n); equals laplacian(j).apply(sigma, σ₀) to rounding. Throws std::logic_error
  // unless has_fast_laplacian(). Thread-safe (per-call scratch).
  void fast_laplacian(const double* sigma, double* out) const;
  // Plate only: dV/dt = (σ₀ − σ(L))/M as a stencil; throws std::logic_error otherwise.
  [[nodiscard]] const Stencil& plate_acceleration() const;

  // The wavenumber −λ of the discrete ∂ᵧ² sees for a continuum mode e^{iky} in the interior
  // (fd2: (2/h)|sin(kh/2)|; fd4: from the 5-point stencil; spectral: k).
  [[nodiscard]] virtual double effective_wavenumber(double k) const = 0;
  // Smallest number of intervals the scheme accepts for this boundary condition.
  [[nodiscard]] virtual int minimum_intervals() const = 0;

 protected:
  Discretisation(model::BoundaryCondition bc, double length, int intervals, double plate_mass);
  model::BoundaryCondition bc_;
  double length_;
  int intervals_;
  double plate_mass_;
  std::vector<double> y_, weights_;
  std::vector<NodeKind> kind_;
  std::vector<Stencil> rows_;  // laplacian (unknown nodes) or boundary stress (others)
  Stencil plate_row_;
  std::shared_ptr<const FourierSecondDerivative> fourier_;

 private:
  [[nodiscard]] const Stencil& row(int node) const {
    if (rows_.empty()) no_stencils();
    return rows_[node];
  }
  [[noreturn]] void no_stencils() const;
};

// Builds the discretisation. `intervals` is n above (bounded: n+1 nodes; periodic: n nodes).
// plate_mass is used (and must be > 0) only for the plate condition.
// Throws std::invalid_argument, naming the value, for L ≤ 0 or not finite, a grid too coarse
// (or too fine, spectral) for the scheme, or a bad plate mass.
[[nodiscard]] std::shared_ptr<const Discretisation> make_discretisation(
    Scheme scheme, model::BoundaryCondition bc, double length, int intervals,
    double plate_mass = 1.0);

// Number of intervals for a grid of `points` nodes: points − 1 (bounded), points (periodic).
[[nodiscard]] int intervals_for_points(model::BoundaryCondition bc, int points);

}  // namespace rheochaos::pde
