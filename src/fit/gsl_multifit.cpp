#include "gsl_multifit.hpp"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_multifit_nlinear.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <mutex>
#include <stdexcept>

namespace rheochaos::fit::detail {
namespace {

// GSL's default handler aborts the process; every return code is checked instead. The handler
// is process-wide state of GSL, set once.
void disable_gsl_abort() {
  static std::once_flag once;
  std::call_once(once, [] { gsl_set_error_handler_off(); });
}

// Carries the problem through GSL's C callbacks; exceptions are parked, not thrown through C.
struct Callbacks {
  const UnconstrainedProblem* problem = nullptr;
  std::exception_ptr error;
  std::string not_finite;  // what was not finite, if anything

  static int f(const gsl_vector* x, void* self_ptr, gsl_vector* f) {
    auto* self = static_cast<Callbacks*>(self_ptr);
    try {
      self->problem->residual({x->data, x->size}, {f->data, f->size});
      for (std::size_t i = 0; i < f->size; ++i) {
        if (!std::isfinite(f->data[i])) {
          self->not_finite = "residual " + std::to_string(i) + " is not finite";
          return GSL_EBADFUNC;
        }
      }
      return GSL_SUCCESS;
    } catch (...) {
      self->error = std::current_exception();
      return GSL_EBADFUNC;
    }
  }

  static int df(const gsl_vector* x, void* self_ptr, gsl_matrix* jacobian) {
    auto* self = static_cast<Callbacks*>(self_ptr);
    try {
      // gsl_matrix is row-major with row stride tda.
      if (jacobian->tda != jacobian->size2) throw std::logic_error("GSL Jacobian with padded rows");
      self->problem->jacobian({x->data, x->size}, JacobianView(jacobian->data, jacobian->size1, jacobian->size2));
      for (std::size_t k = 0; k < jacobian->size1 * jacobian->size2; ++k) {
        if (!std::isfinite(jacobian->data[k])) {
          self->not_finite = "Jacobian entry (" + std::to_string(k / jacobian->size2) + ", " +
                             std::to_string(k % jacobian->size2) + ") is not finite";
          return GSL_EBADFUNC;
        }
      }
      return GSL_SUCCESS;
    } catch (...) {
      self->error = std::current_exception();
      return GSL_EBADFUNC;
    }
  }
};

// GSL's own gradient test, max_j |g_j| max(|x_j|, 1) ≤ tol · max(½|f|², 1) with g = Jᵀf.
bool gradient_small(gsl_multifit_nlinear_workspace* w, double tol) {
  const gsl_vector* x = gsl_multifit_nlinear_position(w);
  const gsl_vector* f = gsl_multifit_nlinear_residual(w);
  const gsl_matrix* jacobian = gsl_multifit_nlinear_jac(w);
  double half_chi2 = 0.0;
  gsl_blas_ddot(f, f, &half_chi2);
  half_chi2 *= 0.5;
  double worst = 0.0;
  for (std::size_t j = 0; j < x->size; ++j) {
    double g = 0.0;
    for (std::size_t i = 0; i < f->size; ++i) g += gsl_matrix_get(jacobian, i, j) * gsl_vector_get(f, i);
    worst = std::max(worst, std::fabs(g) * std::max(std::fabs(gsl_vector_get(x, j)), 1.0));
  }
  return worst <= tol * std::max(half_chi2, 1.0);
}

}  // namespace

struct GslMultifit::Workspace {
  gsl_multifit_nlinear_workspace* handle = nullptr;
  gsl_vector* x = nullptr;
  ~Workspace() {
    gsl_vector_free(x);
    gsl_multifit_nlinear_free(handle);
  }
};

GslMultifit::GslMultifit(std::size_t residuals, std::size_t parameters) : workspace_(std::make_unique<Workspace>()) {
  disable_gsl_abort();
  if (parameters == 0 || residuals < parameters) {
    throw std::invalid_argument("least squares needs at least as many residuals as parameters");
  }
  // Defaults: Levenberg–Marquardt trust region, Moré scaling of the parameters, QR solver.
  gsl_multifit_nlinear_parameters settings = gsl_multifit_nlinear_default_parameters();
  workspace_->handle = gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &settings, residuals, parameters);
  workspace_->x = gsl_vector_alloc(parameters);
  if (workspace_->handle == nullptr || workspace_->x == nullptr) {
    throw std::runtime_error("GSL could not allocate a least-squares workspace");
  }
}

GslMultifit::~GslMultifit() = default;

SolveOutcome GslMultifit::solve(const UnconstrainedProblem& problem, std::span<double> x,
                                const LeastSquaresSettings& settings) {
  Callbacks callbacks{&problem, nullptr, {}};
  gsl_multifit_nlinear_fdf fdf{};
  fdf.f = &Callbacks::f;
  fdf.df = &Callbacks::df;
  fdf.fvv = nullptr;
  fdf.n = problem.residuals;
  fdf.p = problem.parameters;
  fdf.params = &callbacks;
  std::copy(x.begin(), x.end(), workspace_->x->data);

  SolveOutcome outcome;
  const auto finish = [&](int status) {
    if (callbacks.error) std::rethrow_exception(callbacks.error);
    if (!callbacks.not_finite.empty()) {
      outcome.converged = false;
      outcome.why = callbacks.not_finite;
    } else if (status != GSL_SUCCESS && outcome.why.empty()) {
      outcome.why = gsl_strerror(status);
    }
    return outcome;
  };
  int status = gsl_multifit_nlinear_init(workspace_->x, &fdf, workspace_->handle);
  if (status != GSL_SUCCESS) return finish(status);
  int info = 0;
  // ftol is not used by multifit_nlinear's test; convergence is decided by xtol and gtol.
  status = gsl_multifit_nlinear_driver(settings.max_iterations, settings.xtol, settings.gtol, 0.0, nullptr, nullptr,
                                       &info, workspace_->handle);
  outcome.iterations = gsl_multifit_nlinear_niter(workspace_->handle);
  const gsl_vector* position = gsl_multifit_nlinear_position(workspace_->handle);
  std::copy(position->data, position->data + position->size, x.begin());
  if (status == GSL_SUCCESS) {
    outcome.converged = true;
    outcome.why = info == 1 ? "small step (xtol)" : "small gradient (gtol)";
  } else if ((status == GSL_ENOPROG || (status == GSL_EMAXITER && info == GSL_ENOPROG)) && !callbacks.error &&
             callbacks.not_finite.empty() && gradient_small(workspace_->handle, std::sqrt(settings.gtol))) {
    // At a minimum to round-off — e.g. a start that is already the solution of a linear
    // problem — no step reduces χ² (the driver then reports EMAXITER with info = ENOPROG);
    // accept the point when the gradient test nearly holds.
    outcome.converged = true;
    outcome.why = "no step reduces chi2 at a vanishing gradient";
  } else if (status == GSL_EMAXITER && info == GSL_ENOPROG) {
    outcome.why = "no step reduces chi2, but the gradient does not vanish";
  } else if (status == GSL_EMAXITER) {
    outcome.why = "iteration limit (" + std::to_string(settings.max_iterations) + ") reached";
  }
  return finish(status);
}

}  // namespace rheochaos::fit::detail
