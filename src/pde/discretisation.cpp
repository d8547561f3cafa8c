#include "rheochaos/pde/discretisation.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>

#include "rheochaos/base/validation.hpp"

namespace rheochaos::pde {
namespace {

using model::BoundaryCondition;
using base::format_value;
constexpr double pi = std::numbers::pi;

// A row over all nodes before fixed/dependent nodes are substituted.
struct RawRow {
  std::map<int, double> c;
  double drive = 0.0;
};

}  // namespace

std::string_view to_string(Scheme s) {
  switch (s) {
    case Scheme::fd2: return "fd2";
    case Scheme::fd4: return "fd4";
    case Scheme::spectral: return "spectral";
  }
  return "?";
}

Scheme parse_scheme(std::string_view name) {
  for (auto s : {Scheme::fd2, Scheme::fd4, Scheme::spectral}) {
    if (name == to_string(s)) return s;
  }
  throw std::invalid_argument("scheme '" + std::string(name) + "' is not one of fd2, fd4, spectral");
}

double Stencil::apply(const double* sigma, double sigma0) const {
  double sum = drive * sigma0;
  for (std::size_t k = 0; k < node.size(); ++k) sum += weight[k] * sigma[node[k]];
  return sum;
}

Discretisation::Discretisation(BoundaryCondition bc, double length, int intervals, double plate_mass)
    : bc_(bc), length_(length), intervals_(intervals), plate_mass_(plate_mass) {}

const Stencil& Discretisation::plate_acceleration() const {
  if (bc_ != BoundaryCondition::massive_plate) {
    throw std::logic_error("plate_acceleration() is defined only for the plate boundary condition");
  }
  return plate_row_;
}

void Discretisation::fast_laplacian(const double* sigma, double* out) const {
  if (!fourier_) {
    throw std::logic_error("no fast second-derivative transform for the " + std::string(to_string(scheme())) +
                           " scheme with the " + std::string(model::to_string(bc_)) + " boundary condition");
  }
  fourier_->apply(sigma, out);
}

void Discretisation::no_stencils() const {
  throw std::logic_error("the periodic spectral grid of " + std::to_string(node_count()) +
                         " nodes has no dense stencils (more than " + std::to_string(dense_stencil_limit) +
                         "): only its FFT operator");
}

int intervals_for_points(BoundaryCondition bc, int points) {
  return bc == BoundaryCondition::periodic_rate ? points : points - 1;
}

namespace {

// Shared construction: the scheme fills kinds, raw Laplacian rows of unknown nodes, and the
// dependent relations (already over unknown nodes + drive); build() finishes the stencils.
class Assembled final : public Discretisation {
 public:
  Assembled(Scheme scheme, BoundaryCondition bc, double length, int intervals, double plate_mass)
      : Discretisation(bc, length, intervals, plate_mass), scheme_(scheme) {}

  Scheme scheme() const override { return scheme_; }

  double effective_wavenumber(double k) const override {
    const double h = length_ / intervals_;
    switch (scheme_) {
      case Scheme::fd2: return 2.0 / h * std::fabs(std::sin(0.5 * k * h));
      case Scheme::fd4:
        return std::sqrt((30.0 - 32.0 * std::cos(k * h) + 2.0 * std::cos(2.0 * k * h)) /
                         (12.0 * h * h));
      case Scheme::spectral: return k;
    }
    return k;
  }

  int minimum_intervals() const override { return min_intervals(scheme_, bc_); }

  static int min_intervals(Scheme scheme, BoundaryCondition bc) {
    const bool periodic = bc == BoundaryCondition::periodic_rate;
    switch (scheme) {
      case Scheme::fd2: return periodic ? 3 : 2;
      case Scheme::fd4: return periodic ? 5 : 8;
      case Scheme::spectral: return 4;
    }
    return 2;
  }

  void build();

 private:
  Scheme scheme_;
  std::map<int, Stencil> dependent_;  // σ at dependent nodes, over unknown nodes + drive
  RawRow plate_raw_;

  void build_fd2(std::vector<RawRow>& raw);
  void build_fd4(std::vector<RawRow>& raw);
  void build_spectral(std::vector<RawRow>& raw);

