// The evaluators of the contact law (see contact_law.hpp for the equations). No include guard and no
// namespace on purpose: contact_law.hpp includes this file inside namespace gd for double, and simd-inl.h
// inside gd::HWY_NAMESPACE once per SIMD target, so that the vector instantiations are compiled with the
// instruction set of their target (GCC refuses to inline Highway's operations into code without it).
// LawNumber is the concept of the including namespace (double in gd, vectors in gd::HWY_NAMESPACE), so that
// argument-dependent lookup never offers the double version for a vector.
// Every instantiation performs the same IEEE operations and gives the same bits: a b + c is fused only where
// written (Fma, Fnma: rounded once on every target, std::fma in the scalar twin), never by the compiler
// (-ffp-contract=off). The fusions are chosen so that exchanging i and j gives the same operands up to sign
// (a fused a_i w_i + a_j w_j would not: the rim speeds are summed), which keeps the law exactly antisymmetric.

// r^2 of a pair as the law computes it, and r / (a_i + a_j) of it: whoever needs a pair's distance (the worst
// overlap) takes the law's own number, which the compiler then computes once.
template <LawNumber R>
inline R squared_distance(R dx, R dy) {
  return Fma(dx, dx, dy * dy);
}
template <LawNumber R>
inline R closeness(R dx, R dy, R ai, R aj) {
  return Sqrt(squared_distance(dx, dy)) / (ai + aj);
}

// What the pair law reads of a grain's rotation (contact_law.hpp): its rim speed u = a omega and q = a^2 / I, the
// inverse of its moment of inertia seen at the rim. Made once per grain, where its record is written.
template <LawNumber R>
inline R rim_speed(R a, R omega) {
  return a * omega;
}
template <LawNumber R>
inline R inv_rim_inertia(R a, R inv_I) {
  return a * a * inv_I;
}

// Normal and tangential force of one contact from its overlap delta, normal approach speed vn = n . v_ij,
// slip v_t and inverse tangential mass w (how fast a tangential force changes the slip: dv_t/dt = -w fs).
// Zero when not touching.
template <FrictionModel FM, LawNumber R, class M>
inline ContactForce<R> contact_force(const LawTerms<R>& k, M touching, R delta, R vn, R vt, R mu, R w) {
  const R sqrt_delta = Sqrt(Max(delta, k.zero));
  const R fn = IfThenElseZero(touching, Max(Fnma(k.sigma, vn, k.kappa * delta) * sqrt_delta, k.fn_floor));
  const R coulomb = mu * Abs(fn);  // mu F_N with F_N = |F^N|, as the paper writes it
  R magnitude;
  if constexpr (FM == FrictionModel::Sign) {
    magnitude = IfThenElseZero(Abs(vt) > k.zero, coulomb);
  } else if constexpr (FM == FrictionModel::SlipCap) {
    // The force that would remove the fraction eta of the slip in one step, for this contact alone.
    magnitude = Min(coulomb, k.cap_per_dt * Abs(vt) / w);
  } else {
    magnitude = coulomb * Min(Abs(vt) * k.inv_slip_speed, k.one);
  }
  return {fn, CopySign(magnitude, vt)};
}

// Grain i against grain j. r_ij = (dx, dy) = r_i - r_j, v_ij = (dvx, dvy) = v_i - v_j; radii a, rim speeds u,
// inverse masses and inverse rim inertias q. Returns the force and torque on i; the same call with i and j
// exchanged returns exactly (bit for bit) minus the force, and the torque on j.
template <FrictionModel FM, LawNumber R>
inline BodyForce<R> grain_grain(const LawTerms<R>& k, R mu, R dx, R dy, R dvx, R dvy, R ai, R aj, R ui, R uj,
                                R inv_mi, R inv_mj, R qi, R qj) {
  const R r2 = squared_distance(dx, dy);
  const R a_sum = ai + aj;
  const auto touching = r2 < a_sum * a_sum;
  const R r = Sqrt(r2);
  // Two divisions serve the whole pair: 1/r for the normal, r/(a_i + a_j) for the lever l_i = a_i r/(a_i + a_j),
  // for Omega r = (u_i + u_j) r/(a_i + a_j) and for w = 1/m_i + 1/m_j + (r/(a_i + a_j))^2 (q_i + q_j).
  const R inv_r = k.one / r;
  const R r_over_a_sum = r / a_sum;
  const R nx = dx * inv_r, ny = dy * inv_r;
  const R delta = a_sum - r;
  const R vn = Fma(nx, dvx, ny * dvy);
  const R vt = Fnma(ui + uj, r_over_a_sum, Fnma(ny, dvx, nx * dvy));
  const R li = ai * r_over_a_sum;
  const R w = Fma(r_over_a_sum * r_over_a_sum, qi + qj, inv_mi + inv_mj);
  const ContactForce<R> c = contact_force<FM>(k, touching, delta, vn, vt, mu, w);
  return {Fma(c.fs, ny, c.fn * nx), Fnma(c.fs, nx, c.fn * ny), li * c.fs};  // fn n - fs t, t = (-ny, nx)
}

// Grain against a rigid surface that does not rotate (wall, intruder): n points from the surface into the
// grain, s is the distance from the grain centre to the closest surface point, lever the grain's lever arm
// (docs/model.md: a for a flat surface, a r/(a + rho) for an arc of radius rho, s for a corner),
// (dvx, dvy) = v_i - V_surface.
template <FrictionModel FM, LawNumber R>
inline BodyForce<R> grain_surface(const LawTerms<R>& k, R mu, R nx, R ny, R s, R lever, R dvx, R dvy, R a, R w_i,
                                  R inv_m, R inv_I) {
  const R delta = a - s;
  const auto touching = delta > k.zero;
  const R vn = Fma(nx, dvx, ny * dvy);
  const R vt = Fnma(lever, w_i, Fnma(ny, dvx, nx * dvy));
  const R w = Fma(lever * lever, inv_I, inv_m);
  const ContactForce<R> c = contact_force<FM>(k, touching, delta, vn, vt, mu, w);
  return {Fma(c.fs, ny, c.fn * nx), Fnma(c.fs, nx, c.fn * ny), lever * c.fs};
}

// Unit normal from wall w into the container, and the distance of a grain centre (x, y) from it.
template <LawNumber R>
inline WallGap<R> wall_gap(Wall w, R x, R y, R width) {
  switch (w) {
    case Wall::Floor:
      return {0.0, 1.0, y};
    case Wall::Left:
      return {1.0, 0.0, x};
    case Wall::Right:
      return {-1.0, 0.0, width - x};
  }
  return {0.0, 1.0, y};
}
