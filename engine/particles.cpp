#include "particles.hpp"

namespace gd {

void Particles::add(double px, double py, double r, double m, double moment) {
  id.push_back(static_cast<std::uint32_t>(x.size()));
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
  inertia.push_back(moment);
  inv_mass.push_back(1.0 / m);
  inv_inertia.push_back(1.0 / moment);
}

namespace {
template <class V>
void apply(V& v, const std::vector<std::uint32_t>& order) {
  V out(v.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = v[order[k]];
  v.swap(out);
}
}  // namespace

void Particles::permute(const std::vector<std::uint32_t>& order) {
  for (auto* v : {&x, &y, &vx, &vy, &omega, &fx, &fy, &torque, &radius, &inv_mass, &inv_inertia, &mass, &inertia})
    apply(*v, order);
  apply(id, order);
}

double Particles::kinetic_energy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < size(); ++i)
    e += 0.5 * mass[i] * (vx[i] * vx[i] + vy[i] * vy[i]) + 0.5 * inertia[i] * omega[i] * omega[i];
  return e;
}

}  // namespace gd
