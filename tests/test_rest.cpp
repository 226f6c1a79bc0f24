// A grain at rest on the floor: static overlap (m g / kappa)^{2/3}; its small vertical oscillation rings at
// omega_0^2 = (3/2) kappa delta_0^{1/2} / m and decays at gamma = sigma delta_0^{1/2} / (2 m) (the damping
// term linearised about delta_0).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tests/support.hpp"

namespace gd::test {
namespace {

TEST(Rest, StaticOverlapAndDampedOscillationOnTheFloor) {
  SystemParams params = quiet_params(1.749e-5 / 4);
  params.g = 9.81;
  const ContactLaw& law = params.law;
  const double a = 0.5 * d1;
  const double delta0 = std::pow(m1 * params.g / law.kappa, 2.0 / 3.0);
  const double gamma = law.sigma * std::sqrt(delta0) / (2 * m1);
  const double omega0 = std::sqrt(1.5 * law.kappa * std::sqrt(delta0) / m1);
  Particles p;
  add_grain(p, 0.5, a - 1.02 * delta0, d1, m1);  // 2 % deeper than at rest
  System sys(std::move(p), std::nullopt, params);

  // Peaks of the overlap's excursion, and the time between them.
  std::vector<double> peak_t, peak_x;
  double x_prev2 = 0, x_prev = 0, mean = 0;
  long n_mean = 0;
  const long steps = std::lround(1.5 / params.dt);
  for (long s = 0; s < steps; ++s) {
    sys.step();
    const double x = (a - sys.grains().y[0]) - delta0;
    if (s >= 2 && x_prev > x_prev2 && x_prev >= x) {
      peak_t.push_back(sys.time() - params.dt);
      peak_x.push_back(x_prev);
    }
    if (sys.time() > 1.0) mean += a - sys.grains().y[0], ++n_mean;
    x_prev2 = x_prev;
    x_prev = x;
  }
  ASSERT_GT(peak_t.size(), 100u);
  // Least-squares slope of log(peak) against time.
  double st = 0, sx = 0, stt = 0, stx = 0;
  for (std::size_t k = 0; k < peak_t.size(); ++k) {
    const double l = std::log(peak_x[k]);
    st += peak_t[k], sx += l, stt += peak_t[k] * peak_t[k], stx += peak_t[k] * l;
  }
  const double nk = static_cast<double>(peak_t.size());
  const double slope = (nk * stx - st * sx) / (nk * stt - st * st);
  const double period = (peak_t.back() - peak_t.front()) / (nk - 1);
  EXPECT_NEAR(-slope / gamma, 1.0, 0.02);
  EXPECT_NEAR(period / (2 * std::numbers::pi / omega0), 1.0, 0.005);
  EXPECT_NEAR(mean / n_mean / delta0, 1.0, 1e-3);
}

}  // namespace
}  // namespace gd::test
