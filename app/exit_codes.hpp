#pragma once
// The exit statuses of graindrag, one meaning each (README, "Exit status").
namespace gd::app {
inline constexpr int kOk = 0;
inline constexpr int kFailed = 1;     // an I/O or other error
inline constexpr int kBadInput = 2;   // config, command line, bed or checkpoint that does not fit
inline constexpr int kBlowUp = 3;     // numerical blow-up
inline constexpr int kNoRest = 4;     // the bed did not settle within settle.max_time
}  // namespace gd::app
