#include "sweep/plan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <map>
#include <set>

#include "config/error.hpp"
#include "config/load.hpp"
#include "config/value.hpp"
#include "replica/key_names.hpp"
#include "replica/schema.hpp"
#include "sweep/text.hpp"

namespace gd::sweep {

using namespace gd::replica;  // the replica this file reads, writes or runs

namespace {

std::string numbered(char prefix, std::size_t i, std::size_t count) {
  const int width = std::max<int>(4, static_cast<int>(std::to_string(count ? count - 1 : 0).size()));
  return fmt::format("{}{:0{}}", prefix, i, width);
}

// The replica's own values of its grid's axes, as an error message names them.
std::string axis_values(const cfg::Sweep& sweep, std::size_t i) {
  const auto [grid, k] = sweep.locate(i);
  std::string out;
  for (const cfg::Override& o : grid.overrides(k)) {
    const auto on_axis = [&](const cfg::Axis& a) { return a.key == o.key; };
    if (!std::any_of(grid.axes().begin(), grid.axes().end(), on_axis)) continue;
    out += (out.empty() ? "" : ", ") + o.key + " = " + cfg::to_toml(o.value);
  }
  return out;
}

std::string joined_values(const cfg::Config& c, const std::vector<std::string>& keys) {
  std::string out;
  for (const std::string& k : keys) out += cfg::to_toml(c.value(k)) + '\n';
  return out;
}

}  // namespace

bool computed_with(const cfg::Schema& schema, const std::string& stored_toml, const PlannedReplica& r) {
  try {
    return config_hash(cfg::parse_stored(schema, stored_toml, r.id).to_toml()) == r.config_hash;
  } catch (const cfg::Error&) {
    return false;
  }
}

// FNV-1a: enough to tell configs apart (the manifest keeps the axis values too), the same on every machine.
std::string config_hash(std::string_view bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return fmt::format("{:016x}", h);
}

Plan make_plan(const cfg::Sweep& sweep, std::string_view source) {
  const cfg::Grid& first = sweep.grids().front();
  cfg::Config common = first.base_config();
  for (const cfg::Override& o : first.set()) common.set(o.key, o.value, source);
  Plan plan{{}, {}, std::move(common)};
  PlanTable& t = plan.table;
  const std::size_t n = sweep.size();
  std::vector<ReplicaSpec> specs;
  for (std::size_t i = 0; i < n; ++i) {
    plan.configs.push_back(sweep.config(i));
    const std::string where = fmt::format("{}, replica {} ({})", source, numbered('r', i, n), axis_values(sweep, i));
    specs.push_back(to_spec(plan.configs.back(), sweep.size() == 1 ? std::string(source) : where));
  }

  const cfg::Schema& schema = replica_schema();
  for (const cfg::KeySpec& k : schema.keys()) {
    // Keys every results table has as columns; the others become columns only when they vary.
    if (k.key == key::seed || k.key == key::shape || k.key == key::speed || k.key == key::depth) continue;
    const auto differs = [&](const cfg::Config& c) { return !(c.value(k.key) == plan.configs.front().value(k.key)); };
    if (std::any_of(plan.configs.begin(), plan.configs.end(), differs)) t.extra_keys.push_back(k.key);
  }
  std::vector<std::string> cell_keys{std::string(key::shape), std::string(key::speed), std::string(key::depth)};
  cell_keys.insert(cell_keys.end(), t.extra_keys.begin(), t.extra_keys.end());

  std::map<std::string, std::size_t> beds, cells;
  std::set<std::string> shared_beds;
  for (std::size_t i = 0; i < n; ++i) {
    const cfg::Config& c = plan.configs[i];
    const ReplicaSpec& s = specs[i];
    PlannedReplica r;
    r.id = numbered('r', i, n);
    r.config_hash = config_hash(c.to_toml());
    r.grains = s.bed.grains;
    r.drag_steps = s.drag_steps();
    r.seed = static_cast<std::int64_t>(s.seed);
    r.shape = shape_name(s.shape);
    r.speed = s.drag.speed;
    r.depth = s.depth;
    r.froude = s.froude();
    for (const std::string& k : t.extra_keys) r.extras.push_back(cfg::to_toml(c.value(k)));

    const auto [bed, new_bed] = beds.try_emplace(bed_text(c), t.beds.size());
    if (new_bed) {
      const std::uint64_t steps =
          !s.shared_bed ? s.settle_steps_estimate()
                        : s.resettle_steps_estimate() +
                              (shared_beds.insert(bed_text(c, true)).second ? s.settle_steps_estimate() : 0);
      t.beds.push_back({"", i, {}, s.bed.grains, steps});
    }
    r.bed = bed->second;
    t.beds[r.bed].replicas.push_back(i);
    r.cell = cells.try_emplace(joined_values(c, cell_keys), cells.size()).first->second;
    t.replicas.push_back(std::move(r));
  }
  for (std::size_t b = 0; b < t.beds.size(); ++b) t.beds[b].id = numbered('b', b, t.beds.size());
  t.cells = cells.size();
  return plan;
}

std::string describe(const PlanTable& t, std::size_t i) {
  const PlannedReplica& r = t.replicas[i];
  std::string out = fmt::format("{} (seed {}, {}, V = {} m/s, D = {} m", r.id, r.seed, r.shape, real_text(r.speed),
                                real_text(r.depth));
  for (std::size_t k = 0; k < t.extra_keys.size(); ++k) out += ", " + t.extra_keys[k] + " = " + r.extras[k];
  return out + ")";
}

Shard parse_shard(std::string_view text) {
  const auto bad = [&](const std::string& why) { return cfg::Error("--shard", "", fmt::format("{}: {}", text, why)); };
  const auto slash = text.find('/');
  if (slash == std::string_view::npos) throw bad("expected I/N, e.g. --shard 0/4");
  Shard s;
  const auto number = [&](std::string_view part, std::size_t& out) {
    const auto r = std::from_chars(part.data(), part.data() + part.size(), out);
    if (part.empty() || r.ec != std::errc{} || r.ptr != part.data() + part.size())
      throw bad("expected two whole numbers I/N, e.g. --shard 0/4");
  };
  number(text.substr(0, slash), s.index);
  number(text.substr(slash + 1), s.count);
  if (s.count == 0) throw bad("N must be at least 1");
  if (s.index >= s.count) throw bad(fmt::format("I counts from 0 and must be below N = {}", s.count));
  return s;
}

}  // namespace gd::sweep
