#pragma once
// Internal: the matrix and linear solver of the Newton iteration, chosen by the problem's
// Jacobian alternative, shared by CVODE and IDA.
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nvector.h>

#include <vector>

#include "rheochaos/ode/matrix_view.hpp"
#include "rheochaos/ode/settings.hpp"
#include "sundials_support.hpp"

namespace rheochaos::ode::detail {

struct LinearSystemSpec {
  enum class Kind { dense, band, krylov };
  Kind kind = Kind::dense;
  int lower = 0, upper = 0;         // band
  bool preconditioned = false;      // krylov
  KrylovSettings krylov;            // krylov
  Kernels kernels = Kernels::optimised;  // direct solvers: ours or SUNDIALS'
  std::vector<int> position;             // band: storage order (empty: natural)
  int block_size = 0;                    // band: > 0, block-diagonal copies of this size

  static LinearSystemSpec dense() {
    LinearSystemSpec s;
    s.kind = Kind::dense;
    return s;
  }
  static LinearSystemSpec band(int lower, int upper, std::vector<int> position, int block_size = 0) {
    LinearSystemSpec s;
    s.kind = Kind::band;
    s.lower = lower;
    s.upper = upper;
    s.position = std::move(position);
    s.block_size = block_size;
    return s;
  }
  static LinearSystemSpec gmres(bool preconditioned, const KrylovSettings& krylov) {
    LinearSystemSpec s;
    s.kind = Kind::krylov;
    s.preconditioned = preconditioned;
    s.krylov = krylov;
    return s;
  }
};

class LinearSystem {
 public:
  LinearSystem(const LinearSystemSpec& spec, N_Vector model, SUNContext context);

  [[nodiscard]] const LinearSystemSpec& spec() const { return spec_; }
  [[nodiscard]] bool is_direct() const { return spec_.kind != LinearSystemSpec::Kind::krylov; }
  [[nodiscard]] SUNMatrix matrix() const { return matrix_.get(); }  // null for Krylov
  [[nodiscard]] SUNLinearSolver solver() const { return solver_.get(); }

  // The storage of J (the matrix handed to a Jacobian callback) as a MatrixView.
  [[nodiscard]] MatrixView view(SUNMatrix J) const;
  // Every stored element of J finite?
  [[nodiscard]] bool all_finite(SUNMatrix J) const;

 private:
  LinearSystemSpec spec_;
  MatrixHandle matrix_;
  LinearSolverHandle solver_;
};

}  // namespace rheochaos::ode::detail
