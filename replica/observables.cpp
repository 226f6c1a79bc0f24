#include "replica/observables.hpp"

#include <cmath>
#include <numbers>

#include "replica/result_schema.hpp"

namespace gd::replica {

static_assert(result::kSeries.size() == TimeSeries::kColumns);
static_assert(result::kSeries[TimeSeries::Drag].name == "drag" && result::kSeries[TimeSeries::AwakeFraction].name ==
              "awake_fraction");

std::string_view TimeSeries::name(int c) { return result::kSeries[static_cast<std::size_t>(c)].name; }
std::string_view TimeSeries::unit(int c) { return result::kSeries[static_cast<std::size_t>(c)].unit; }

void TimeSeries::add_step(const ForceResult& f) {
  double top = 0, bottom = 0, flat = 0, n_top = 0, n_bottom = 0, n_flat = 0;
  for (const IntruderContact& c : f.contacts) {
    (c.top ? top : bottom) += c.fy;
    (c.top ? n_top : n_bottom) += 1;
    if (c.feature == Feature::Flat) flat += c.fy, n_flat += 1;
  }
  pending[Drag] += -f.intruder.fx;
  pending[Lift] += f.intruder.fy;
  pending[LiftTop] += top;
  pending[LiftBottom] += bottom;
  pending[LiftFlat] += flat;
  pending[Torque] += f.intruder.torque;
  pending[Contacts] += static_cast<double>(f.contacts.size());
  pending[ContactsTop] += n_top;
  pending[ContactsBottom] += n_bottom;
  pending[ContactsFlat] += n_flat;
  pending[AwakeFraction] += f.awake_fraction;
  ++pending_steps;
}

void TimeSeries::close_row(double t, double x) {
  const double inv = pending_steps ? 1.0 / static_cast<double>(pending_steps) : 0.0;
  for (int c = 0; c < kColumns; ++c) {
    const double v = c == Time ? t : c == X ? x : pending[c] * inv;
    columns[c].push_back(v);
    pending[c] = 0.0;
  }
  pending_steps = 0;
}

void Profiles::reset(int n_bins) {
  bins = n_bins;
  lift.assign(bins, 0.0);
  drag.assign(bins, 0.0);
  contacts.assign(bins, 0.0);
  steps = 0;
}

int Profiles::bin(double phi) const {
  const int b = static_cast<int>(std::floor((phi + std::numbers::pi) / (2 * std::numbers::pi) * bins));
  return b < 0 ? 0 : b >= bins ? bins - 1 : b;
}

void Profiles::add_step(const ForceResult& f) {
  for (const IntruderContact& c : f.contacts) {
    const int b = bin(c.phi);
    lift[b] += c.fy;
    drag[b] += -c.fx;
    contacts[b] += 1.0;
  }
  ++steps;
}

void Fields::reset(int n_cells, double width) {
  cells = n_cells;
  window = width;
  const std::size_t n = static_cast<std::size_t>(cells) * cells;
  count.assign(n, 0.0);
  vx.assign(n, 0.0);
  vy.assign(n, 0.0);
  area.assign(n, 0.0);
  frames = 0;
}

void Fields::add_frame(const Particles& p, const Intruder& in) {
  const double x0 = in.x - 0.5 * window, y0 = in.y - 0.5 * window, inv = cells / window;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double cx = (p.x[i] - x0) * inv, cy = (p.y[i] - y0) * inv;
    if (cx < 0.0 || cy < 0.0 || cx >= cells || cy >= cells) continue;
    const std::size_t k = static_cast<std::size_t>(cy) * cells + static_cast<std::size_t>(cx);
    count[k] += 1.0;
    vx[k] += p.vx[i] - in.vx;
    vy[k] += p.vy[i] - in.vy;
    area[k] += std::numbers::pi * p.radius[i] * p.radius[i];
  }
  ++frames;
}

Frame capture(const Particles& p, const Intruder& in, double time, std::int64_t step) {
  Frame f;
  f.time = time;
  f.step = step;
  f.intruder_x = in.x;
  f.intruder_y = in.y;
  const std::size_t n = p.size();
  for (auto* v : {&f.x, &f.y, &f.vx, &f.vy, &f.radius, &f.omega}) v->resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t k = p.id[i];
    f.x[k] = p.x[i];
    f.y[k] = p.y[i];
    f.vx[k] = p.vx[i];
    f.vy[k] = p.vy[i];
    f.radius[k] = p.radius[i];
    f.omega[k] = p.omega[i];
  }
  return f;
}

}  // namespace gd::replica
