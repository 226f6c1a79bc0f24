#pragma once
// Progress of a running replica on stderr: one line redrawn in place on a terminal, plain log lines
// (at most one every 10 s) otherwise.
#include <chrono>
#include <string>

#include "replica/replica.hpp"

namespace gd::app {

class ProgressPrinter {
 public:
  explicit ProgressPrinter(std::string label);
  void operator()(const replica::Progress& p);
  void finish();  // ends the in-place line

 private:
  std::string label_;
  bool tty_;
  std::chrono::steady_clock::time_point last_{};
  bool drawn_ = false;
};

}  // namespace gd::app
