#include "progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

#include <fmt/format.h>

namespace gd::app {

std::string format_duration(double s) {
  if (s < 0) return "?";
  if (s < 60) return fmt::format("{:.0f}s", s);
  if (s < 3600) return fmt::format("{:.0f}m{:02.0f}s", std::floor(s / 60), std::fmod(s, 60));
  return fmt::format("{:.0f}h{:02.0f}m", std::floor(s / 3600), std::floor(std::fmod(s, 3600) / 60));
}

ProgressPrinter::ProgressPrinter(std::string label) : label_(std::move(label)), tty_(isatty(STDERR_FILENO)) {}

void ProgressPrinter::operator()(const Progress& p) {
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  if (since < (tty_ ? 0.25 : 10.0)) return;
  last_ = now;
  std::string line;
  if (p.phase == Phase::Settle)
    line = fmt::format("{} settle  t = {:.3f} s  KE {:.2g} J/grain  median {:.2g} m/s  max {:.2g} m/s  "
                       "{:.1f} M particle-steps/s",
                       label_, p.time, p.ke_per_grain, p.median_speed, p.max_speed, p.particle_steps_per_second * 1e-6);
  else
    line = fmt::format("{} drag  t = {:.3f} s  x = {:.1f} cm  {:.1f} M particle-steps/s  ETA {}", label_, p.time,
                       p.displacement * 100, p.particle_steps_per_second * 1e-6, format_duration(p.eta_seconds));
  if (tty_) {
    std::fprintf(stderr, "\r\033[K%s", line.c_str());
    drawn_ = true;
  } else {
    std::fprintf(stderr, "%s\n", line.c_str());
  }
  std::fflush(stderr);
}

void ProgressPrinter::finish() {
  if (drawn_) std::fprintf(stderr, "\r\033[K");
  drawn_ = false;
}

}  // namespace gd::app
