#include "ode_adapter.hpp"

#include <algorithm>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "rheochaos/base/validation.hpp"
#include "rheochaos/ode/band_lu.hpp"
#include "rheochaos/ode/cvode.hpp"
#include "rheochaos/ode/ida.hpp"

namespace rheochaos::pde {
namespace {

// What the problem's callbacks share: the system and its work buffers. Held on the heap by the
// solver so that the callbacks' pointer to it survives moves.
struct SystemContext {
  const SemiDiscreteSystem* system = nullptr;
  std::vector<double> values;  // Jacobian values in pattern order
  std::vector<double> sigma;   // nodal stresses, for the root functions
  std::vector<int> root_nodes;

  void fill(ode::MatrixView J) const {
    const auto& pattern = system->jacobian_pattern();
    for (std::size_t k = 0; k < pattern.size(); ++k) J(pattern[k].first, pattern[k].second) += values[k];
  }
  void roots(double t, ode::ConstVector u, ode::MutableVector g) {
    system->stresses(t, u.data(), sigma.data());
    for (std::size_t i = 0; i < root_nodes.size(); ++i) g[i] = sigma[root_nodes[i]];
  }

  // ---- band: storage order (periodic grids: reverse Cuthill–McKee) ----
  ode::BandOrdering band;

  // ---- gmres: the banded fd2 Jacobian of the same nodes as preconditioner ----
  std::optional<SemiDiscreteSystem> fd2;       // when the system itself is not fd2
  const SemiDiscreteSystem* preconditioner_system = nullptr;
  std::optional<ode::BandLu> preconditioner;
  std::vector<double> preconditioner_values;   // its Jacobian values at the last evaluation
  std::vector<double> udot;                    // IDA: ẏ for the preconditioner's Jacobian
  SemiDiscreteSystem::Linearisation linearisation;  // CVODE: what the J·v at one (t, u) share

  // J·v at (t, u), re-linearising only when (t, u) changed since the last product.
  void times_vector(double t, ode::ConstVector u, ode::ConstVector v, ode::MutableVector Jv) {
    const bool same = linearisation.t == t && linearisation.u.size() == u.size() &&
                      std::equal(u.begin(), u.end(), linearisation.u.begin());
    if (!same) system->linearise(t, u.data(), linearisation);
    system->linearised_product(linearisation, v.data(), Jv.data());
  }

