#pragma once
// State of the frictional-disk DEM: particles as structure-of-arrays, the (Lees–Edwards) box,
// and the pair list with per-pair contact history.
#include <cstdint>
#include <vector>

namespace rheochaos::dem {

// Particle roles. Free disks follow Newton's equations; frozen ones stay at rest (rough bottom
// wall); wall ones move together as one rigid body in x (top wall under stress control).
enum class Group : std::uint8_t { free = 0, frozen = 1, wall = 2 };

struct Particles {
  std::vector<double> x, y;       // position; periodic coordinates in [0, lx) × [0, ly)
  std::vector<double> vx, vy;     // velocity (lab frame)
  std::vector<double> omega;      // angular velocity (z)
  std::vector<double> fx, fy;     // force of the last evaluation
  std::vector<double> torque;     // torque (z) of the last evaluation
  std::vector<double> radius, mass, inertia;
  std::vector<Group> group;

  [[nodiscard]] std::size_t size() const { return x.size(); }
  // A disk of radius r and mass m (moment of inertia m r²/2), at rest.
  void add(double px, double py, double r, double m = 1.0, Group g = Group::free);
  void resize(std::size_t n);
  // Reorders every per-particle array: particle k of the result is particle order[k] of before
  // (order a permutation of 0 … N−1).
  void permute(const std::vector<std::uint32_t>& order);
};

// Rectangular box [0, lx) × [0, ly). periodic_y: Lees–Edwards periodic in y, the image above
// being displaced by +shift in x and moving with +rate*ly (simple shear at rate γ̇ = rate).
// Otherwise y is open (the walls protocol confines the disks between particle layers).
struct Box {
  double lx = 1.0;
  double ly = 1.0;
  bool periodic_y = true;
  double shift = 0.0;  // Lees–Edwards offset in [0, lx)
  double rate = 0.0;   // shear rate γ̇ of the images
};

// Minimum-image separation r_i − r_j and the velocity offset of j's image, (dvx: add to
// v_i − v_j). Needs |true separation| < ly/2 and < lx/2.
struct PairGeometry {
  double dx, dy, dvx;
};
[[nodiscard]] inline PairGeometry minimum_image(const Box& b, double xi, double yi, double xj,
                                                double yj) {
  double dx = xi - xj;
  double dy = yi - yj;
  double dvx = 0.0;
  if (b.periodic_y) {
    if (dy > 0.5 * b.ly) {
      dy -= b.ly;
      dx -= b.shift;
      dvx = -b.rate * b.ly;
    } else if (dy < -0.5 * b.ly) {
      dy += b.ly;
      dx += b.shift;
      dvx = b.rate * b.ly;
    }
  }
  if (dx > 0.5 * b.lx) {
    dx -= b.lx * static_cast<double>(static_cast<long>(dx / b.lx + 0.5));
  } else if (dx < -0.5 * b.lx) {
    dx += b.lx * static_cast<double>(static_cast<long>(-dx / b.lx + 0.5));
  }
  return {dx, dy, dvx};
}

// Pairs (first < second) within r_i + r_j + skin at the last build, sorted by (first, second),
// with their contact history (tangential spring ξ) and state, plus the per-particle incidence
// (pair index << 1 | is_second) used to gather forces in a fixed order (results do not depend
// on the number of threads).
struct PairList {
  std::vector<std::uint32_t> first, second;
  std::vector<double> xi;                // tangential spring (contact history)
  std::vector<std::uint8_t> state;       // 0 apart, 1 contact, 2 contact at the Coulomb limit
  std::vector<double> fx, fy, ft;        // force on `first` (x, y) and tangential magnitude
  std::vector<std::uint32_t> offsets;    // size N+1
  std::vector<std::uint32_t> incident;   // pair << 1 | (particle is `second`)
  [[nodiscard]] std::size_t size() const { return first.size(); }
};

}  // namespace rheochaos::dem
