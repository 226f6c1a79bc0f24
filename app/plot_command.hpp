#pragma once
// graindrag plot: the pictures of a replica result or a sweep directory, drawn by the Python package shipped in
// python/graindrag (Debian's matplotlib underneath).
#include <string>

namespace gd::app {

struct PlotArgs {
  std::string path, out, format = "png", color_by = "species";
};

// Replaces the process with Debian's python3 running graindrag.plot; returns only if that fails.
int plot_command(const PlotArgs& a);

}  // namespace gd::app
