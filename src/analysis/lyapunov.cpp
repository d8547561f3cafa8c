#include "rheochaos/analysis/lyapunov.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "rheochaos/base/statistics.hpp"
#include "rheochaos/base/validation.hpp"
#include "rheochaos/ode/cvode.hpp"
#include "tangent_problem.hpp"

namespace rheochaos::analysis {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

[[noreturn]] void bad(const std::string& message) { throw std::invalid_argument(message); }

// Re-orthonormalises the tangent block of y in place (V = QR, V ← Q with R_ii > 0) and adds
// log R_ii to growth.
void orthonormalise(std::vector<double>& y, int n, int k, std::vector<double>& growth) {
  Eigen::Map<Eigen::MatrixXd> v(y.data() + n, n, k);
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(v);
  const Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(n, k);
  const auto& r = qr.matrixQR();
  for (int i = 0; i < k; ++i) {
    const double rii = r(i, i);
    if (!(std::abs(rii) > 0.0) || !std::isfinite(rii)) {
      throw std::runtime_error("tangent vector " + std::to_string(i + 1) + " collapsed (R_ii = " +
                               base::format_value(rii) + "): use a shorter QR interval or fewer exponents");
    }
    v.col(i) = rii > 0 ? q.col(i) : Eigen::VectorXd(-q.col(i));
    growth[static_cast<std::size_t>(i)] = std::log(std::abs(rii));
  }
}

// Finite-time averages of nearly equal exponents may come out of the QR order: report sorted.
void sort_largest_first(std::vector<double>& lambda, std::vector<double>& err) {
  std::vector<std::size_t> order(lambda.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return lambda[a] > lambda[b]; });
  std::vector<double> l, e;
  for (std::size_t i : order) {
    l.push_back(lambda[i]);
    e.push_back(err[i]);
  }
  lambda = std::move(l);
  err = std::move(e);
}

class Run {
 public:
  Run(const DynamicalSystem& system, double t0, std::span<const double> u0, const LyapunovSettings& s)
      : s_(s), n_(system.size), k_(s.exponents), tangent_(system, s.exponents) {
    if (static_cast<int>(u0.size()) != n_) {
      bad("initial state has " + std::to_string(u0.size()) + " values, system '" + system.name + "' " +
          std::to_string(n_));
    }
    for (double x : u0) base::require_finite("initial state", x);
    y_.assign(static_cast<std::size_t>(tangent_.size()), 0.0);
    std::copy(u0.begin(), u0.end(), y_.begin());
    std::mt19937_64 random(s.seed);
    std::normal_distribution<double> normal;
    for (int i = n_; i < n_ * (k_ + 1); ++i) y_[static_cast<std::size_t>(i)] = normal(random);
    growth_.resize(static_cast<std::size_t>(k_));
    orthonormalise(y_, n_, k_, growth_);
    cvode_.emplace(tangent_.problem(), s.integrator, t0, y_);
    interpolated_.resize(y_.size());
    result_.system = system.name;
  }

  LyapunovResult run(const LyapunovObserver& observer, const std::atomic<bool>* stop, const StateSampler& sampler) {
    const double t0 = cvode_->t();
    // ---- transient: estimates over it choose τ ----
    double tau = s_.qr_interval > 0 ? s_.qr_interval : std::min(1.0, s_.max_qr_interval);
    std::vector<double> sums(static_cast<std::size_t>(k_), 0.0);
    double elapsed = 0.0;
    const double transient_end = t0 + s_.transient;
    while (cvode_->t() < transient_end && !stopped(stop)) {
      const double dt = std::min(tau, transient_end - cvode_->t());
      interval(cvode_->t() + dt >= transient_end - 1e-12 * tau ? transient_end : cvode_->t() + dt);
      elapsed += dt;
      for (int i = 0; i < k_; ++i) sums[i] += growth_[i];
      std::vector<double> estimate(sums.size());
      for (std::size_t i = 0; i < sums.size(); ++i) estimate[i] = sums[i] / elapsed;
      if (s_.qr_interval <= 0) tau = automatic_interval(estimate);
      if (observer) observer({cvode_->t(), true, 0.0, tau, estimate, std::vector<double>(sums.size(), nan)});
    }
    result_.t_transient = cvode_->t() - t0;
    result_.qr_interval = tau;

    // ---- averaging ----
    samples_.assign(static_cast<std::size_t>(k_), {});
    std::fill(sums.begin(), sums.end(), 0.0);
    const double start = cvode_->t();
    const double trace_start = y_[static_cast<std::size_t>(tangent_.trace_index())];
    const long max_intervals = std::max(1L, static_cast<long>(std::ceil(s_.max_time / tau - 1e-9)));
    const std::size_t min_samples = static_cast<std::size_t>(s_.blocks) * static_cast<std::size_t>(s_.min_intervals_per_block);
    std::vector<double> errors(static_cast<std::size_t>(k_), nan);
    std::size_t next_check = min_samples;
    long done = 0;
    long sampled = 0;  // samples taken: at start + k·sample_interval, k = 1, 2, …
    while (done < max_intervals && !(result_.stopped = stopped(stop))) {
      const double tout = start + static_cast<double>(done + 1) * tau;
      if (sampler && s_.sample_interval > 0) {
        sample_ = [&](double t_reached) {
          for (double ts = start + static_cast<double>(sampled + 1) * s_.sample_interval;
               ts <= t_reached + 1e-9 * s_.sample_interval; ts = start + static_cast<double>(sampled + 1) * s_.sample_interval) {
            cvode_->interpolate(std::min(ts, t_reached), interpolated_);
            sampler(ts, std::span<const double>(interpolated_.data(), static_cast<std::size_t>(n_)));
            ++sampled;
          }
        };
      }
      interval(tout);
      ++done;
      for (int i = 0; i < k_; ++i) {
        sums[i] += growth_[i];
        samples_[i].push_back(growth_[i] / tau);
      }
      const double averaged = static_cast<double>(done) * tau;
      if (static_cast<std::size_t>(done) >= next_check && averaged >= s_.min_time) {
        errors = error_estimates();
        if (met(sums, averaged, errors)) {
          result_.converged = true;
        }
        // Re-test after ~5 % more samples: the check is O(samples).
        next_check = static_cast<std::size_t>(done) + std::max<std::size_t>(1, static_cast<std::size_t>(done) / 20);
      }
      if (observer) {
        std::vector<double> estimate(sums.size());
        for (std::size_t i = 0; i < sums.size(); ++i) estimate[i] = sums[i] / averaged;
        observer({cvode_->t(), false, averaged, tau, estimate, errors});
      }
      if (result_.converged) break;
    }
    return finish(trace_start, done, tau);
  }

