#include "rheochaos/ode/cvode.hpp"

#include <cvode/cvode.h>

#include <cstdlib>

#include "integrator_core.hpp"
#include "linear_system.hpp"
#include "sundials_api.hpp"

namespace rheochaos::ode {

using detail::data;

std::string detail::CvodeApi::flag_name(int flag) {
  char* name = CVodeGetReturnFlagName(flag);  // malloc'ed by SUNDIALS
  std::string result = name != nullptr ? name : std::to_string(flag);
  std::free(name);
  return result;
}

namespace {

void free_cvode(void* memory) { CVodeFree(&memory); }
using CvodeMemory = detail::Handle<void*, free_cvode>;

const OdeProblem& validated(const OdeProblem& p) {
  p.validate();
  return p;
}

}  // namespace

class Cvode::Impl final : public detail::IntegratorCore {
 public:
  Impl(OdeProblem problem, IntegratorSettings s, double t0, ConstVector y0)
      : IntegratorCore("CVODE", validated(problem).size, std::move(s), t0, y0),
        problem_(std::move(problem)) {
    memory_ = CvodeMemory(detail::check_created(CVodeCreate(CV_BDF, context_), "CVodeCreate"));
    void* m = memory_.get();
    RHEOCHAOS_SUNDIALS(CVodeInit)(m, rhs, t0, y_.get());
    detail::configure<detail::CvodeApi>(m, settings(), absolute_tolerances(), this, &guard_);
    std::visit([&](const auto& jacobian) { set_up_linear_solver(jacobian); }, problem_.jacobian);
    if (problem_.roots.count > 0) {
      RHEOCHAOS_SUNDIALS(CVodeRootInit)(m, problem_.roots.count, roots);
      detail::set_root_directions<detail::CvodeApi>(m, problem_.roots.directions);
      set_root_count(problem_.roots.count);
    }
    work_ = new_vector();
  }

  void interpolate(double t, MutableVector out, int k) const {
    if (static_cast<int>(out.size()) != n_) throw std::invalid_argument("interpolate: output size differs from the system's");
    RHEOCHAOS_SUNDIALS(CVodeGetDky)(memory_.get(), t, k, work_.get());
    std::copy(data(work_.get()), data(work_.get()) + n_, out.begin());
  }

 private:
  OdeProblem problem_;
  CvodeMemory memory_;
  detail::VectorHandle work_;

  void set_up_linear_solver(const OdeProblem::DenseJacobian& j) {
    make_linear_system(detail::LinearSystemSpec::dense());
    detail::attach<detail::CvodeApi>(memory_.get(), *linear_);
    if (j.jacobian) RHEOCHAOS_SUNDIALS(CVodeSetJacFn)(memory_.get(), jacobian);
  }
  void set_up_linear_solver(const OdeProblem::BandJacobian& j) {
    make_linear_system(detail::LinearSystemSpec::band(j.lower, j.upper, j.position, j.block_size));
    detail::attach<detail::CvodeApi>(memory_.get(), *linear_);
    if (j.jacobian) RHEOCHAOS_SUNDIALS(CVodeSetJacFn)(memory_.get(), jacobian);
  }
  void set_up_linear_solver(const OdeProblem::MatrixFreeJacobian& j) {
    const bool preconditioned = static_cast<bool>(j.preconditioner.solve);
    make_linear_system(detail::LinearSystemSpec::gmres(preconditioned, j.krylov));
    detail::attach<detail::CvodeApi>(memory_.get(), *linear_);
    if (j.times_vector) {
      RHEOCHAOS_SUNDIALS(CVodeSetJacTimes)(memory_.get(), j.times_setup ? jacobian_times_setup : nullptr,
                                           jacobian_times_vector);
    }
    if (preconditioned) {
      RHEOCHAOS_SUNDIALS(CVodeSetPreconditioner)(memory_.get(), j.preconditioner.setup ? preconditioner_setup : nullptr,
                                                 preconditioner_solve);
    }
  }
  [[nodiscard]] const OdeProblem::MatrixFreeJacobian& matrix_free() const {
    return std::get<OdeProblem::MatrixFreeJacobian>(problem_.jacobian);
  }
  [[nodiscard]] const OdeProblem::Jacobian& jacobian_function() const {
    if (const auto* d = std::get_if<OdeProblem::DenseJacobian>(&problem_.jacobian)) return d->jacobian;
    return std::get<OdeProblem::BandJacobian>(problem_.jacobian).jacobian;
  }

  // ---- hooks ----
  detail::SolveOutcome solve(double tout, bool one_step) override {
    double t_reached = t();
    const int flag = CVode(memory_.get(), tout, y_.get(), &t_reached, one_step ? CV_ONE_STEP : CV_NORMAL);
    using Kind = detail::SolveOutcome::Kind;
    const Kind kind = flag < 0                  ? Kind::failure
                      : flag == CV_ROOT_RETURN  ? Kind::root
                      : flag == CV_TSTOP_RETURN ? Kind::stop_time
                                                : Kind::reached;
    return {kind, flag, t_reached};
  }
  void reinitialise(double t) override { RHEOCHAOS_SUNDIALS(CVodeReInit)(memory_.get(), t, y_.get()); }
  void set_stop_time(double t) override { detail::CvodeApi::set_stop_time(memory_.get(), t); }
  [[nodiscard]] Statistics solver_statistics() const override {
    return detail::statistics<detail::CvodeApi>(memory_.get());
  }
  bool current_solution(double& t, N_Vector out) const override {
    return detail::current_solution<detail::CvodeApi>(memory_.get(), t, out);
  }
  void read_root_info(int* found) const override { detail::CvodeApi::get_root_info(memory_.get(), found); }
  [[nodiscard]] std::string flag_name(int flag) const override { return detail::CvodeApi::flag_name(flag); }

