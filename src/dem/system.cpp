#include "rheochaos/dem/system.hpp"

namespace rheochaos::dem {

void Particles::add(double px, double py, double r, double m, Group g) {
  x.push_back(px);
  y.push_back(py);
  vx.push_back(0.0);
  vy.push_back(0.0);
  omega.push_back(0.0);
  fx.push_back(0.0);
  fy.push_back(0.0);
  torque.push_back(0.0);
  radius.push_back(r);
  mass.push_back(m);
  inertia.push_back(0.5 * m * r * r);
  group.push_back(g);
}

void Particles::resize(std::size_t n) {
  for (auto* v : {&x, &y, &vx, &vy, &omega, &fx, &fy, &torque, &radius, &mass, &inertia}) v->resize(n, 0.0);
  group.resize(n, Group::free);
}

namespace {

template <class T>
void permute_array(std::vector<T>& v, const std::vector<std::uint32_t>& order, std::vector<T>& scratch) {
  scratch.resize(v.size());
  for (std::size_t k = 0; k < order.size(); ++k) scratch[k] = v[order[k]];
  v.swap(scratch);
}

}  // namespace

void Particles::permute(const std::vector<std::uint32_t>& order) {
  std::vector<double> scratch;
  for (auto* v : {&x, &y, &vx, &vy, &omega, &fx, &fy, &torque, &radius, &mass, &inertia}) {
    permute_array(*v, order, scratch);
  }
  std::vector<Group> g;
  permute_array(group, order, g);
}

}  // namespace rheochaos::dem
