#include "sweep/monitor.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace gd::sweep {

using namespace gd::replica;  // the replica this file reads, writes or runs

using Clock = std::chrono::steady_clock;

std::string duration_text(double s) {
  if (s < 0 || !std::isfinite(s)) return "?";
  if (s < 60) return fmt::format("{:.0f}s", s);
  if (s < 3600) return fmt::format("{:.0f}m{:02.0f}s", std::floor(s / 60), std::floor(std::fmod(s, 60)));
  return fmt::format("{:.0f}h{:02.0f}m", std::floor(s / 3600), std::floor(std::fmod(s, 3600) / 60));
}

Monitor::Monitor(std::size_t scope, std::size_t done, std::size_t failed, double work)
    : tty_(::isatty(STDERR_FILENO)), scope_(scope), done_before_(done), failed_before_(failed), work_(work) {
  display_ = std::thread([this] { display_loop(); });
}

Monitor::~Monitor() {
  {
    const std::lock_guard<std::mutex> hold(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  display_.join();
  if (drawn_) std::fputs("\r\033[K", stderr);
}

int Monitor::begin(const std::string& id, Phase phase, std::uint64_t grains, std::uint64_t first,
                   std::uint64_t expected) {
  const std::lock_guard<std::mutex> hold(mutex_);
  jobs_[next_job_] = {id, phase, grains, std::max(expected, first), first};
  return next_job_++;
}

ProgressFn Monitor::progress(int job) {
  return [this, job](const Progress& p) {
    const std::lock_guard<std::mutex> hold(mutex_);
    Job& j = jobs_.at(job);
    const double done = static_cast<double>(p.steps - j.steps) * static_cast<double>(j.grains);
    totals_.particle_steps += done;
    work_ -= done;
    j.steps = p.steps;
  };
}

void Monitor::end(int job, End how, const std::string& message) {
  {
    const std::lock_guard<std::mutex> hold(mutex_);
    const Job& j = jobs_.at(job);
    // What the estimate expected of this job and it did not do (a bed that settled early, a failure).
    if (j.expected > j.steps) work_ -= static_cast<double>(j.expected - j.steps) * static_cast<double>(j.grains);
    if (how == End::Completed) ++totals_.completed;
    if (how == End::Failed && j.phase == Phase::Drag) ++totals_.failed;
    jobs_.erase(job);
  }
  event(message);
}

void Monitor::failed_unstarted(std::size_t replicas, double work, const std::string& message) {
  {
    const std::lock_guard<std::mutex> hold(mutex_);
    totals_.failed += replicas;
    work_ -= work;
  }
  event(message);
}

void Monitor::elsewhere(std::size_t replicas, double work) {
  const std::lock_guard<std::mutex> hold(mutex_);
  elsewhere_ += replicas;
  work_ -= work;
}

Monitor::Totals Monitor::totals() const {
  const std::lock_guard<std::mutex> hold(mutex_);
  Totals t = totals_;
  t.wall_seconds = std::chrono::duration<double>(Clock::now() - start_).count();
  return t;
}

std::string Monitor::status_line() const {
  const double wall = std::chrono::duration<double>(Clock::now() - start_).count();
  const double rate = wall > 0 ? totals_.particle_steps / wall : 0.0;
  std::size_t running = 0;
  for (const auto& [_, j] : jobs_) running += j.phase == Phase::Drag;
  const std::size_t done = done_before_ + totals_.completed, failed = failed_before_ + totals_.failed;
  const std::size_t pending = scope_ - std::min(scope_, done + failed + running + elsewhere_);
  std::string line = fmt::format("sweep {}/{} done, {} running, {} pending", done, scope_, running, pending);
  if (failed) line += fmt::format(", {} failed", failed);
  if (elsewhere_) line += fmt::format(", {} in other processes", elsewhere_);
  std::string jobs;
  int shown = 0;
  for (const auto& [_, j] : jobs_) {
    if (shown++ == 4) {
      jobs += fmt::format(", +{}", jobs_.size() - 4);
      break;
    }
    jobs += jobs.empty() ? "" : ", ";
    if (j.phase == Phase::Settle)
      jobs += fmt::format("{} settling {}/~{} steps", j.id, j.steps, j.expected);
    else
      jobs +=
          fmt::format("{} drag {:.0f}%", j.id, 100.0 * static_cast<double>(j.steps) / static_cast<double>(j.expected));
  }
  if (!jobs.empty()) line += " | " + jobs;
  line += fmt::format(" | {:.1f} M particle-steps/s | ETA {}", rate * 1e-6,
                      duration_text(rate > 0 ? std::max(0.0, work_) / rate : -1.0));
  return line;
}

void Monitor::draw() {
  if (tty_) {
    std::fprintf(stderr, "\r\033[K%s", status_line().c_str());
    drawn_ = true;
  } else {
    std::fprintf(stderr, "%s\n", status_line().c_str());
  }
  std::fflush(stderr);
}

void Monitor::event(const std::string& line) {
  const std::lock_guard<std::mutex> hold(mutex_);
  if (tty_) {
    std::fprintf(stderr, "\r\033[K%s\n", line.c_str());
    draw();
  } else {
    std::fprintf(stderr, "%s\n", line.c_str());
    std::fflush(stderr);
  }
}

void Monitor::display_loop() {
  const auto period = tty_ ? std::chrono::milliseconds(500) : std::chrono::milliseconds(10000);
  std::unique_lock<std::mutex> hold(mutex_);
  while (!wake_.wait_for(hold, period, [this] { return stop_; })) draw();
}

}  // namespace gd::sweep