 private:
  const LyapunovSettings& s_;
  int n_, k_;
  detail::TangentProblem tangent_;
  std::vector<double> y_, growth_;
  std::optional<ode::Cvode> cvode_;
  std::vector<std::vector<double>> samples_;
  LyapunovResult result_;
  std::string error_why_;
  std::function<void(double)> sample_;  // after each step of the averaging phase, if sampling
  std::vector<double> interpolated_;  // why the last error estimate failed (GCC 12 warns on optional<string> here)

  static bool stopped(const std::atomic<bool>* stop) { return stop != nullptr && stop->load(); }

  // Steps to exactly tout (a stop time there: no step past it), calling sample_ after each step.
  // Samples are interpolated within the steps, so they do not change the trajectory.
  void advance(double tout) {
    try {
      for (long steps = 0; tout - cvode_->t() > 1e-12 * std::max(1.0, std::abs(tout)); ++steps) {
        if (steps == s_.integrator.max_steps) {
          throw std::runtime_error("Lyapunov run of '" + result_.system + "': " + std::to_string(steps) +
                                   " steps from t = " + base::format_value(cvode_->t()) + " did not reach t = " +
                                   base::format_value(tout) + " (raise the step limit or loosen the tolerances)");
        }
        cvode_->step(tout);
        if (sample_) sample_(cvode_->t());
      }
    } catch (const ode::SolverError& e) {
      throw std::runtime_error("Lyapunov run of '" + result_.system + "': integration failed at t = " +
                               base::format_value(e.failure_time()) + ": " + e.what());
    }
  }

  // Integrates to tout, re-orthonormalises (growth_ ← log R_ii) and restarts there.
  void interval(double tout) {
    advance(tout);
    y_ = cvode_->state();
    orthonormalise(y_, n_, k_, growth_);
    cvode_->restart(cvode_->t(), y_);
  }

  [[nodiscard]] double automatic_interval(const std::vector<double>& estimate) const {
    const double first = estimate.front(), last = estimate.back();
    const double range = std::max({std::abs(first), std::abs(last), first - last});
    if (!(range > 0)) return s_.max_qr_interval;
    return std::clamp(std::log(s_.max_growth) / range, s_.min_qr_interval, s_.max_qr_interval);
  }

  [[nodiscard]] std::vector<double> error_estimates() {
    std::vector<double> errors(static_cast<std::size_t>(k_));
    for (int i = 0; i < k_; ++i) {
      const auto b = base::block_average(samples_[i], static_cast<std::size_t>(s_.blocks));
      errors[i] = b.error;
      if (b.why) error_why_ = *b.why;
    }
    return errors;
  }

  [[nodiscard]] bool met(const std::vector<double>& sums, double averaged, const std::vector<double>& errors) const {
    if (s_.relative_tolerance <= 0 && s_.absolute_tolerance <= 0) return false;
    for (std::size_t i = 0; i < sums.size(); ++i) {
      const double target = std::max(s_.relative_tolerance * std::abs(sums[i] / averaged), s_.absolute_tolerance);
      if (!(errors[i] <= target)) return false;
    }
    return true;
  }