  // P = I − γ J_fd2 (CVODE) from saved Jacobian values.
  bool factor_newton_matrix(double gamma) {
    const auto& pattern = preconditioner_system->jacobian_pattern();
    preconditioner->set_zero();
    ode::MatrixView P = preconditioner->matrix();
    for (int k = 0; k < preconditioner->size(); ++k) P(k, k) = 1.0;
    for (std::size_t k = 0; k < pattern.size(); ++k)
      P(pattern[k].first, pattern[k].second) -= gamma * preconditioner_values[k];
    return preconditioner->factor();
  }
  // P = ∂F/∂u + cj ∂F/∂u̇ of the fd2 system (IDA).
  bool factor_residual_matrix(double t, double cj, ode::ConstVector u, ode::ConstVector up) {
    const auto& pattern = preconditioner_system->jacobian_pattern();
    preconditioner_system->residual_jacobian_values(t, u.data(), up.data(), cj, preconditioner_values.data());
    preconditioner->set_zero();
    ode::MatrixView P = preconditioner->matrix();
    for (std::size_t k = 0; k < pattern.size(); ++k) P(pattern[k].first, pattern[k].second) += preconditioner_values[k];
    return preconditioner->factor();
  }
};

LinearSolverKind resolved(LinearSolverKind kind, Scheme scheme) {
  if (kind != LinearSolverKind::automatic) return kind;
  return scheme == Scheme::spectral ? LinearSolverKind::dense : LinearSolverKind::band;
}

[[noreturn]] void bad(const std::string& message) { throw std::invalid_argument(message); }

// Bandwidths of a pattern, natural or reordered (optimised kernels only).
ode::BandOrdering band_ordering(const SemiDiscreteSystem& system, ode::Kernels kernels) {
  if (kernels == ode::Kernels::optimised) return ode::reduce_bandwidth(system.size(), system.jacobian_pattern());
  return {{}, system.lower_bandwidth(), system.upper_bandwidth()};
}

// The fd2 system on the same nodes and with the same unknowns, if the scheme's grid has one.
std::optional<SemiDiscreteSystem> fd2_counterpart(const SemiDiscreteSystem& system) {
  const Discretisation& g = system.discretisation();
  if (g.scheme() == Scheme::spectral && !g.periodic()) return std::nullopt;  // Chebyshev nodes
  auto grid = make_discretisation(Scheme::fd2, g.boundary_condition(), g.length(), g.intervals(), g.plate_mass());
  SemiDiscreteSystem fd2(system.flow_curve(), system.Gamma(), system.relaxation_rate(), grid, system.drive());
  if (fd2.size() != system.size()) return std::nullopt;
  for (int j = 0; j < g.node_count(); ++j)
    if (fd2.s_index(j) != system.s_index(j) || fd2.w_index(j) != system.w_index(j)) return std::nullopt;
  return fd2;
}

ode::KrylovSettings krylov_settings(const SolverSettings& s) {
  ode::KrylovSettings k;
  k.max_dimension = s.krylov_dimension;
  k.linear_tolerance_factor = s.krylov_tolerance_factor;
  return k;
}

ode::IntegratorSettings integrator_settings(const SemiDiscreteSystem& system, const SolverSettings& s,
                                            double t0) {
  ode::IntegratorSettings out;
  // Discontinuities of σ₀(t) or of its slope: stop and restart there.
  out.stop_times = system.drive().breakpoints(t0, std::numeric_limits<double>::infinity());
  out.rtol = s.rtol;
  out.atol = s.atol;
  out.max_order = s.max_order;
  out.max_steps = s.max_steps;
  out.max_step = s.max_step;
  out.initial_step = s.initial_step;
  out.kernels = s.kernels;
  return out;
}

// Roots: σ decreasing through 0 at each monitored node.
template <class Roots>
Roots stress_roots(SystemContext* c) {
  Roots roots;
  roots.count = static_cast<int>(c->root_nodes.size());
  roots.directions.assign(c->root_nodes.size(), ode::RootDirection::decreasing);
  return roots;
}

ode::OdeProblem explicit_problem(SystemContext* c, const SolverSettings& settings) {
  ode::OdeProblem p;
  p.size = c->system->size();
  p.rhs = [c](double t, ode::ConstVector u, ode::MutableVector udot) { c->system->rhs(t, u.data(), udot.data()); };
  const auto jacobian = [c](double t, ode::ConstVector u, ode::ConstVector, ode::MatrixView J) {
    c->system->jacobian_values(t, u.data(), c->values.data());
    c->fill(J);
  };
  switch (resolved(settings.linear_solver, c->system->discretisation().scheme())) {
    case LinearSolverKind::automatic:
    case LinearSolverKind::band:
      p.jacobian = ode::OdeProblem::BandJacobian{c->band.lower, c->band.upper, jacobian, c->band.position};
      break;
    case LinearSolverKind::dense: p.jacobian = ode::OdeProblem::DenseJacobian{jacobian}; break;
    case LinearSolverKind::gmres: {
      ode::OdeProblem::MatrixFreeJacobian mf;
      mf.krylov = krylov_settings(settings);
      mf.times_vector = [c](double t, ode::ConstVector u, ode::ConstVector, ode::ConstVector v, ode::MutableVector Jv) {
        c->times_vector(t, u, v, Jv);
      };
      mf.preconditioner.setup = [c](double t, ode::ConstVector u, ode::ConstVector, bool jacobian_ok, double gamma) {
        const bool fresh = !jacobian_ok;
        if (fresh) c->preconditioner_system->jacobian_values(t, u.data(), c->preconditioner_values.data());
        if (!c->factor_newton_matrix(gamma)) throw ode::RecoverableError("singular preconditioner");
        return fresh;
      };
      mf.preconditioner.solve = [c](double, ode::ConstVector, ode::ConstVector, ode::ConstVector r, ode::MutableVector z,
                                    double, double) {
        std::copy(r.begin(), r.end(), z.begin());
        c->preconditioner->solve(z);
      };
      p.jacobian = std::move(mf);
      break;
    }
  }
  if (!c->root_nodes.empty()) {
    p.roots = stress_roots<ode::OdeProblem::Roots>(c);
    p.roots.function = [c](double t, ode::ConstVector u, ode::MutableVector g) { c->roots(t, u, g); };
  }
  return p;
}

ode::DaeProblem residual_problem(SystemContext* c, const SolverSettings& settings) {
  ode::DaeProblem p;
  p.size = c->system->size();
  p.residual = [c](double t, ode::ConstVector u, ode::ConstVector udot, ode::MutableVector r) {
    c->system->residual(t, u.data(), udot.data(), r.data());
  };
  const auto jacobian = [c](double t, double cj, ode::ConstVector u, ode::ConstVector udot, ode::ConstVector,
                            ode::MatrixView J) {
    c->system->residual_jacobian_values(t, u.data(), udot.data(), cj, c->values.data());
    c->fill(J);
  };
  switch (resolved(settings.linear_solver, c->system->discretisation().scheme())) {
    case LinearSolverKind::automatic:
    case LinearSolverKind::band:
      p.jacobian = ode::DaeProblem::BandJacobian{c->band.lower, c->band.upper, jacobian, c->band.position};
      break;
    case LinearSolverKind::dense: p.jacobian = ode::DaeProblem::DenseJacobian{jacobian}; break;
    case LinearSolverKind::gmres: {
      ode::DaeProblem::MatrixFreeJacobian mf;
      mf.krylov = krylov_settings(settings);
      // J·v: IDA's difference quotients of F (the system has no analytic residual-Jacobian product).
      mf.preconditioner.setup = [c](double t, double cj, ode::ConstVector u, ode::ConstVector up, ode::ConstVector) {
        if (!c->factor_residual_matrix(t, cj, u, up)) throw ode::RecoverableError("singular preconditioner");
      };
      mf.preconditioner.solve = [c](double, double, ode::ConstVector, ode::ConstVector, ode::ConstVector,
                                    ode::ConstVector v, ode::MutableVector z, double) {
        std::copy(v.begin(), v.end(), z.begin());
        c->preconditioner->solve(z);
      };
      p.jacobian = std::move(mf);
      break;
    }
  }
  // The residual form equals the explicit one: u̇ = f(u) is consistent.
  p.consistent_derivative = [c](double t, ode::ConstVector u, ode::MutableVector udot) {
    c->system->rhs(t, u.data(), udot.data());
  };
  if (!c->root_nodes.empty()) {
    p.roots = stress_roots<ode::DaeProblem::Roots>(c);
    p.roots.function = [c](double t, ode::ConstVector u, ode::ConstVector, ode::MutableVector g) {
      c->roots(t, u, g);
    };
  }
  return p;
}

SolverStats to_solver_stats(const ode::Statistics& s) {
  SolverStats out;
  out.steps = s.steps;
  out.rhs_evals = s.rhs_evals;
  out.jac_evals = s.jacobian_evals;
  out.nonlinear_iterations = s.nonlinear_iterations;
  out.nonlinear_failures = s.nonlinear_failures;
  out.error_test_failures = s.error_test_failures;
  out.last_order = s.last_order;
  out.last_step = s.last_step;
  return out;
}

template <class Integrator>
class OdeSolver final : public detail::Solver {
 public:
  OdeSolver(std::unique_ptr<SystemContext> context, Integrator integrator)
      : context_(std::move(context)), integrator_(std::move(integrator)) {}