  // ---- callbacks: the C signatures CVODE calls, each through the guard ----
  static Impl& self(void* user) { return *static_cast<Impl*>(user); }

  static int rhs(double t, N_Vector y, N_Vector ydot, void* user) {
    Impl& s = self(user);
    return s.guard_([&] {
      if (s.check_finite() && !detail::all_finite(data(y), s.n_)) return 1;
      s.problem_.rhs(t, detail::const_view(y, s.n_), detail::view(ydot, s.n_));
      return s.check_finite() && !detail::all_finite(data(ydot), s.n_) ? 1 : 0;
    });
  }
  static int jacobian(double t, N_Vector y, N_Vector fy, SUNMatrix J, void* user, N_Vector, N_Vector, N_Vector) {
    Impl& s = self(user);
    return s.guard_([&] {
      if (s.check_finite() && !detail::all_finite(data(y), s.n_)) return 1;
      s.jacobian_function()(t, detail::const_view(y, s.n_), detail::const_view(fy, s.n_), s.linear_->view(J));
      return s.check_finite() && !s.linear_->all_finite(J) ? 1 : 0;
    });
  }
  static int jacobian_times_vector(N_Vector v, N_Vector Jv, double t, N_Vector y, N_Vector fy, void* user, N_Vector) {
    Impl& s = self(user);
    return s.guard_([&] {
      s.matrix_free().times_vector(t, detail::const_view(y, s.n_), detail::const_view(fy, s.n_),
                                   detail::const_view(v, s.n_), detail::view(Jv, s.n_));
      return s.check_finite() && !detail::all_finite(data(Jv), s.n_) ? 1 : 0;
    });
  }
  static int jacobian_times_setup(double t, N_Vector y, N_Vector fy, void* user) {
    Impl& s = self(user);
    return s.guard_([&] {
      s.matrix_free().times_setup(t, detail::const_view(y, s.n_), detail::const_view(fy, s.n_));
      return 0;
    });
  }
  static int preconditioner_setup(double t, N_Vector y, N_Vector fy, sunbooleantype jacobian_ok,
                                  sunbooleantype* jacobian_current, double gamma, void* user) {
    Impl& s = self(user);
    return s.guard_([&] {
      if (s.check_finite() && !detail::all_finite(data(y), s.n_)) return 1;
      const bool recomputed = s.matrix_free().preconditioner.setup(
          t, detail::const_view(y, s.n_), detail::const_view(fy, s.n_), jacobian_ok != 0, gamma);
      *jacobian_current = recomputed ? SUNTRUE : SUNFALSE;
      return 0;
    });
  }
  static int preconditioner_solve(double t, N_Vector y, N_Vector fy, N_Vector r, N_Vector z, double gamma,
                                  double delta, int, void* user) {
    Impl& s = self(user);
    return s.guard_([&] {
      s.matrix_free().preconditioner.solve(t, detail::const_view(y, s.n_), detail::const_view(fy, s.n_),
                                           detail::const_view(r, s.n_), detail::view(z, s.n_), gamma, delta);
      return s.check_finite() && !detail::all_finite(data(z), s.n_) ? 1 : 0;
    });
  }
  static int roots(double t, N_Vector y, double* g, void* user) {
    Impl& s = self(user);
    return s.guard_([&] {
      s.problem_.roots.function(t, detail::const_view(y, s.n_),
                                MutableVector(g, static_cast<std::size_t>(s.problem_.roots.count)));
      return 0;
    });
  }
};

Cvode::Cvode(OdeProblem problem, IntegratorSettings settings, double t0, ConstVector y0)
    : impl_(std::make_unique<Impl>(std::move(problem), std::move(settings), t0, y0)) {}
Cvode::~Cvode() = default;
Cvode::Cvode(Cvode&&) noexcept = default;
Cvode& Cvode::operator=(Cvode&&) noexcept = default;

AdvanceResult Cvode::advance(double tout) { return impl_->advance(tout); }
AdvanceResult Cvode::step(double t_limit) { return impl_->step(t_limit); }
void Cvode::restart(double t, ConstVector y) { impl_->restart_from(t, y); }
int Cvode::size() const { return impl_->size(); }
double Cvode::t() const { return impl_->t(); }
const std::vector<double>& Cvode::state() const { return impl_->state(); }
void Cvode::interpolate(double t, MutableVector out, int derivative) const { impl_->interpolate(t, out, derivative); }
const std::vector<int>& Cvode::roots_found() const { return impl_->roots_found(); }
Statistics Cvode::statistics() const { return impl_->statistics(); }

}  // namespace rheochaos::ode
