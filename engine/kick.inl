// The half kick of leapfrog for one grain, or one vector of grains: v += dt/2 (f/m + g), omega += dt/2 torque/I,
// gravity (0, -g) (integrator.hpp). Included like contact_law.inl, for double in gd and for vectors in each
// SIMD target's namespace, so that the scalar loops, the fused drift and the force kernel's closing kick are one
// formula and give the same bits.
template <LawNumber R>
struct Kicked {
  R vx, vy, omega;
};
template <LawNumber R>
inline Kicked<R> half_kicked(R vx, R vy, R omega, R fx, R fy, R torque, R inv_mass, R inv_inertia, R half_dt, R g) {
  return {vx + half_dt * (fx * inv_mass), vy + half_dt * (fy * inv_mass - g), omega + half_dt * (torque * inv_inertia)};
}
