#pragma once
// graindrag sweep / status / aggregate: main.cpp registers them on its command line, they run from here.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <optional>
#include <string>

namespace gd::app {

class SweepCommands {
 public:
  explicit SweepCommands(CLI::App& app);  // adds the three subcommands
  SweepCommands(const SweepCommands&) = delete;
  SweepCommands& operator=(const SweepCommands&) = delete;
  // The exit status of the one of them that was parsed, or nullopt when another subcommand was.
  std::optional<int> run() const;

  struct SweepArgs {
    std::filesystem::path config, dir;
    std::size_t threads = 0;  // 0: every core
    std::string shard = "0/1";
    bool retry_failed = false, dry_run = false, no_run = false;
    std::filesystem::path results_from;  // adopt the results found there (sweep/adopt.hpp)
  };

 private:
  SweepArgs sweep_args_;
  std::filesystem::path dir_;  // of status and aggregate
  CLI::App *sweep_, *status_, *aggregate_;
};

int sweep_command(const SweepCommands::SweepArgs& args);
int status_command(const std::filesystem::path& dir);
int aggregate_command(const std::filesystem::path& dir);

}  // namespace gd::app
