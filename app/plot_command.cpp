#include "app/plot_command.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "app/exit_codes.hpp"

namespace gd::app {

int plot_command(const PlotArgs& a) {
  // The package next to the sources this binary was built from, ahead of anything on PYTHONPATH.
  std::string path = GRAINDRAG_PYTHON_DIR;
  if (const char* old = std::getenv("PYTHONPATH"); old && *old) path += std::string(":") + old;
  setenv("PYTHONPATH", path.c_str(), 1);
  const char* python = "/usr/bin/python3";
  std::vector<std::string> args{python, "-m", "graindrag.plot", a.path, "--out", a.out, "--format", a.format,
                                "--color-by", a.color_by};
  std::vector<char*> argv;
  for (std::string& s : args) argv.push_back(s.data());
  argv.push_back(nullptr);
  execv(python, argv.data());
  std::fprintf(stderr, "graindrag plot: cannot run %s: %s (it comes with scripts/setup.sh)\n", python,
               std::strerror(errno));
  return kFailed;
}

}  // namespace gd::app
