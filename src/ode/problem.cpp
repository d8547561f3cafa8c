#include <stdexcept>
#include <string>
#include <variant>

#include "rheochaos/ode/dae_problem.hpp"
#include "rheochaos/ode/ode_problem.hpp"

namespace rheochaos::ode {
namespace {

[[noreturn]] void bad(const std::string& message) { throw std::invalid_argument(message); }

template <class Problem>
void validate_common(const Problem& p) {
  if (p.size < 1) bad("system size = " + std::to_string(p.size) + " must be >= 1");
  std::visit(
      [&](const auto& jacobian) {
        using J = std::decay_t<decltype(jacobian)>;
        if constexpr (std::is_same_v<J, typename Problem::BandJacobian>) {
          int n = p.size;
          if constexpr (requires { jacobian.block_size; }) {
            if (jacobian.block_size < 0 || jacobian.block_size > p.size) {
              bad("band Jacobian block size = " + std::to_string(jacobian.block_size) + " is outside 0.." +
                  std::to_string(p.size));
            }
            if (jacobian.block_size > 0) {
              n = jacobian.block_size;
              if (!jacobian.jacobian) bad("a block-diagonal band Jacobian needs the jacobian callback (no difference quotients)");
            }
          }
          if (jacobian.lower < 0 || jacobian.upper < 0 || jacobian.lower >= n || jacobian.upper >= n) {
            bad("band Jacobian widths lower = " + std::to_string(jacobian.lower) + ", upper = " +
                std::to_string(jacobian.upper) + " are outside 0.." + std::to_string(n - 1));
          }
          if (!jacobian.position.empty()) {
            if (static_cast<int>(jacobian.position.size()) != n) {
              bad("band ordering has " + std::to_string(jacobian.position.size()) + " positions for a band of size " +
                  std::to_string(n));
            }
            std::vector<char> used(static_cast<std::size_t>(n), 0);
            for (int k : jacobian.position) {
              if (k < 0 || k >= n || used[k]) bad("band ordering is not a permutation of 0.." + std::to_string(n - 1));
              used[k] = 1;
            }
            if (!jacobian.jacobian) bad("a reordered band Jacobian needs the jacobian callback (no difference quotients)");
          }
        } else if constexpr (std::is_same_v<J, typename Problem::MatrixFreeJacobian>) {
          jacobian.krylov.validate();
          if (jacobian.preconditioner.setup && !jacobian.preconditioner.solve) {
            bad("a preconditioner setup without a preconditioner solve");
          }
        }
      },
      p.jacobian);
  if (p.roots.count < 0) bad("root count = " + std::to_string(p.roots.count) + " must be >= 0");
  if (p.roots.count > 0 && !p.roots.function) bad("root count > 0 without a root function");
  if (!p.roots.directions.empty() && static_cast<int>(p.roots.directions.size()) != p.roots.count) {
    bad(std::to_string(p.roots.directions.size()) + " root directions for " + std::to_string(p.roots.count) +
        " root functions");
  }
}

}  // namespace

void OdeProblem::validate() const {
  if (!rhs) bad("the ODE problem has no right-hand side");
  validate_common(*this);
}

void DaeProblem::validate() const {
  if (!residual) bad("the DAE problem has no residual");
  validate_common(*this);
  if (!differential_components.empty() && static_cast<int>(differential_components.size()) != size) {
    bad(std::to_string(differential_components.size()) + " differential-component flags for a system of size " +
        std::to_string(size));
  }
}

}  // namespace rheochaos::ode
