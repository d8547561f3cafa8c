#include "linear_system.hpp"

#include <sunlinsol/sunlinsol_band.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunlinsol/sunlinsol_spgmr.h>
#include <sunmatrix/sunmatrix_band.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <stdexcept>

#include "direct_solvers.hpp"

namespace rheochaos::ode::detail {

LinearSystem::LinearSystem(const LinearSystemSpec& spec, N_Vector model, SUNContext context)
    : spec_(spec) {
  const sunindextype n = N_VGetLength(model);
  switch (spec.kind) {
    case LinearSystemSpec::Kind::dense:
      if (spec.kernels == Kernels::sundials) {
        matrix_ = MatrixHandle(check_created(SUNDenseMatrix(n, n, context), "SUNDenseMatrix"));
        solver_ = LinearSolverHandle(
            check_created(SUNLinSol_Dense(model, matrix_.get(), context), "SUNLinSol_Dense"));
      } else {
        matrix_ = MatrixHandle(check_created(new_dense_matrix(n, context), "SUNDenseMatrix"));
        solver_ = LinearSolverHandle(
            check_created(new_dense_solver(matrix_.get(), context), "SUNLinSolNewEmpty (dense LU)"));
      }
      break;
    case LinearSystemSpec::Kind::band:
      if (spec.kernels == Kernels::sundials) {
        if (!spec.position.empty()) {
          throw std::invalid_argument("a reordered band Jacobian needs the optimised kernels, not SUNDIALS' band solver");
        }
        if (spec.block_size > 0) {
          throw std::invalid_argument("a block-diagonal band Jacobian needs the optimised kernels, not SUNDIALS' band solver");
        }
        matrix_ = MatrixHandle(
            check_created(SUNBandMatrix(n, spec.upper, spec.lower, context), "SUNBandMatrix"));
        solver_ = LinearSolverHandle(
            check_created(SUNLinSol_Band(model, matrix_.get(), context), "SUNLinSol_Band"));
      } else {
        const sunindextype block = spec.block_size > 0 ? spec.block_size : n;
        matrix_ = MatrixHandle(
            check_created(new_band_matrix(block, spec.upper, spec.lower, context), "SUNBandMatrix"));
        solver_ = LinearSolverHandle(
            check_created(new_band_solver(matrix_.get(), context, spec.position), "SUNLinSolNewEmpty (band LU)"));
      }
      break;
    case LinearSystemSpec::Kind::krylov:
      solver_ = LinearSolverHandle(check_created(
          SUNLinSol_SPGMR(model, spec.preconditioned ? SUN_PREC_LEFT : SUN_PREC_NONE,
                          spec.krylov.max_dimension, context),
          "SUNLinSol_SPGMR"));
      RHEOCHAOS_SUNDIALS(SUNLinSol_SPGMRSetMaxRestarts)(solver_.get(), spec.krylov.max_restarts);
      RHEOCHAOS_SUNDIALS(SUNLinSol_SPGMRSetGSType)(solver_.get(), SUN_MODIFIED_GS);
      break;
  }
}

MatrixView LinearSystem::view(SUNMatrix J) const {
  if (SUNMatGetID(J) == SUNMATRIX_BAND) {
    // Column j stores rows j − smu … j + ml at cols[j][0 … smu + ml], cols[j] = data + j·ldim.
    return MatrixView(SM_DATA_B(J), static_cast<int>(SM_COLUMNS_B(J)), static_cast<int>(SM_LBAND_B(J)),
                      static_cast<int>(SM_UBAND_B(J)), static_cast<long>(SM_LDIM_B(J)) - 1,
                      static_cast<long>(SM_SUBAND_B(J)), spec_.position.empty() ? nullptr : spec_.position.data());
  }
  const int n = static_cast<int>(SM_COLUMNS_D(J));
  return MatrixView(SM_DATA_D(J), n, n - 1, n - 1, static_cast<long>(SM_ROWS_D(J)), 0);
}

bool LinearSystem::all_finite(SUNMatrix J) const {
  if (SUNMatGetID(J) == SUNMATRIX_BAND) {
    return detail::all_finite(SM_DATA_B(J), static_cast<long>(SM_LDATA_B(J)));
  }
  return detail::all_finite(SM_DATA_D(J), static_cast<long>(SM_LDATA_D(J)));
}

}  // namespace rheochaos::ode::detail