  // Substitute fixed (σ₀) and dependent nodes; keep unknown nodes.
  Stencil finish(const RawRow& row) const {
    std::map<int, double> acc;
    double drive = row.drive;
    for (const auto& [j, c] : row.c) {
      switch (kind_[j]) {
        case NodeKind::unknown: acc[j] += c; break;
        case NodeKind::fixed: drive += c; break;
        case NodeKind::dependent: {
          const Stencil& dep = dependent_.at(j);
          drive += c * dep.drive;
          for (std::size_t k = 0; k < dep.node.size(); ++k) acc[dep.node[k]] += c * dep.weight[k];
          break;
        }
      }
    }
    Stencil s;
    s.drive = drive;
    for (const auto& [j, c] : acc) {
      s.node.push_back(j);
      s.weight.push_back(c);
    }
    return s;
  }
  // A relation over raw nodes that must already be unknown nodes (+ drive).
  static Stencil direct(const RawRow& row) {
    Stencil s;
    s.drive = row.drive;
    for (const auto& [j, c] : row.c) {
      s.node.push_back(j);
      s.weight.push_back(c);
    }
    return s;
  }
};

void Assembled::build() {
  const int n = intervals_;
  const int nodes = periodic() ? n : n + 1;
  y_.assign(nodes, 0.0);
  kind_.assign(nodes, NodeKind::unknown);
  weights_.assign(nodes, 0.0);
  std::vector<RawRow> raw(nodes);
  switch (scheme_) {
    case Scheme::fd2: build_fd2(raw); break;
    case Scheme::fd4: build_fd4(raw); break;
    case Scheme::spectral: build_spectral(raw); break;
  }
  if (scheme_ == Scheme::spectral && periodic()) fourier_ = std::make_shared<FourierSecondDerivative>(n, length_);
  rows_.clear();
  if (scheme_ == Scheme::spectral && periodic() && n > dense_stencil_limit) return;  // FFT only
  rows_.assign(nodes, Stencil{});
  for (int j = 0; j < nodes; ++j) {
    switch (kind_[j]) {
      case NodeKind::unknown: rows_[j] = finish(raw[j]); break;
      case NodeKind::fixed: rows_[j] = Stencil{{}, {}, 1.0}; break;
      case NodeKind::dependent: rows_[j] = dependent_.at(j); break;
    }
  }
  if (bc_ == BoundaryCondition::massive_plate) plate_row_ = finish(plate_raw_);
}

void Assembled::build_fd2(std::vector<RawRow>& raw) {
  const int n = intervals_;
  const double h = length_ / n, c = 1.0 / (h * h);
  for (std::size_t j = 0; j < y_.size(); ++j) y_[j] = static_cast<double>(j) * h;
  if (periodic()) {
    for (int j = 0; j < n; ++j) {
      raw[j].c[(j + n - 1) % n] += c;
      raw[j].c[j] += -2 * c;
      raw[j].c[(j + 1) % n] += c;
      weights_[j] = h;
    }
    return;
  }
  for (int j = 0; j <= n; ++j) weights_[j] = (j == 0 || j == n) ? 0.5 * h : h;
  for (int j = 1; j < n; ++j) {
    raw[j].c[j - 1] += c;
    raw[j].c[j] += -2 * c;
    raw[j].c[j + 1] += c;
  }
  switch (bc_) {
    case BoundaryCondition::stress_both_walls:
      kind_[0] = kind_[n] = NodeKind::fixed;
      break;
    case BoundaryCondition::stress_top:
      raw[0].c[0] += -2 * c;  // ghost σ₋₁ = σ₁ (∂ᵧσ = 0 at the wall at rest)
      raw[0].c[1] += 2 * c;
      kind_[n] = NodeKind::fixed;
      break;
    case BoundaryCondition::massive_plate: {
      raw[0].c[0] += -2 * c;
      raw[0].c[1] += 2 * c;
      // ghost σ_{n+1} = σ_{n−1} + 2h D with D = ∂ᵧσ(L) = (σ₀ − σ_n)/M
      const double M = plate_mass_;
      raw[n].c[n - 1] += 2 * c;
      raw[n].c[n] += -2 * c - 2.0 / (h * M);
      raw[n].drive += 2.0 / (h * M);
      plate_raw_.c[n] = -1.0 / M;
      plate_raw_.drive = 1.0 / M;
      break;
    }
    case BoundaryCondition::periodic_rate: break;
  }
}

void Assembled::build_fd4(std::vector<RawRow>& raw) {
  const int n = intervals_;
  const double h = length_ / n, c = 1.0 / (12.0 * h * h);
  for (std::size_t j = 0; j < y_.size(); ++j) y_[j] = static_cast<double>(j) * h;
  constexpr double centred[5] = {-1, 16, -30, 16, -1};
  if (periodic()) {
    for (int j = 0; j < n; ++j) {
      for (int k = -2; k <= 2; ++k) raw[j].c[(j + k + 2 * n) % n] += c * centred[k + 2];
      weights_[j] = h;
    }
    return;
  }
  // 4th-order Gregory quadrature.
  constexpr double end_weights[3] = {3.0 / 8.0, 7.0 / 6.0, 23.0 / 24.0};
  for (int j = 0; j <= n; ++j) weights_[j] = h;
  for (int k = 0; k < 3; ++k) weights_[k] = weights_[n - k] = h * end_weights[k];
  for (int j = 2; j <= n - 2; ++j) {
    for (int k = -2; k <= 2; ++k) raw[j].c[j + k] += c * centred[k + 2];
  }
  constexpr double one_sided[6] = {10, -15, -4, 14, -6, 1};  // ∂² at node 1 from nodes 0…5
  for (int k = 0; k < 6; ++k) {
    raw[1].c[k] += c * one_sided[k];
    raw[n - 1].c[n - k] += c * one_sided[k];
  }
  // ∂ᵧσ(0) = (−25σ0 + 48σ1 − 36σ2 + 16σ3 − 3σ4)/(12h) = 0
  auto neumann_bottom = [&] {
    kind_[0] = NodeKind::dependent;
    RawRow r;
    r.c = {{1, 48.0 / 25.0}, {2, -36.0 / 25.0}, {3, 16.0 / 25.0}, {4, -3.0 / 25.0}};
    dependent_[0] = direct(r);
  };
  switch (bc_) {
    case BoundaryCondition::stress_both_walls:
      kind_[0] = kind_[n] = NodeKind::fixed;
      break;
    case BoundaryCondition::stress_top:
      neumann_bottom();
      kind_[n] = NodeKind::fixed;
      break;
    case BoundaryCondition::massive_plate: {
      neumann_bottom();
      // (25σn − 48σn−1 + 36σn−2 − 16σn−3 + 3σn−4)/(12h) = (σ₀ − σn)/M
      const double M = plate_mass_, d = 25.0 / (12.0 * h) + 1.0 / M, e = 1.0 / (12.0 * h * d);
      kind_[n] = NodeKind::dependent;
      RawRow r;
      r.c = {{n - 1, 48 * e}, {n - 2, -36 * e}, {n - 3, 16 * e}, {n - 4, -3 * e}};
      r.drive = 1.0 / (M * d);
      dependent_[n] = direct(r);
      plate_raw_.c[n] = -1.0 / M;
      plate_raw_.drive = 1.0 / M;
      break;
    }
    case BoundaryCondition::periodic_rate: break;
  }
}

void Assembled::build_spectral(std::vector<RawRow>& raw) {
  const int n = intervals_;
  if (periodic()) {
    // Fourier collocation: circulant second-derivative matrix from the DFT of −κ² (only up to
    // dense_stencil_limit nodes; above it build() keeps the FFT operator alone).
    const double h = length_ / n;
    for (int j = 0; j < n; ++j) {
      y_[j] = j * h;
      weights_[j] = h;
    }
    if (n > dense_stencil_limit) return;
    std::vector<double> column(n, 0.0);
    for (int d = 0; d < n; ++d) {
      double sum = 0.0;
      for (int m = -(n - 1) / 2; m <= n / 2; ++m) {
        const double kappa = 2 * pi * m / length_;
        const double term = -kappa * kappa * std::cos(2 * pi * m * d / n);  // Nyquist once
        sum += term;
      }
      column[d] = sum / n;
    }
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) raw[j].c[k] = column[(j - k + n) % n];
    return;
  }
  // Chebyshev–Gauss–Lobatto: x_j = cos(πj/n), y = L(1 − x)/2.
  Eigen::VectorXd x(n + 1);
  for (int j = 0; j <= n; ++j) {
    x[j] = std::cos(pi * j / n);
    y_[j] = 0.5 * length_ * (1.0 - x[j]);
  }
  y_[0] = 0.0;
  y_[n] = length_;
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(n + 1, n + 1);
  auto cw = [&](int j) { return ((j == 0 || j == n) ? 2.0 : 1.0) * ((j % 2) ? -1.0 : 1.0); };
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      if (i != j) D(i, j) = cw(i) / cw(j) / (x[i] - x[j]);
    }
    D(i, i) = -D.row(i).sum();  // negative-sum trick
  }
  D *= -2.0 / length_;  // d/dy = −(2/L) d/dx
  const Eigen::MatrixXd D2 = D * D;
  // Clenshaw–Curtis weights (Trefethen, clencurt), scaled by L/2.
  {
    std::vector<double> w(n + 1, 0.0), v(n - 1, 1.0);
    auto theta = [&](int j) { return pi * j / n; };
    if (n % 2 == 0) {
      w[0] = w[n] = 1.0 / (n * n - 1.0);
      for (int k = 1; k < n / 2; ++k)
        for (int j = 1; j < n; ++j) v[j - 1] -= 2 * std::cos(2 * k * theta(j)) / (4.0 * k * k - 1);
      for (int j = 1; j < n; ++j) v[j - 1] -= std::cos(n * theta(j)) / (n * n - 1.0);
    } else {
      w[0] = w[n] = 1.0 / (static_cast<double>(n) * n);
      for (int k = 1; k <= (n - 1) / 2; ++k)
        for (int j = 1; j < n; ++j) v[j - 1] -= 2 * std::cos(2 * k * theta(j)) / (4.0 * k * k - 1);
    }
    for (int j = 1; j < n; ++j) w[j] = 2 * v[j - 1] / n;
    for (int j = 0; j <= n; ++j) weights_[j] = 0.5 * length_ * w[j];
  }
  for (int j = 0; j <= n; ++j)
    for (int k = 0; k <= n; ++k) raw[j].c[k] = D2(j, k);
  switch (bc_) {
    case BoundaryCondition::stress_both_walls:
      kind_[0] = kind_[n] = NodeKind::fixed;
      break;
    case BoundaryCondition::stress_top: {
      // Σ_k D_0k σ_k = 0 with σ_n = σ₀
      kind_[0] = NodeKind::dependent;
      kind_[n] = NodeKind::fixed;
      RawRow r;
      for (int k = 1; k < n; ++k) r.c[k] = -D(0, k) / D(0, 0);
      r.drive = -D(0, n) / D(0, 0);
      dependent_[0] = direct(r);
      break;
    }
    case BoundaryCondition::massive_plate: {
      // D_00 σ0 + D_0n σn = −Σ D_0k σk;  D_n0 σ0 + (D_nn + 1/M) σn = σ₀/M − Σ D_nk σk
      const double M = plate_mass_;
      Eigen::Matrix2d A;
      A << D(0, 0), D(0, n), D(n, 0), D(n, n) + 1.0 / M;
      const Eigen::Matrix2d Ai = A.inverse();
      kind_[0] = kind_[n] = NodeKind::dependent;
      RawRow r0, rn;
      for (int k = 1; k < n; ++k) {
        r0.c[k] = -Ai(0, 0) * D(0, k) - Ai(0, 1) * D(n, k);
        rn.c[k] = -Ai(1, 0) * D(0, k) - Ai(1, 1) * D(n, k);
      }
      r0.drive = Ai(0, 1) / M;
      rn.drive = Ai(1, 1) / M;
      dependent_[0] = direct(r0);
      dependent_[n] = direct(rn);
      plate_raw_.c[n] = -1.0 / M;
      plate_raw_.drive = 1.0 / M;
      break;
    }
    case BoundaryCondition::periodic_rate: break;
  }
}

}  // namespace

