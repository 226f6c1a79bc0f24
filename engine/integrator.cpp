#include "engine/integrator.hpp"

#include "engine/contact_law.hpp"

namespace gd {

void half_kick(Particles& p, double dt, double g, const double* mobile) { half_kick(p, dt, g, 0, p.size(), mobile); }

void half_kick(Particles& p, double dt, double g, std::size_t begin, std::size_t end, const double* mobile) {
  const double h = 0.5 * dt;
  double* __restrict vx = p.vx.data();
  double* __restrict vy = p.vy.data();
  double* __restrict w = p.omega.data();
  const double* __restrict fx = p.fx.data();
  const double* __restrict fy = p.fy.data();
  const double* __restrict tau = p.torque.data();
  const double* __restrict im = p.inv_mass.data();
  const double* __restrict iI = p.inv_inertia.data();
  if (mobile) {
    for (std::size_t i = begin; i < end; ++i) {
      const Kicked<double> k = half_kicked(vx[i], vy[i], w[i], fx[i], fy[i], tau[i], im[i], iI[i], h, g);
      vx[i] = mobile[i] * k.vx;
      vy[i] = mobile[i] * k.vy;
      w[i] = mobile[i] * k.omega;
    }
    return;
  }
  for (std::size_t i = begin; i < end; ++i) {
    const Kicked<double> k = half_kicked(vx[i], vy[i], w[i], fx[i], fy[i], tau[i], im[i], iI[i], h, g);
    vx[i] = k.vx;
    vy[i] = k.vy;
    w[i] = k.omega;
  }
}

void drift(Particles& p, double dt) {
  const std::size_t n = p.size();
  double* __restrict x = p.x.data();
  double* __restrict y = p.y.data();
  const double* __restrict vx = p.vx.data();
  const double* __restrict vy = p.vy.data();
  for (std::size_t i = 0; i < n; ++i) {
    x[i] += dt * vx[i];
    y[i] += dt * vy[i];
  }
}

}  // namespace gd
