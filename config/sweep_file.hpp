#pragma once
// A sweep file: one grid of replicas made from a base config, or several grids one after another.
//
//   base = "default.toml"                 # relative to the sweep file, or absolute
//   [axes]                                # each key: a non-empty list of distinct values, one per replica
//   "drag.speed" = [0.618, 2.06]          # (for an array-of-reals key, a list of arrays)
//   seed = [1, 2, 3, 4, 5]
//   [set]                                 # fixed for every replica
//   "bed.grains" = 2000
//
// or, for replicas that no single grid holds (the paper's speed studies on one bed, its depth studies on
// another), a list of such grids, each with its own base:
//
//   [[grid]]
//   base = "default.toml"
//   grid.axes / grid.set as above, written [grid.axes] and [grid.set] after each [[grid]]
//
// or a variant of another sweep file, the same replicas with a config file applied after each grid's base (and
// before its set and axes), e.g. a preset at the paper's full fidelity whatever the defaults are:
//
//   of = "sweep-paper-figures.toml"      # the sweep varied (not itself a variant)
//   with = "fidelity.toml"               # relative to this file, or absolute
//
// Keys in axes and set are written as in a config file (quoted dotted keys, dotted keys or tables) and
// validated as they are. Nothing else may appear at the top level (or in a grid), and no key may be in both
// axes and set.
//
// Order of replicas: grid after grid in the file's order; within a grid the cartesian product of the axes,
// axes taken in schema order, the last axis varying fastest (nested loops, outermost = first axis in the
// schema), each axis's values in the file's order. Replica i's value on axis k of its grid is therefore
// values_k[(i / (n_{k+1} ... n_last)) % n_k], i counted from the grid's first replica.
#include <cstddef>
#include <filesystem>
#include <string_view>
#include <utility>
#include <vector>

#include "config/config.hpp"
#include "config/schema.hpp"

namespace gd::cfg {

struct Axis {
  std::string key;
  std::vector<Value> values;
};

class Sweep;

// One grid: a base config, fixed overrides, and axes whose product is the grid's replicas.
class Grid {
 public:
  // Resolved paths of the base config and, in a variant, the file applied after it.
  const std::vector<std::filesystem::path>& bases() const { return bases_; }
  const Config& base_config() const { return base_config_; }  // those files alone, without set and axes
  const std::vector<Override>& set() const { return set_; }     // schema order
  const std::vector<Axis>& axes() const { return axes_; }       // schema order

  std::size_t size() const;  // the product of the axis lengths (1 without axes)
  // What replica i of this grid changes from its base file: set and its axis values, in schema order.
  std::vector<Override> overrides(std::size_t i) const;

 private:
  friend Sweep parse_sweep(const Schema&, std::string_view, const std::filesystem::path&);
  Grid(std::vector<std::filesystem::path> bases, Config base_config, std::vector<Override> set, std::vector<Axis> axes)
      : bases_(std::move(bases)), base_config_(std::move(base_config)), set_(std::move(set)), axes_(std::move(axes)) {}

  std::vector<std::filesystem::path> bases_;
  Config base_config_;
  std::vector<Override> set_;
  std::vector<Axis> axes_;
};

class Sweep {
 public:
  const std::vector<Grid>& grids() const { return grids_; }

  std::size_t size() const;  // number of replicas: the sum over the grids
  // Replica i as (its grid, its index in the grid). std::out_of_range for i >= size().
  std::pair<const Grid&, std::size_t> locate(std::size_t i) const;
  // What replica i changes from its grid's base file, in schema order; applied to that base as --set would,
  // they give config(i).
  std::vector<Override> overrides(std::size_t i) const;
  Config config(std::size_t i) const;

 private:
  friend Sweep parse_sweep(const Schema&, std::string_view, const std::filesystem::path&);
  std::vector<Grid> grids_;
};

// toml is the text of a sweep file that lives at file: file names errors and anchors a relative base.
Sweep parse_sweep(const Schema& schema, std::string_view toml, const std::filesystem::path& file);
Sweep load_sweep(const Schema& schema, const std::filesystem::path& file);

}  // namespace gd::cfg
