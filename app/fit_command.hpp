#pragma once
// graindrag fit TABLE: a weighted polynomial fit of one column against another over the rows that match, as one
// JSON line (the paper's quadratic fits of drag against V, linear fits against D).
#include <string>
#include <vector>

namespace gd::app {

struct FitArgs {
  std::string table, x, y, sigma;
  int degree = 1;
  std::vector<std::string> where;  // column=value
};

int fit_command(const FitArgs& a);

}  // namespace gd::app