  detail::AdvanceStatus advance(double tout) override {
    ode::AdvanceResult result{};
    try {
      result = integrator_.advance(tout);
    } catch (const ode::SolverError& e) {
      throw IntegrationError(e.what(), e.last_good_time(), State{e.last_good_time(), e.last_good_state()});
    }
    root_node_ = -1;
    if (result != ode::AdvanceResult::root_found) return detail::AdvanceStatus::reached;
    const auto& found = integrator_.roots_found();
    for (std::size_t i = 0; i < found.size(); ++i) {
      if (found[i] != 0) {
        root_node_ = context_->root_nodes[i];
        break;
      }
    }
    return detail::AdvanceStatus::root_found;
  }
  [[nodiscard]] double t() const override { return integrator_.t(); }
  [[nodiscard]] const std::vector<double>& state() const override { return integrator_.state(); }
  [[nodiscard]] SolverStats stats() const override { return to_solver_stats(integrator_.statistics()); }
  [[nodiscard]] int root_node() const override { return root_node_; }

 private:
  std::unique_ptr<SystemContext> context_;  // before the integrator: outlives its callbacks
  Integrator integrator_;
  int root_node_ = -1;
};

}  // namespace

namespace detail {

void validate_linear_solver(const Run& run) {
  const SolverSettings& s = run.solver;
  const Scheme scheme = run.grid.scheme;
  const model::BoundaryCondition bc = run.problem.bc;
  const auto grid = run.grid.make_grid(bc, run.problem.plate_mass);
  long unknowns = grid->node_count() + (bc == model::BoundaryCondition::massive_plate ? 1 : 0);
  for (int j = 0; j < grid->node_count(); ++j) unknowns += grid->kind(j) == NodeKind::unknown;
  switch (resolved(s.linear_solver, scheme)) {
    case LinearSolverKind::band:
      if (scheme == Scheme::spectral) {
        bad("linear solver = band: the spectral scheme's Jacobian is dense, not banded; use dense or gmres");
      }
      break;
    case LinearSolverKind::dense: {
      if (!grid->has_stencils()) {
        bad("linear solver = " + std::string(to_string(s.linear_solver)) + ": the periodic spectral grid of " +
            std::to_string(grid->node_count()) + " points is too large for the dense Newton matrix (at most " +
            std::to_string(Discretisation::dense_stencil_limit) + " points); use gmres (FFT J*v, fd2 preconditioner)");
      }
      constexpr long max_dense = 5000;
      if (unknowns > max_dense) {
        const double megabytes = 8.0 * static_cast<double>(unknowns) * static_cast<double>(unknowns) / 1e6;
        bad("linear solver = dense with " + std::to_string(unknowns) + " unknowns needs a " +
            base::format_value(megabytes) + " MB Newton matrix and O(n^3) work per factorisation (at most " +
            std::to_string(max_dense) + " unknowns); use " +
            (scheme == Scheme::spectral ? "gmres or fewer points" : "band or gmres"));
      }
      break;
    }
    case LinearSolverKind::gmres:
      if (scheme == Scheme::spectral && bc != model::BoundaryCondition::periodic_rate) {
        bad("linear solver = gmres is preconditioned by the fd2 Jacobian of the same nodes, and the Chebyshev "
            "nodes of the spectral scheme (bc " + std::string(model::to_string(bc)) +
            ") have none: use dense");
      }
      break;
    case LinearSolverKind::automatic: break;
  }
}

std::unique_ptr<Solver> make_solver(const SemiDiscreteSystem& system, const SolverSettings& settings,
                                    double t0, const std::vector<double>& u0,
                                    const std::vector<int>& root_nodes) {
  auto context = std::make_unique<SystemContext>();
  context->system = &system;
  context->values.resize(system.jacobian_pattern().size());
  context->sigma.resize(system.discretisation().node_count());
  context->root_nodes = root_nodes;
  SystemContext* c = context.get();
  const LinearSolverKind kind = resolved(settings.linear_solver, system.discretisation().scheme());
  if (kind == LinearSolverKind::band) context->band = band_ordering(system, settings.kernels);
  if (kind == LinearSolverKind::gmres) {
    if (system.discretisation().scheme() == Scheme::fd2) {
      c->preconditioner_system = &system;
    } else {
      c->fd2 = fd2_counterpart(system);
      if (!c->fd2) {
        bad("linear solver = gmres: no fd2 Jacobian on the nodes of the " +
            std::string(to_string(system.discretisation().scheme())) + " scheme to precondition with; use dense");
      }
      c->preconditioner_system = &*c->fd2;
    }
    c->preconditioner.emplace(system.size(), ode::reduce_bandwidth(system.size(), c->preconditioner_system->jacobian_pattern()));
    c->preconditioner_values.resize(c->preconditioner_system->jacobian_pattern().size());
  }
  if (settings.integrator == IntegratorKind::ida) {
    ode::Ida ida(residual_problem(c, settings), integrator_settings(system, settings, t0), t0, u0);
    return std::make_unique<OdeSolver<ode::Ida>>(std::move(context), std::move(ida));
  }
  ode::Cvode cvode(explicit_problem(c, settings), integrator_settings(system, settings, t0), t0, u0);
  return std::make_unique<OdeSolver<ode::Cvode>>(std::move(context), std::move(cvode));
}

}  // namespace detail
}  // namespace rheochaos::pde
