#pragma once
// graindrag settle / run: one replica from a config file.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace gd::app {

struct ReplicaArgs {
  std::filesystem::path config;
  std::vector<std::string> sets;
  std::filesystem::path out;
  std::optional<std::filesystem::path> bed;         // run: start from this settled bed; settle: settle these grains
  std::optional<std::filesystem::path> checkpoint;  // run: checkpoint file, resumed from if present
  int threads = 1;
};

int settle_command(const ReplicaArgs& args);
int run_command(const ReplicaArgs& args);
int print_config_command(const ReplicaArgs& args);

}  // namespace gd::app
