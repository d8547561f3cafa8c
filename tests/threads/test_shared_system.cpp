// One pde::SemiDiscreteSystem shared by several threads: its const member functions keep no
// work buffers, so concurrent right-hand sides, residuals, Jacobians and Jacobian-vector
// products on different states give exactly the serial results (and ThreadSanitizer sees no
// race). Small grids use stack scratch, grids above 1024 nodes heap scratch: both are covered.
#include <gtest/gtest.h>

#include <random>
#include <tuple>
#include <thread>
#include <vector>

#include "rheochaos/pde/integrator.hpp"

using namespace rheochaos;

namespace {

struct Evaluations {
  std::vector<double> rhs, residual, jacobian, residual_jacobian, product;
  bool operator==(const Evaluations&) const = default;
};

Evaluations evaluate(const pde::SemiDiscreteSystem& system, const std::vector<double>& u) {
  const auto n = static_cast<std::size_t>(system.size());
  const std::size_t nnz = system.jacobian_pattern().size();
  Evaluations e{std::vector<double>(n), std::vector<double>(n), std::vector<double>(nnz),
                std::vector<double>(nnz), std::vector<double>(n)};
  const std::vector<double> udot(n, 0.25), v(u.rbegin(), u.rend());
  system.rhs(0.3, u.data(), e.rhs.data());
  system.residual(0.3, u.data(), udot.data(), e.residual.data());
  system.jacobian_values(0.3, u.data(), e.jacobian.data());
  system.residual_jacobian_values(0.3, u.data(), udot.data(), 17.0, e.residual_jacobian.data());
  system.jacobian_vector_product(0.3, u.data(), v.data(), e.product.data());
  return e;
}

std::vector<double> random_state(const pde::SemiDiscreteSystem& system, std::uint64_t seed) {
  const int nodes = system.discretisation().node_count();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> sigma(-0.05, 0.4), w(0.0, 0.3);
  std::vector<double> s(nodes), ww(nodes);
  for (int j = 0; j < nodes; ++j) {
    s[j] = sigma(rng);
    ww[j] = w(rng);
  }
  return system.pack(s, ww, 0.1);
}

}  // namespace

TEST(SharedSystem, ConcurrentEvaluationsEqualSerialOnes) {
  for (auto [scheme, bc, points] : {std::tuple{pde::Scheme::fd2, model::BoundaryCondition::stress_both_walls, 41},
                                    std::tuple{pde::Scheme::fd4, model::BoundaryCondition::massive_plate, 1500},
                                    std::tuple{pde::Scheme::spectral, model::BoundaryCondition::stress_top, 33},
                                    std::tuple{pde::Scheme::spectral, model::BoundaryCondition::periodic_rate, 64}}) {
    pde::Run run;
    run.grid.scheme = scheme;
    run.problem.bc = bc;
    if (bc == model::BoundaryCondition::periodic_rate) run.problem.rate = 0.05;  // FFT ∂ᵧ²
    run.grid.points = points;
    const pde::SemiDiscreteSystem system = pde::make_system(run);
    constexpr int threads = 4, repeats = 20;
    std::vector<std::vector<double>> states;
    std::vector<Evaluations> serial;
    for (int k = 0; k < threads; ++k) {
      states.push_back(random_state(system, 10 + k));
      serial.push_back(evaluate(system, states.back()));
    }
    std::vector<int> mismatches(threads, 0);
    std::vector<std::thread> pool;
    for (int k = 0; k < threads; ++k) {
      pool.emplace_back([&, k] {
        for (int r = 0; r < repeats; ++r) mismatches[k] += evaluate(system, states[k]) == serial[k] ? 0 : 1;
      });
    }
    for (auto& t : pool) t.join();
    for (int k = 0; k < threads; ++k) EXPECT_EQ(mismatches[k], 0) << pde::to_string(scheme) << " thread " << k;
  }
}

TEST(SharedSystem, ConcurrentFftProductsOnAMatrixFreeGridEqualSerialOnes) {
  // Periodic spectral above 1024 points: no dense stencils, the FFT operator alone (its plans
  // shared, its scratch per call and on the heap).
  pde::Run run;
  run.grid.scheme = pde::Scheme::spectral;
  run.problem.bc = model::BoundaryCondition::periodic_rate;
  run.problem.rate = 0.05;
  run.grid.points = 2048;
  run.solver.linear_solver = pde::LinearSolverKind::gmres;
  const pde::SemiDiscreteSystem system = pde::make_system(run);
  const auto n = static_cast<std::size_t>(system.size());
  auto evaluate_free = [&](const std::vector<double>& u) {
    std::vector<double> f(n), Jv(n), res(n);
    const std::vector<double> udot(n, 0.25), v(u.rbegin(), u.rend());
    system.rhs(0.3, u.data(), f.data());
    system.residual(0.3, u.data(), udot.data(), res.data());
    system.jacobian_vector_product(0.3, u.data(), v.data(), Jv.data());
    f.insert(f.end(), Jv.begin(), Jv.end());
    f.insert(f.end(), res.begin(), res.end());
    return f;
  };
  constexpr int threads = 4, repeats = 10;
  std::vector<std::vector<double>> states, serial;
  for (int k = 0; k < threads; ++k) {
    states.push_back(random_state(system, 30 + k));
    serial.push_back(evaluate_free(states.back()));
  }
  std::vector<int> mismatches(threads, 0);
  std::vector<std::thread> pool;
  for (int k = 0; k < threads; ++k) {
    pool.emplace_back([&, k] {
      for (int r = 0; r < repeats; ++r) mismatches[k] += evaluate_free(states[k]) == serial[k] ? 0 : 1;
    });
  }
  for (auto& t : pool) t.join();
  for (int k = 0; k < threads; ++k) EXPECT_EQ(mismatches[k], 0) << "thread " << k;
}
