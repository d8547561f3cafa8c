#include "rheochaos/pde/semi_discrete_system.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "rheochaos/base/validation.hpp"

namespace rheochaos::pde {

namespace {

// Per-call scratch of n doubles: on the stack up to inline_capacity, else on the heap. The
// const member functions keep no shared state, so any number of threads may call them on one
// system at once.
class Scratch {
 public:
  explicit Scratch(int n) {
    if (n > inline_capacity) heap_.resize(static_cast<std::size_t>(n));
  }
  double* data() { return heap_.empty() ? inline_.data() : heap_.data(); }

 private:
  static constexpr int inline_capacity = 1024;
  std::array<double, inline_capacity> inline_;  // deliberately uninitialised
  std::vector<double> heap_;
};

}  // namespace

SemiDiscreteSystem::SemiDiscreteSystem(model::FlowCurve fc, double Gamma,
                                       model::RelaxationRate relaxation,
                                       std::shared_ptr<const Discretisation> grid, double sigma0)
    : SemiDiscreteSystem(model::LocalDynamics(fc, Gamma, relaxation), std::move(grid),
                         base::Drive::constant(sigma0)) {}

SemiDiscreteSystem::SemiDiscreteSystem(model::FlowCurve fc, double Gamma,
                                       model::RelaxationRate relaxation,
                                       std::shared_ptr<const Discretisation> grid, base::Drive drive)
    : SemiDiscreteSystem(model::LocalDynamics(fc, Gamma, relaxation), std::move(grid), drive) {}

SemiDiscreteSystem::SemiDiscreteSystem(model::LocalDynamics dynamics,
                                       std::shared_ptr<const Discretisation> grid, base::Drive drive)
    : dynamics_(dynamics), grid_(std::move(grid)), drive_(drive) {
  base::require_non_negative("a", dynamics_.flow_curve().a);
  drive_.validate("sigma0");
  if (!grid_) throw std::invalid_argument("no discretisation given");
  const Discretisation& g = *grid_;
  const int nodes = g.node_count();
  s_index_.assign(nodes, -1);
  w_index_.assign(nodes, -1);
  int next = 0;
  for (int j = 0; j < nodes; ++j) {
    if (g.kind(j) == NodeKind::unknown) s_index_[j] = next++;
    w_index_[j] = next++;
  }
  if (g.boundary_condition() == model::BoundaryCondition::massive_plate) plate_index_ = next++;
  size_ = next;

  std::map<std::pair<int, int>, int> position;
  auto pos = [&](int row, int col) {
    auto [it, inserted] = position.try_emplace({row, col}, static_cast<int>(pattern_.size()));
    if (inserted) pattern_.emplace_back(row, col);
    return it->second;
  };
  plan_.resize(nodes);
  for (int j = 0; j < nodes; ++j) {
    RowPlan& p = plan_[j];
    p.kind = g.kind(j);
    const int wj = w_index_[j];
    switch (p.kind) {
      case NodeKind::unknown: {
        const int sj = s_index_[j];
        p.ss = pos(sj, sj);
        if (g.has_stencils())
          for (int k : g.laplacian(j).node) p.stencil_pos.push_back(pos(sj, s_index_[k]));
        p.sw = pos(sj, wj);
        p.ws = pos(wj, sj);
        p.ww = pos(wj, wj);
        break;
      }
      case NodeKind::dependent:
        for (int k : g.boundary_stress(j).node) p.stencil_pos.push_back(pos(wj, s_index_[k]));
        p.ww = pos(wj, wj);
        break;
      case NodeKind::fixed: p.ww = pos(wj, wj); break;
    }
  }
  if (plate_index_ >= 0) {
    for (int k : g.plate_acceleration().node) plate_pos_.push_back(pos(plate_index_, s_index_[k]));
    plate_diag_ = pos(plate_index_, plate_index_);
  }
  for (auto [r, c] : pattern_) {
    lower_ = std::max(lower_, r - c);
    upper_ = std::max(upper_, c - r);
  }
}

std::vector<std::string> SemiDiscreteSystem::unknown_names() const {
  std::vector<std::string> names(size_);
  for (int j = 0; j < grid_->node_count(); ++j) {
    if (s_index_[j] >= 0) names[s_index_[j]] = "s[" + std::to_string(j) + "]";
    names[w_index_[j]] = "w[" + std::to_string(j) + "]";
  }
  if (plate_index_ >= 0) names.back() = std::string(1, 'V');  // V is the last unknown
  return names;
}

void SemiDiscreteSystem::stresses(double t, const double* u, double* sigma) const {
  stresses_at(drive_.at(t), u, sigma);
}

void SemiDiscreteSystem::stresses_at(double sigma0, const double* u, double* sigma) const {
  const Discretisation& g = *grid_;
  const int nodes = g.node_count();
  for (int j = 0; j < nodes; ++j) {
    if (s_index_[j] >= 0) sigma[j] = model::odd_square(u[s_index_[j]]);
  }
  for (int j = 0; j < nodes; ++j) {
    if (s_index_[j] < 0) sigma[j] = g.boundary_stress(j).apply(sigma, sigma0);
  }
}

void SemiDiscreteSystem::rhs(double t, const double* u, double* udot) const {
  const Discretisation& g = *grid_;
  const int nodes = g.node_count();
  const double sigma0 = drive_.at(t);
  Scratch scratch(nodes);
  double* sigma = scratch.data();
  stresses_at(sigma0, u, sigma);
  const bool fast = g.has_fast_laplacian();
  Scratch lap_scratch(fast ? nodes : 0);
  double* lap = lap_scratch.data();
  if (fast) g.fast_laplacian(sigma, lap);
  for (int j = 0; j < nodes; ++j) {
    const double s = node_s(j, u, sigma);
    const double wdot = dynamics_.microstructure_rate(s, u[w_index_[j]]);
    udot[w_index_[j]] = wdot;
    if (s_index_[j] >= 0) {
      const double laplacian = fast ? lap[j] : g.laplacian(j).apply(sigma, sigma0);
      udot[s_index_[j]] = (laplacian + wdot) / dynamics_.mass(s);
    }
  }
  if (plate_index_ >= 0) udot[plate_index_] = g.plate_acceleration().apply(sigma, sigma0);
}

void SemiDiscreteSystem::residual(double t, const double* u, const double* udot, double* res) const {
  const Discretisation& g = *grid_;
  const int nodes = g.node_count();
  const double sigma0 = drive_.at(t);
  Scratch scratch(nodes);
  double* sigma = scratch.data();
  stresses_at(sigma0, u, sigma);
  const bool fast = g.has_fast_laplacian();
  Scratch lap_scratch(fast ? nodes : 0);
  double* lap = lap_scratch.data();
  if (fast) g.fast_laplacian(sigma, lap);
  for (int j = 0; j < nodes; ++j) {
    const int wj = w_index_[j];
    const double s = node_s(j, u, sigma);
    res[wj] = udot[wj] - dynamics_.microstructure_rate(s, u[wj]);
    if (s_index_[j] >= 0) {
      const int sj = s_index_[j];
      const double laplacian = fast ? lap[j] : g.laplacian(j).apply(sigma, sigma0);
      res[sj] = dynamics_.mass(s) * udot[sj] - udot[wj] - laplacian;
    }
  }
  if (plate_index_ >= 0) {
    res[plate_index_] = udot[plate_index_] - g.plate_acceleration().apply(sigma, sigma0);
  }
}

// Calls add(position, value) for every contribution to ∂f/∂u (explicit form) or to
// ∂F/∂u + cj ∂F/∂u̇ (residual form); a position may receive several contributions.
template <class Add>
void SemiDiscreteSystem::assemble(double t, const double* u, const double* udot, double cj,
                                  bool residual_form, Add&& add) const {
  const Discretisation& g = *grid_;
  const int nodes = g.node_count();
  const double sigma0 = drive_.at(t);
  Scratch sigma_scratch(nodes), slope_scratch(nodes);
  double* sigma = sigma_scratch.data();
  stresses_at(sigma0, u, sigma);
  double* two_abs_s = slope_scratch.data();  // dσ/ds = 2|s| at unknown nodes
  for (int j = 0; j < nodes; ++j) {
    two_abs_s[j] = s_index_[j] >= 0 ? 2.0 * std::fabs(u[s_index_[j]]) : 0.0;
  }
  const double sign = residual_form ? -1.0 : 1.0;  // F_w = ẇ − f_w, F_V = V̇ − f_V
  const double w_diagonal = residual_form ? cj : 0.0;
  for (int j = 0; j < nodes; ++j) {
    const RowPlan& p = plan_[j];
    const double w = u[w_index_[j]];
    switch (p.kind) {
      case NodeKind::unknown: {
        const model::LocalLinearisation l = dynamics_.linearise(u[s_index_[j]], w);
        const Stencil& lap = g.laplacian(j);
        if (!residual_form) {
          // ṡ = (Δσ + ẇ)/m(s)
          const double sdot = (lap.apply(sigma, sigma0) + l.wdot) / l.mass;
          for (std::size_t k = 0; k < lap.node.size(); ++k)
            add(p.stencil_pos[k], lap.weight[k] * two_abs_s[lap.node[k]] / l.mass);
          add(p.ss, (l.wdot_s - sdot * l.mass_slope) / l.mass);
          add(p.sw, l.wdot_w / l.mass);
        } else {
          // F_s = m(s) ṡ − ẇ − Δσ
          for (std::size_t k = 0; k < lap.node.size(); ++k)
            add(p.stencil_pos[k], -(lap.weight[k] * two_abs_s[lap.node[k]]));
          add(p.ss, l.mass_slope * udot[s_index_[j]] + cj * l.mass);
          add(p.sw, -cj);
        }
        add(p.ws, sign * l.wdot_s);
        add(p.ww, sign * l.wdot_w + w_diagonal);
        break;
      }
      case NodeKind::dependent: {
        // σ_j is a stencil of the unknown stresses: ∂ẇ_j/∂s_k = ∂ẇ_j/∂σ_j · weight · 2|s_k|.
        const double s = model::odd_sqrt(sigma[j]);
        const model::LocalLinearisation l = dynamics_.linearise(s, w);
        const double wdot_sigma = l.wdot_s * model::ds_dsigma(s);
        const Stencil& dep = g.boundary_stress(j);
        for (std::size_t k = 0; k < dep.node.size(); ++k)
          add(p.stencil_pos[k], sign * wdot_sigma * dep.weight[k] * two_abs_s[dep.node[k]]);
        add(p.ww, sign * l.wdot_w + w_diagonal);
        break;
      }
      case NodeKind::fixed: {
        const model::LocalLinearisation l = dynamics_.linearise(model::odd_sqrt(sigma[j]), w);
        add(p.ww, sign * l.wdot_w + w_diagonal);
        break;
      }
    }
  }
  if (plate_index_ >= 0) {
    const Stencil& acc = g.plate_acceleration();
    for (std::size_t k = 0; k < acc.node.size(); ++k)
      add(plate_pos_[k], sign * acc.weight[k] * two_abs_s[acc.node[k]]);
    if (residual_form) add(plate_diag_, cj);
  }
}

void SemiDiscreteSystem::require_assembled_jacobian() const {
  if (!has_assembled_jacobian()) {
    throw std::logic_error("no assembled Jacobian on the " + std::string(to_string(grid_->scheme())) + " grid of " +
                           std::to_string(grid_->node_count()) +
                           " nodes (no dense stencils): use J*v (jacobian_vector_product, linear solver gmres)");
  }
}

void SemiDiscreteSystem::jacobian_values(double t, const double* u, double* values) const {
  require_assembled_jacobian();
  std::fill(values, values + pattern_.size(), 0.0);
  assemble(t, u, nullptr, 0.0, false, [values](int pos, double v) { values[pos] += v; });
}

void SemiDiscreteSystem::residual_jacobian_values(double t, const double* u, const double* udot,
                                                  double cj, double* values) const {
  require_assembled_jacobian();
  std::fill(values, values + pattern_.size(), 0.0);
  assemble(t, u, udot, cj, true, [values](int pos, double v) { values[pos] += v; });
}

Eigen::MatrixXd SemiDiscreteSystem::jacobian(double t, const std::vector<double>& u) const {
  if (static_cast<int>(u.size()) != size_) throw std::invalid_argument("state has the wrong size");
  std::vector<double> values(pattern_.size());
  jacobian_values(t, u.data(), values.data());
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(size_, size_);
  for (std::size_t k = 0; k < pattern_.size(); ++k) J(pattern_[k].first, pattern_[k].second) += values[k];
  return J;
}

void SemiDiscreteSystem::jacobian_vector_product(double t, const double* u, const double* v,
                                                 double* Jv) const {
  Linearisation l;
  linearise(t, u, l);
  linearised_product(l, v, Jv);
}

void SemiDiscreteSystem::linearise(double t, const double* u, Linearisation& out) const {
  const Discretisation& g = *grid_;
  const auto nodes = static_cast<std::size_t>(g.node_count());
  const double sigma0 = drive_.at(t);
  out.t = t;
  out.u.assign(u, u + size_);
  for (auto* v : {&out.slope, &out.inverse_mass, &out.ss, &out.sw, &out.ws, &out.ww, &out.dependent}) v->assign(nodes, 0.0);
  Scratch sigma_scratch(static_cast<int>(nodes));
  double* sigma = sigma_scratch.data();
  stresses_at(sigma0, u, sigma);
  const bool fast = g.has_fast_laplacian();
  Scratch lap_scratch(fast ? static_cast<int>(nodes) : 0);
  double* lap = lap_scratch.data();
  if (fast) g.fast_laplacian(sigma, lap);
  for (std::size_t j = 0; j < nodes; ++j) {
    const int node = static_cast<int>(j);
    const double w = u[w_index_[j]];
    switch (plan_[j].kind) {
      case NodeKind::unknown: {
        const double s = u[s_index_[j]];
        const model::LocalLinearisation l = dynamics_.linearise(s, w);
        const double laplacian = fast ? lap[j] : g.laplacian(node).apply(sigma, sigma0);
        const double sdot = (laplacian + l.wdot) / l.mass;  // ṡ = (Δσ + ẇ)/m(s)
        out.slope[j] = 2.0 * std::fabs(s);
        out.inverse_mass[j] = 1.0 / l.mass;
        out.ss[j] = (l.wdot_s - sdot * l.mass_slope) / l.mass;
        out.sw[j] = l.wdot_w / l.mass;
        out.ws[j] = l.wdot_s;
        out.ww[j] = l.wdot_w;
        break;
      }
      case NodeKind::dependent: {
        const double s = model::odd_sqrt(sigma[j]);
        const model::LocalLinearisation l = dynamics_.linearise(s, w);
        out.dependent[j] = l.wdot_s * model::ds_dsigma(s);
        out.ww[j] = l.wdot_w;
        break;
      }
      case NodeKind::fixed: out.ww[j] = dynamics_.linearise(model::odd_sqrt(sigma[j]), w).wdot_w; break;
    }
  }
}

void SemiDiscreteSystem::linearised_product(const Linearisation& l, const double* v, double* Jv) const {
  const Discretisation& g = *grid_;
  const int nodes = g.node_count();
  if (static_cast<int>(l.slope.size()) != nodes) throw std::invalid_argument("linearisation of another system");
  // δσ_k = 2|s_k| δs_k at unknown nodes; ∂ᵧ²δσ and the dependent nodes' δσ are linear in them.
  Scratch dsigma_scratch(nodes);
  double* dsigma = dsigma_scratch.data();
  for (int j = 0; j < nodes; ++j) dsigma[j] = s_index_[j] >= 0 ? l.slope[j] * v[s_index_[j]] : 0.0;
  const bool fast = g.has_fast_laplacian();
  Scratch lap_scratch(fast ? nodes : 0);
  double* lap = lap_scratch.data();
  if (fast) g.fast_laplacian(dsigma, lap);
  for (int j = 0; j < nodes; ++j) {
    const int wj = w_index_[j];
    switch (plan_[j].kind) {
      case NodeKind::unknown: {
        const int sj = s_index_[j];
        const double laplacian = fast ? lap[j] : g.laplacian(j).apply(dsigma, 0.0);
        Jv[sj] = laplacian * l.inverse_mass[j] + l.ss[j] * v[sj] + l.sw[j] * v[wj];
        Jv[wj] = l.ws[j] * v[sj] + l.ww[j] * v[wj];
        break;
      }
      case NodeKind::dependent:
        Jv[wj] = l.dependent[j] * g.boundary_stress(j).apply(dsigma, 0.0) + l.ww[j] * v[wj];
        break;
      case NodeKind::fixed: Jv[wj] = l.ww[j] * v[wj]; break;
    }
  }
  if (plate_index_ >= 0) Jv[plate_index_] = g.plate_acceleration().apply(dsigma, 0.0);
}

std::vector<double> SemiDiscreteSystem::pack(const std::vector<double>& sigma,
                                             const std::vector<double>& w,
                                             double plate_velocity) const {
  const int nodes = grid_->node_count();
  if (static_cast<int>(sigma.size()) != nodes || static_cast<int>(w.size()) != nodes) {
    throw std::invalid_argument("profile has " + std::to_string(sigma.size()) + " stress and " +
                                std::to_string(w.size()) + " w values for a grid of " +
                                std::to_string(nodes) + " nodes");
  }
  std::vector<double> u(size_, 0.0);
  for (int j = 0; j < nodes; ++j) {
    base::require_finite("profile sigma", sigma[j]);
    base::require_finite("profile w", w[j]);
    if (s_index_[j] >= 0) u[s_index_[j]] = model::odd_sqrt(sigma[j]);
    u[w_index_[j]] = w[j];
  }
  if (plate_index_ >= 0) u[plate_index_] = plate_velocity;
  return u;
}

Fields SemiDiscreteSystem::fields(double t, const std::vector<double>& u) const {
  if (static_cast<int>(u.size()) != size_) throw std::invalid_argument("state has the wrong size");
  const int nodes = grid_->node_count();
  Fields f;
  f.sigma.resize(nodes);
  f.w.resize(nodes);
  f.gdot.resize(nodes);
  stresses(t, u.data(), f.sigma.data());
  for (int j = 0; j < nodes; ++j) {
    f.w[j] = u[w_index_[j]];
    f.gdot[j] = dynamics_.strain_rate(node_s(j, u.data(), f.sigma.data()), f.w[j]);
  }
  if (plate_index_ >= 0) f.plate_velocity = u[plate_index_];
  return f;
}

double SemiDiscreteSystem::integrated_strain_rate(double t, const std::vector<double>& u) const {
  const Fields f = fields(t, u);
  const auto& weights = grid_->quadrature_weights();
  double sum = 0.0;
  for (std::size_t j = 0; j < weights.size(); ++j) sum += weights[j] * f.gdot[j];
  return sum;
}

double SemiDiscreteSystem::integrated_strain_rate_derivative(double t,
                                                             const std::vector<double>& u) const {
  if (static_cast<int>(u.size()) != size_) throw std::invalid_argument("state has the wrong size");
  std::vector<double> udot(size_);
  rhs(t, u.data(), udot.data());
  const Discretisation& g = *grid_;
  const int nodes = g.node_count();
  const double sigma0_dot = drive_.derivative_at(t);
  std::vector<double> sigma(nodes), sigma_dot(nodes, 0.0);
  stresses(t, u.data(), sigma.data());
  for (int j = 0; j < nodes; ++j) {
    if (s_index_[j] >= 0) sigma_dot[j] = 2 * std::fabs(u[s_index_[j]]) * udot[s_index_[j]];
  }
  const auto& weights = g.quadrature_weights();
  double sum = 0.0;
  for (int j = 0; j < nodes; ++j) {
    // dγ̇/dt = m(s) ṡ − ẇ, with ṡ = σ̇ ds/dσ at fixed and dependent nodes.
    const double s = node_s(j, u.data(), sigma.data());
    double sdot;
    if (s_index_[j] >= 0) {
      sdot = udot[s_index_[j]];
    } else if (g.kind(j) == NodeKind::fixed) {
      sdot = sigma0_dot * model::ds_dsigma(s);
    } else {
      const Stencil& dep = g.boundary_stress(j);
      double sd = dep.drive * sigma0_dot;
      for (std::size_t k = 0; k < dep.node.size(); ++k) sd += dep.weight[k] * sigma_dot[dep.node[k]];
      sdot = sd * model::ds_dsigma(s);
    }
    sum += weights[j] * (dynamics_.mass(s) * sdot - udot[w_index_[j]]);
  }
  return sum;
}

}  // namespace rheochaos::pde