  LyapunovResult finish(double trace_start, long done, double tau) {
    LyapunovResult& r = result_;
    r.t_end = cvode_->t();
    r.t_average = static_cast<double>(done) * tau;
    r.intervals = done;
    r.blocks = s_.blocks;
    r.lambda.assign(static_cast<std::size_t>(k_), nan);
    r.lambda_err.assign(static_cast<std::size_t>(k_), nan);
    error_why_.clear();
    if (done > 0) {
      for (int i = 0; i < k_; ++i) {
        double sum = 0.0;
        for (double x : samples_[i]) sum += x;
        r.lambda[i] = sum / static_cast<double>(done);
      }
      r.lambda_err = error_estimates();
      sort_largest_first(r.lambda, r.lambda_err);
      if (!error_why_.empty()) r.lambda_err_why = error_why_;
      r.trace_average = (y_[static_cast<std::size_t>(tangent_.trace_index())] - trace_start) / r.t_average;
      r.kaplan_yorke = kaplan_yorke_dimension(r.lambda, n_);
      if (!r.kaplan_yorke) {
        r.kaplan_yorke_why = "the " + std::to_string(k_) + " exponents sum to >= 0: more are needed";
      }
    } else {
      r.lambda_err_why = "no averaging interval completed";
      r.trace_average = nan;
      r.kaplan_yorke_why = "no averaging interval completed";
    }
    r.final_state.assign(y_.begin(), y_.begin() + n_);
    r.statistics = cvode_->statistics();
    return r;
  }
};

}  // namespace

ode::IntegratorSettings LyapunovSettings::default_integrator() {
  ode::IntegratorSettings s;
  s.rtol = 1e-8;
  s.atol = 1e-10;
  s.max_steps = 1'000'000;
  return s;
}

void LyapunovSettings::validate(int size, const std::string& system_name) const {
  if (exponents < 1 || exponents > size) {
    bad("exponents = " + std::to_string(exponents) + " must be between 1 and the size of system '" + system_name +
        "', " + std::to_string(size));
  }
  base::require_non_negative("transient", transient);
  base::require_positive("max time", max_time);
  base::require_non_negative("min time", min_time);
  base::require_non_negative("relative tolerance", relative_tolerance);
  base::require_non_negative("absolute tolerance", absolute_tolerance);
  if (blocks < 2) bad("blocks = " + std::to_string(blocks) + " must be >= 2");
  if (min_intervals_per_block < 1) {
    bad("min intervals per block = " + std::to_string(min_intervals_per_block) + " must be >= 1");
  }
  base::require_non_negative("qr interval", qr_interval);
  base::require_non_negative("sample interval", sample_interval);
  base::require_positive("max qr interval", max_qr_interval);
  base::require_positive("min qr interval", min_qr_interval);
  if (min_qr_interval > max_qr_interval) {
    bad("min qr interval = " + base::format_value(min_qr_interval) + " exceeds max qr interval = " +
        base::format_value(max_qr_interval));
  }
  base::require_finite("max growth", max_growth);
  if (!(max_growth > 1)) bad("max growth = " + base::format_value(max_growth) + " must be > 1");
  if (qr_interval == 0 && transient == 0) {
    bad("qr interval = 0 (automatic) is chosen during the transient: give a transient > 0 or a qr interval");
  }
  integrator.validate(size * (exponents + 1) + 1);
}

std::optional<double> kaplan_yorke_dimension(std::span<const double> lambda, int size) {
  double partial = 0.0;
  for (std::size_t j = 0; j < lambda.size(); ++j) {
    if (partial + lambda[j] < 0) return static_cast<double>(j) + partial / std::abs(lambda[j]);
    partial += lambda[j];
  }
  if (static_cast<int>(lambda.size()) >= size) return static_cast<double>(size);
  return std::nullopt;
}

LyapunovResult lyapunov_spectrum(const DynamicalSystem& system, double t0, std::span<const double> u0,
                                 const LyapunovSettings& settings, const LyapunovObserver& observer,
                                 const std::atomic<bool>* stop, const StateSampler& sampler) {
  system.validate();
  settings.validate(system.size, system.name);
  base::require_finite("start time", t0);
  Run run(system, t0, u0, settings);
  return run.run(observer, stop, sampler);
}

LyapunovSettings model_settings(const pde::Run& run, const pde::SemiDiscreteSystem& system,
                                const LyapunovSettings& settings) {
  LyapunovSettings s = settings;
  s.integrator.rtol = run.solver.rtol;
  s.integrator.atol = run.solver.atol;
  s.integrator.max_step = run.solver.max_step;
  s.integrator.max_order = run.solver.max_order;
  s.integrator.initial_step = run.solver.initial_step;
  // (kernels stay optimised: the tangent's block-diagonal band solver exists only there)
  s.integrator.stop_times = system.drive().breakpoints(run.output.t_start, std::numeric_limits<double>::infinity());
  return s;
}

LyapunovResult lyapunov_spectrum(const pde::Run& run, const LyapunovSettings& settings,
                                 const LyapunovObserver& observer, const std::atomic<bool>* stop,
                                 const StateSampler& sampler) {
  const pde::SemiDiscreteSystem system = pde::make_system(run);
  const std::vector<double> u0 = pde::initial_state(run, system);
  return lyapunov_spectrum(model_dynamics(system), run.output.t_start, u0, model_settings(run, system, settings), observer,
                           stop, sampler);
}

}  // namespace rheochaos::analysis
