#pragma once
// An ordinary differential equation ẏ = f(t, y) as typed callbacks, for ode::Cvode.
//
// The Jacobian alternative chooses the linear solver of the Newton iteration:
//   DenseJacobian       dense LU of I − γJ; `jacobian` fills J = ∂f/∂y (empty: difference
//                       quotients).
//   BandJacobian        banded LU; J has `lower` sub- and `upper` super-diagonals. With a
//                       block size m < size, J is the Jacobian of the first m unknowns only and
//                       the Newton matrix is block diagonal: diag(I − γJ, …, I − γJ, I), as many
//                       copies as fit, the identity on the rest (e.g. a state and its tangent
//                       vectors: one band LU of the state's size serves them all).
//   MatrixFreeJacobian  GMRES on I − γJ with products J·v (`times_vector`; empty: difference
//                       quotients of f) and an optional preconditioner P ≈ I − γJ.
// Callbacks receive views of the integrator's storage; the matrix arrives zeroed. They may throw
// RecoverableError ("retry with a smaller step") or anything else (rethrown from the integrator
// call). They are called from the thread that calls the integrator, never concurrently.
#include <functional>
#include <utility>
#include <variant>
#include <vector>

#include "rheochaos/ode/matrix_view.hpp"
#include "rheochaos/ode/settings.hpp"

namespace rheochaos::ode {

struct OdeProblem {
  using Rhs = std::function<void(double t, ConstVector y, MutableVector ydot)>;
  // J = ∂f/∂y at (t, y); fy = f(t, y) as last evaluated there.
  using Jacobian = std::function<void(double t, ConstVector y, ConstVector fy, MatrixView J)>;
  using JacobianTimesVector =
      std::function<void(double t, ConstVector y, ConstVector fy, ConstVector v, MutableVector Jv)>;
  // Called before a sequence of products at a new (t, y): a place to evaluate what they share.
  using JacobianTimesSetup = std::function<void(double t, ConstVector y, ConstVector fy)>;

  struct Preconditioner {
    // Prepare P ≈ I − γJ at (t, y). With jacobian_ok the system may reuse Jacobian data it saved
    // at an earlier call; return true if it re-evaluated it, false if it reused it. May be empty.
    std::function<bool(double t, ConstVector y, ConstVector fy, bool jacobian_ok, double gamma)> setup;
    // z = P⁻¹ r (an iterative preconditioner may stop at residual norm delta). Required.
    std::function<void(double t, ConstVector y, ConstVector fy, ConstVector r, MutableVector z,
                       double gamma, double delta)>
        solve;
  };

  struct DenseJacobian {
    Jacobian jacobian;
  };
  struct BandJacobian {
    BandJacobian() = default;
    BandJacobian(int lower_width, int upper_width, Jacobian fill = {}, std::vector<int> order = {})
        : lower(lower_width), upper(upper_width), jacobian(std::move(fill)), position(std::move(order)) {}
    int lower = 0, upper = 0;
    Jacobian jacobian;
    // Optional bandwidth-reducing order (ode::reduce_bandwidth): unknown k is stored at row and
    // column position[k], lower/upper are the widths there. The callbacks keep their own
    // numbering (MatrixView maps it). Needs `jacobian` (no difference quotients) and the
    // optimised kernels.
    std::vector<int> position;
    int block_size = 0;  // 0: the whole system
  };
  struct MatrixFreeJacobian {
    JacobianTimesVector times_vector;
    JacobianTimesSetup times_setup;
    Preconditioner preconditioner;  // no solve: unpreconditioned GMRES
    KrylovSettings krylov;
  };

  // g_i(t, y), i < count; a root is a sign change of g_i in the given direction (empty
  // directions: both). The integrator stops there with AdvanceResult::root_found.
  struct Roots {
    int count = 0;
    std::function<void(double t, ConstVector y, MutableVector g)> function;
    std::vector<RootDirection> directions;
  };

  int size = 0;
  Rhs rhs;
  std::variant<DenseJacobian, BandJacobian, MatrixFreeJacobian> jacobian = DenseJacobian{};
  Roots roots;

  // Throws std::invalid_argument naming what is missing or inconsistent.
  void validate() const;
};

}  // namespace rheochaos::ode
