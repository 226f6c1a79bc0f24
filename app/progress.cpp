#include "app/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

#include <fmt/format.h>

#include "sweep/monitor.hpp"

namespace gd::app {

using namespace gd::replica;  // the replica this file reads, writes or runs

ProgressPrinter::ProgressPrinter(std::string label) : label_(std::move(label)), tty_(isatty(STDERR_FILENO)) {}

void ProgressPrinter::operator()(const Progress& p) {
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  if (since < (tty_ ? 0.25 : 10.0)) return;
  last_ = now;
  std::string line;
  if (p.phase == Phase::Settle)
    line = fmt::format("{} settle  t = {:.3f} s  {}{:.1f} M particle-steps/s", label_, p.time,
                       p.checked ? fmt::format("KE {:.2g} J/grain  median {:.2g} m/s  max {:.2g} m/s  ", p.ke_per_grain,
                                               p.median_speed, p.max_speed)
                                 : "",
                       p.particle_steps_per_second * 1e-6);
  else
    line = fmt::format("{} drag  t = {:.3f} s  x = {:.1f} cm  {:.1f} M particle-steps/s  ETA {}", label_, p.time,
                       p.displacement * 100, p.particle_steps_per_second * 1e-6, sweep::duration_text(p.eta_seconds));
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
