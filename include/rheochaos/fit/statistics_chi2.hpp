#pragma once
// χ² of a few summary statistics of one series against a model run's, when the statistics come
// from the same batch-means blocks and are therefore correlated (mean and standard deviation of
// a chaotic run's rate: +0.78; standard deviation and spectral centroid: −0.61). Treated as
// independent they count the same information more than once, and the fitted parameter's error
// comes out too small.
//
//     χ² = z_Bᵀ R⁻¹ z_B · (ν − p − 1)/ν + Σ_{k ∉ B} z_k²,
//
// z the pulls (data − model)/√(e_data² + e_model²); B the p statistics with block values of one
// common count n in data and run; R their correlation, from the data's and the run's block
// covariances summed; ν = 2(n − 1) the degrees of freedom of that sum. The factor makes the
// inverse of an estimated covariance unbiased (Hartlap, Simon & Schneider 2007). Statistics
// without block values (a spectral peak, whose error has blocks of its own) enter as
// independent. A correlation that is not positive definite (blocks in lockstep) gives the
// independent Σ z².
#include <span>

namespace rheochaos::fit {

struct StatisticDifference {
  double pull = 0.0;
  std::span<const double> data_blocks, model_blocks;  // empty: independent of the others
};

[[nodiscard]] double statistics_chi2(std::span<const StatisticDifference> differences, bool correlated = true);

}  // namespace rheochaos::fit
