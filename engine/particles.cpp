#include "engine/particles.hpp"

#include <array>

#include "engine/permute.hpp"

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

void Particles::permute(const std::vector<std::uint32_t>& order) {
  SerialExecutor serial;
  permute(order, serial);
}

// One task per array: each is gathered into a fresh buffer that then takes its place.
void Particles::permute(const std::vector<std::uint32_t>& order, Executor& exec) {
  const std::array arrays{&x, &y, &vx, &vy, &omega, &fx, &fy, &torque, &radius, &inv_mass, &inv_inertia, &mass, &inertia};
  exec.run(arrays.size() + 1, [&](std::size_t t) {
    if (t == arrays.size())
      permute_by(id, order);
    else
      permute_by(*arrays[t], order);
  });
}

double Particles::kinetic_energy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < size(); ++i)
    e += 0.5 * mass[i] * (vx[i] * vx[i] + vy[i] * vy[i]) + 0.5 * inertia[i] * omega[i] * omega[i];
  return e;
}

}  // namespace gd
