#include "direct_solvers.hpp"

#include <sunmatrix/sunmatrix_band.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cstdint>
#include <new>
#include <optional>
#include <vector>

#include "band_lu_kernels.hpp"

namespace rheochaos::ode::detail {
namespace {

// ---- band matrix operations (SUNDIALS band storage: column j at data + j·ldim, the row
// i = j + r at index s_mu + r, r ∈ [−mu, ml]) ----
bool same_band_shape(SUNMatrix A, SUNMatrix B) {
  return SUNMatGetID(B) == SUNMATRIX_BAND && SM_COLUMNS_B(A) == SM_COLUMNS_B(B) && SM_UBAND_B(A) == SM_UBAND_B(B) &&
         SM_LBAND_B(A) == SM_LBAND_B(B) && SM_SUBAND_B(A) == SM_SUBAND_B(B);
}
int band_zero(SUNMatrix A) {
  std::fill(SM_DATA_B(A), SM_DATA_B(A) + SM_LDATA_B(A), 0.0);
  return 0;
}
int band_copy(SUNMatrix A, SUNMatrix B) {  // B = A
  if (!same_band_shape(A, B)) return SUNMatCopy_Band(A, B);
  std::copy(SM_DATA_B(A), SM_DATA_B(A) + SM_LDATA_B(A), SM_DATA_B(B));
  return 0;
}
int band_scale_add_identity(double c, SUNMatrix A) {  // A = cA + I
  const sunindextype n = SM_COLUMNS_B(A), ld = SM_LDIM_B(A), smu = SM_SUBAND_B(A);
  const sunindextype first = smu - SM_UBAND_B(A), count = SM_UBAND_B(A) + SM_LBAND_B(A) + 1;
  double* data = SM_DATA_B(A);
  for (sunindextype j = 0; j < n; ++j) {
    double* column = data + j * ld + first;
    for (sunindextype r = 0; r < count; ++r) column[r] *= c;
    data[j * ld + smu] += 1.0;
  }
  return 0;
}
int band_scale_add(double c, SUNMatrix A, SUNMatrix B) {  // A = cA + B
  if (!same_band_shape(A, B)) return SUNMatScaleAdd_Band(c, A, B);
  const sunindextype n = SM_COLUMNS_B(A), ld = SM_LDIM_B(A);
  const sunindextype first = SM_SUBAND_B(A) - SM_UBAND_B(A), count = SM_UBAND_B(A) + SM_LBAND_B(A) + 1;
  double* a = SM_DATA_B(A);
  const double* b = SM_DATA_B(B);
  for (sunindextype j = 0; j < n; ++j)
    for (sunindextype r = first; r < first + count; ++r) a[j * ld + r] = c * a[j * ld + r] + b[j * ld + r];
  return 0;
}
int band_matvec(SUNMatrix A, N_Vector x, N_Vector y) {  // y = A x
  const sunindextype n = SM_COLUMNS_B(A), ld = SM_LDIM_B(A), smu = SM_SUBAND_B(A);
  const sunindextype mu = SM_UBAND_B(A), ml = SM_LBAND_B(A);
  const double* xd = N_VGetArrayPointer(x);
  double* yd = N_VGetArrayPointer(y);
  if (xd == nullptr || yd == nullptr || xd == yd) return -1;
  std::fill(yd, yd + n, 0.0);
  for (sunindextype j = 0; j < n; ++j) {
    const double* column = SM_DATA_B(A) + j * ld + smu;
    const sunindextype lo = std::max<sunindextype>(-mu, -j), hi = std::min<sunindextype>(ml, n - 1 - j);
    for (sunindextype r = lo; r <= hi; ++r) yd[j + r] += column[r] * xd[j];
  }
  return 0;
}
void patch_band(SUNMatrix A);
SUNMatrix band_clone(SUNMatrix A) {
  SUNMatrix B = SUNBandMatrixStorage(SM_COLUMNS_B(A), SM_UBAND_B(A), SM_LBAND_B(A), SM_SUBAND_B(A), A->sunctx);
  if (B != nullptr) patch_band(B);
  return B;
}
void patch_band(SUNMatrix A) {
  A->ops->clone = band_clone;
  A->ops->zero = band_zero;
  A->ops->copy = band_copy;
  A->ops->scaleadd = band_scale_add;
  A->ops->scaleaddi = band_scale_add_identity;
  A->ops->matvec = band_matvec;
}

// ---- dense matrix operations (column-major) ----
bool same_dense_shape(SUNMatrix A, SUNMatrix B) {
  return SUNMatGetID(B) == SUNMATRIX_DENSE && SM_ROWS_D(A) == SM_ROWS_D(B) && SM_COLUMNS_D(A) == SM_COLUMNS_D(B);
}
Eigen::Map<Eigen::MatrixXd> dense_map(SUNMatrix A) {
  return {SM_DATA_D(A), static_cast<Eigen::Index>(SM_ROWS_D(A)), static_cast<Eigen::Index>(SM_COLUMNS_D(A))};
}
int dense_zero(SUNMatrix A) {
  std::fill(SM_DATA_D(A), SM_DATA_D(A) + SM_LDATA_D(A), 0.0);
  return 0;
}
int dense_copy(SUNMatrix A, SUNMatrix B) {
  if (!same_dense_shape(A, B)) return SUNMatCopy_Dense(A, B);
  std::copy(SM_DATA_D(A), SM_DATA_D(A) + SM_LDATA_D(A), SM_DATA_D(B));
  return 0;
}
int dense_scale_add_identity(double c, SUNMatrix A) {
  auto a = dense_map(A);
  a *= c;
  a.diagonal().array() += 1.0;
  return 0;
}
int dense_scale_add(double c, SUNMatrix A, SUNMatrix B) {
  if (!same_dense_shape(A, B)) return SUNMatScaleAdd_Dense(c, A, B);
  auto a = dense_map(A);
  a = c * a + dense_map(B);
  return 0;
}
int dense_matvec(SUNMatrix A, N_Vector x, N_Vector y) {
  const double* xd = N_VGetArrayPointer(x);
  double* yd = N_VGetArrayPointer(y);
  if (xd == nullptr || yd == nullptr || xd == yd) return -1;
  Eigen::Map<Eigen::VectorXd>(yd, SM_ROWS_D(A)).noalias() =
      dense_map(A) * Eigen::Map<const Eigen::VectorXd>(xd, SM_COLUMNS_D(A));
  return 0;
}
void patch_dense(SUNMatrix A);
SUNMatrix dense_clone(SUNMatrix A) {
  SUNMatrix B = SUNDenseMatrix(SM_ROWS_D(A), SM_COLUMNS_D(A), A->sunctx);
  if (B != nullptr) patch_dense(B);
  return B;
}
void patch_dense(SUNMatrix A) {
  A->ops->clone = dense_clone;
  A->ops->zero = dense_zero;
  A->ops->copy = dense_copy;
  A->ops->scaleadd = dense_scale_add;
  A->ops->scaleaddi = dense_scale_add_identity;
  A->ops->matvec = dense_matvec;
}

// ---- linear solvers ----
struct BandSolver {
  std::vector<std::int64_t> pivots;
  std::vector<double> inverse_diagonal;
  std::vector<int> position;  // empty: natural order
  std::vector<double> work;
  sunindextype last_flag = 0;
};
struct DenseSolver {
  std::optional<Eigen::PartialPivLU<Eigen::Ref<Eigen::MatrixXd>>> lu;
  Eigen::VectorXd work;
  sunindextype last_flag = 0;
};

template <class Content>
Content& content(SUNLinearSolver S) {
  return *static_cast<Content*>(S->content);
}

SUNLinearSolver_Type direct_type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID custom_id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int initialize(SUNLinearSolver) { return SUNLS_SUCCESS; }

BandShape band_shape(SUNMatrix A) {
  return {SM_COLUMNS_B(A), static_cast<int>(SM_LBAND_B(A)), static_cast<int>(SM_UBAND_B(A)), SM_LDIM_B(A)};
}
int band_setup(SUNLinearSolver S, SUNMatrix A) {
  auto& c = content<BandSolver>(S);
  if (SUNMatGetID(A) != SUNMATRIX_BAND || SM_SUBAND_B(A) < SM_UBAND_B(A) + SM_LBAND_B(A)) {
    c.last_flag = SUNLS_ILL_INPUT;
    return SUNLS_ILL_INPUT;
  }
  const BandShape shape = band_shape(A);
  c.pivots.resize(static_cast<std::size_t>(shape.n));
  c.inverse_diagonal.resize(static_cast<std::size_t>(shape.n));
  // SUNDIALS' storage has s_mu ≥ mu + ml: factor on the rows from s_mu − (mu + ml).
  double* data = SM_DATA_B(A) + (SM_SUBAND_B(A) - SM_UBAND_B(A) - SM_LBAND_B(A));
  c.last_flag = band_lu_factor(shape, data, c.pivots.data(), c.inverse_diagonal.data());
  return c.last_flag == 0 ? SUNLS_SUCCESS : SUNLS_LUFACT_FAIL;
}
int band_solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b, double) {
  auto& c = content<BandSolver>(S);
  double* xd = N_VGetArrayPointer(x);
  const double* bd = N_VGetArrayPointer(b);
  const BandShape shape = band_shape(A);
  // A vector longer than the matrix: the block-diagonal Newton matrix diag(A, …, A, I).
  const sunindextype length = N_VGetLength(x);
  if (xd != bd) std::copy(bd, bd + length, xd);
  const double* data = SM_DATA_B(A) + (SM_SUBAND_B(A) - SM_UBAND_B(A) - SM_LBAND_B(A));
  for (sunindextype start = 0; start + shape.n <= length; start += shape.n) {
    double* block = xd + start;
    if (c.position.empty()) {
      band_lu_solve(shape, data, c.pivots.data(), c.inverse_diagonal.data(), block);
    } else {
      const auto& p = c.position;
      c.work.resize(static_cast<std::size_t>(shape.n));
      for (std::size_t k = 0; k < p.size(); ++k) c.work[static_cast<std::size_t>(p[k])] = block[k];
      band_lu_solve(shape, data, c.pivots.data(), c.inverse_diagonal.data(), c.work.data());
      for (std::size_t k = 0; k < p.size(); ++k) block[k] = c.work[static_cast<std::size_t>(p[k])];
    }
  }
  c.last_flag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}
sunindextype band_last_flag(SUNLinearSolver S) { return content<BandSolver>(S).last_flag; }
int band_free(SUNLinearSolver S) {
  if (S == nullptr) return SUNLS_SUCCESS;
  delete static_cast<BandSolver*>(S->content);
  S->content = nullptr;
  SUNLinSolFreeEmpty(S);
  return SUNLS_SUCCESS;
}

int dense_setup(SUNLinearSolver S, SUNMatrix A) {
  auto& c = content<DenseSolver>(S);
  if (SUNMatGetID(A) != SUNMATRIX_DENSE || SM_ROWS_D(A) != SM_COLUMNS_D(A)) {
    c.last_flag = SUNLS_ILL_INPUT;
    return SUNLS_ILL_INPUT;
  }
  Eigen::Map<Eigen::MatrixXd> a = dense_map(A);
  try {
    c.lu.emplace(a);  // in place: the factors overwrite A
    c.work.resize(a.rows());
  } catch (const std::bad_alloc&) {
    c.last_flag = SUNLS_MEM_FAIL;
    return SUNLS_MEM_FAIL;
  }
  const auto diagonal = c.lu->matrixLU().diagonal();
  for (Eigen::Index j = 0; j < diagonal.size(); ++j) {
    if (diagonal[j] == 0.0) {
      c.last_flag = j + 1;
      return SUNLS_LUFACT_FAIL;
    }
  }
  c.last_flag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}
int dense_solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b, double) {
  auto& c = content<DenseSolver>(S);
  const Eigen::Index n = SM_ROWS_D(A);
  c.work = c.lu->solve(Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(b), n));
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(x), n) = c.work;
  c.last_flag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}
