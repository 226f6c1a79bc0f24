#pragma once
// graindrag export-lammps: a bed, or a snapshot frame of a result, as a LAMMPS data file and input deck.
#include <filesystem>
#include <optional>

namespace gd::app {

struct ExportLammpsArgs {
  std::filesystem::path file;          // a bed (graindrag settle) or a result (graindrag run) with snapshots
  std::filesystem::path out;           // directory for NAME.data and NAME.in
  std::optional<std::size_t> frame;    // a result: which snapshot frame (0-based)
};

int export_lammps_command(const ExportLammpsArgs& args);

}  // namespace gd::app
