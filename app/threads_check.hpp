#pragma once
// The check of every --threads option: CLI11's own range check prints "Value 0 not in range 0.000000 to
// 1.79e308"; this one says what is allowed.
#include <CLI/CLI.hpp>

#include <string>

namespace gd::app {

inline CLI::Validator threads_check() {
  return CLI::Validator(
      [](std::string& v) {
        int n = 0;
        return CLI::detail::lexical_cast(v, n) && n >= 1 && n <= 4096
                   ? std::string{}
                   : "--threads must be a whole number from 1 to 4096, not '" + v + "'";
      },
      "1..4096");
}

}  // namespace gd::app