sunindextype dense_last_flag(SUNLinearSolver S) { return content<DenseSolver>(S).last_flag; }
int dense_free(SUNLinearSolver S) {
  if (S == nullptr) return SUNLS_SUCCESS;
  delete static_cast<DenseSolver*>(S->content);
  S->content = nullptr;
  SUNLinSolFreeEmpty(S);
  return SUNLS_SUCCESS;
}

template <class Content>
SUNLinearSolver new_solver(SUNContext context, int (*setup)(SUNLinearSolver, SUNMatrix),
                           int (*solve)(SUNLinearSolver, SUNMatrix, N_Vector, N_Vector, double),
                           sunindextype (*last_flag)(SUNLinearSolver), int (*free_solver)(SUNLinearSolver)) {
  SUNLinearSolver S = SUNLinSolNewEmpty(context);
  if (S == nullptr) return nullptr;
  S->ops->gettype = direct_type;
  S->ops->getid = custom_id;
  S->ops->initialize = initialize;
  S->ops->setup = setup;
  S->ops->solve = solve;
  S->ops->lastflag = last_flag;
  S->ops->free = free_solver;
  S->content = new (std::nothrow) Content;
  if (S->content == nullptr) {
    SUNLinSolFreeEmpty(S);
    return nullptr;
  }
  return S;
}

}  // namespace

