#pragma once
// A sweep file: a base config and the replicas made from it.
//
//   base = "default.toml"                 # relative to the sweep file, or absolute
//   [axes]                                # each key: a non-empty list of distinct values, one per replica
//   "drag.speed" = [0.618, 2.06]          # (for an array-of-reals key, a list of arrays)
//   seed = [1, 2, 3, 4, 5]
//   [set]                                 # fixed for every replica
//   "bed.grains" = 2000
//
// Keys in [axes] and [set] are written as in a config file (quoted dotted keys, dotted keys or tables) and
// validated as they are. Nothing else may appear at the top level, and no key may be in both tables.
//
// Order of replicas: the cartesian product of the axes, axes taken in schema order, the last axis varying
// fastest (nested loops, outermost = first axis in the schema), each axis's values in the file's order.
// Replica i's value on axis k is therefore values_k[(i / (n_{k+1} ... n_last)) % n_k].
#include <cstddef>
#include <filesystem>
#include <string_view>
#include <vector>

#include "config.hpp"
#include "schema.hpp"

namespace gd::cfg {

struct Axis {
  std::string key;
  std::vector<Value> values;
};

class Sweep {
 public:
  const std::filesystem::path& base() const { return base_; }  // resolved path of the base config
  const Config& base_config() const { return base_config_; }   // the base file alone
  const std::vector<Override>& set() const { return set_; }    // schema order
  const std::vector<Axis>& axes() const { return axes_; }      // schema order

  std::size_t size() const;  // number of replicas: the product of the axis lengths (1 without axes)
  // What replica i changes from the base file: [set] and its axis values, in schema order. Applied to the
  // base as --set would, they give config(i). std::out_of_range for i >= size().
  std::vector<Override> overrides(std::size_t i) const;
  Config config(std::size_t i) const;
  std::vector<std::vector<Override>> expand() const;  // overrides(i) for every i

 private:
  friend Sweep parse_sweep(const Schema&, std::string_view, const std::filesystem::path&);
  Sweep(std::filesystem::path base, Config base_config)
      : base_(std::move(base)), base_config_(std::move(base_config)) {}

  std::filesystem::path base_;
  Config base_config_;
  std::vector<Override> set_;
  std::vector<Axis> axes_;
};

// toml is the text of a sweep file that lives at file: file names errors and anchors a relative base.
Sweep parse_sweep(const Schema& schema, std::string_view toml, const std::filesystem::path& file);
Sweep load_sweep(const Schema& schema, const std::filesystem::path& file);

}  // namespace gd::cfg