std::shared_ptr<const Discretisation> make_discretisation(Scheme scheme, BoundaryCondition bc,
                                                          double length, int intervals,
                                                          double plate_mass) {
  base::require_positive("L", length);
  const int minimum = Assembled::min_intervals(scheme, bc);
  if (intervals < minimum) {
    const bool periodic = bc == BoundaryCondition::periodic_rate;
    throw std::invalid_argument(
        "grid of " + std::to_string(periodic ? intervals : intervals + 1) + " points (" +
        std::to_string(intervals) + " intervals) is too coarse for scheme " +
        std::string(to_string(scheme)) + " with the " + std::string(model::to_string(bc)) +
        " boundary condition (need >= " + std::to_string(periodic ? minimum : minimum + 1) +
        " points)");
  }
  if (scheme == Scheme::spectral && bc != BoundaryCondition::periodic_rate &&
      intervals > Discretisation::dense_stencil_limit) {
    throw std::invalid_argument("grid of " + std::to_string(intervals) +
                                " intervals is too fine for the dense Chebyshev spectral scheme (max " +
                                std::to_string(Discretisation::dense_stencil_limit) + ")");
  }
  if (bc == BoundaryCondition::massive_plate) base::require_positive("plate mass M", plate_mass);
  auto grid = std::make_shared<Assembled>(scheme, bc, length, intervals, plate_mass);
  grid->build();
  return grid;
}

}  // namespace rheochaos::pde
