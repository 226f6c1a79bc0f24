#pragma once
// The live display of a running sweep on stderr: replicas done / running / pending / failed, what each
// running job is doing, particle-steps per second and an ETA. On a terminal one line is redrawn in place
// twice a second; otherwise (a log file, a batch job) the same line is printed every 10 s. Events (a bed
// settled, a replica done or failed) are printed as they happen in both cases.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <thread>

#include "replica/replica.hpp"

namespace gd::sweep {

class Monitor {
 public:
  // scope: replicas this process may run; done, failed: of those, already finished before it started;
  // work: the particle-steps it expects to compute (an estimate: settling times are not known in advance).
  Monitor(std::size_t scope, std::size_t done, std::size_t failed, double work);
  Monitor(const Monitor&) = delete;
  Monitor& operator=(const Monitor&) = delete;
  ~Monitor();

  // A job is one bed being settled or one replica being dragged; steps from first_step to expected_steps.
  int begin(const std::string& id, replica::Phase phase, std::uint64_t grains, std::uint64_t first_step,
            std::uint64_t expected_steps);
  replica::ProgressFn progress(int job);
  enum class End { Settled, Completed, Failed };
  void end(int job, End how, const std::string& message);
  // Replicas that will not run: failed without starting (their bed failed), or running in another process.
  void failed_unstarted(std::size_t replicas, double work, const std::string& message);
  void elsewhere(std::size_t replicas, double work);

  struct Totals {
    double particle_steps = 0, wall_seconds = 0;
    std::size_t completed = 0, failed = 0;  // by this process
  };
  Totals totals() const;

 private:
  struct Job {
    std::string id;
    replica::Phase phase;
    std::uint64_t grains, expected, steps;
  };
  std::string status_line() const;  // mutex_ held
  void draw();                      // mutex_ held
  void event(const std::string& line);
  void display_loop();

  const std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  const bool tty_;
  const std::size_t scope_, done_before_, failed_before_;
  double work_;  // still to do, estimated; less what has been done
  mutable std::mutex mutex_;
  std::map<int, Job> jobs_;
  int next_job_ = 0;
  std::size_t elsewhere_ = 0;
  Totals totals_;
  bool drawn_ = false, stop_ = false;
  std::condition_variable wake_;
  std::thread display_;
};

// "45s", "12m05s", "3h20m"; "?" when negative (unknown).
std::string duration_text(double seconds);

}  // namespace gd::sweep