SUNMatrix new_band_matrix(sunindextype n, sunindextype upper, sunindextype lower, SUNContext context) {
  SUNMatrix A = SUNBandMatrix(n, upper, lower, context);  // s_mu = mu + ml: room for the pivoting fill-in
  if (A != nullptr) patch_band(A);
  return A;
}

SUNMatrix new_dense_matrix(sunindextype n, SUNContext context) {
  SUNMatrix A = SUNDenseMatrix(n, n, context);
  if (A != nullptr) patch_dense(A);
  return A;
}

SUNLinearSolver new_band_solver(SUNMatrix A, SUNContext context, std::vector<int> position) {
  if (A == nullptr || SUNMatGetID(A) != SUNMATRIX_BAND) return nullptr;
  SUNLinearSolver S = new_solver<BandSolver>(context, band_setup, band_solve, band_last_flag, band_free);
  if (S != nullptr) content<BandSolver>(S).position = std::move(position);
  return S;
}

SUNLinearSolver new_dense_solver(SUNMatrix A, SUNContext context) {
  if (A == nullptr || SUNMatGetID(A) != SUNMATRIX_DENSE) return nullptr;
  return new_solver<DenseSolver>(context, dense_setup, dense_solve, dense_last_flag, dense_free);
}

}  // namespace rheochaos::ode::detail
