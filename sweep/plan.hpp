#pragma once
// The plan of a sweep, decided before anything runs: its replicas in the sweep file's order, the settled
// beds they share, and the rows of the results table. The same sweep gives the same plan on every machine.
//
// Replicas that agree on every bed-deciding key (replica/schema.hpp: all but the drag and its measurements)
// share one bed, settled once from the config of the first of them. Replicas that differ only in their seed
// share one cell, one row of the results table.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "config/config.hpp"
#include "config/schema.hpp"
#include "config/sweep_file.hpp"

namespace gd::sweep {

struct PlannedReplica {
  std::string id;           // "r0007": its position in the plan
  std::size_t bed = 0;      // index into PlanTable::beds
  std::size_t cell = 0;     // row of the results table
  std::string config_hash;  // of the resolved config's canonical TOML
  std::uint64_t grains = 0, drag_steps = 0;
  std::int64_t seed = 0;
  std::string shape;
  double speed = 0, depth = 0, froude = 0;  // m/s, m (nominal, as configured), V^2/(g d_I)
  std::vector<std::string> extras;          // canonical TOML values of PlanTable::extra_keys
  std::uint64_t drag_particle_steps() const { return grains * drag_steps; }
};

struct PlannedBed {
  std::string id;                     // "b0003"
  std::size_t first = 0;              // the replica whose config settles it
  std::vector<std::size_t> replicas;  // every replica that starts from it, in plan order
  std::uint64_t grains = 0;
  // An estimate, for plans and ETAs (ReplicaSpec::settle_steps_estimate): with bed.shared, the settling again
  // around the intruder, plus the shared bed's own for the first bed that uses it.
  std::uint64_t settle_steps = 0;
};

// The plan as the manifest records it: everything but the configs themselves.
struct PlanTable {
  // Keys other than seed, shape, speed and depth whose value differs between replicas (schema order):
  // they tell cells apart and become columns of the results table.
  std::vector<std::string> extra_keys;
  std::vector<PlannedBed> beds;
  std::vector<PlannedReplica> replicas;
  std::size_t cells = 0;
};

struct Plan {
  PlanTable table;
  std::vector<cfg::Config> configs;  // resolved, one per replica
  cfg::Config common;                // what the (first) grid starts from: its base file with [set] applied
};

// Resolves and validates every replica as a single run would (cfg::Error naming `source`, the replica's axis
// values, the key and what is allowed).
Plan make_plan(const cfg::Sweep& sweep, std::string_view source);

// The hash the manifest keeps of a replica's resolved config (its canonical TOML): 16 hex digits.
std::string config_hash(std::string_view canonical_toml);

// Whether a result whose file stores `stored_toml` was computed with replica r's config: the stored text resolved
// again by today's schema hashes to r's. So a key added since the result was made comes in at its default, which
// is the behaviour the code had without it (the rule for adding keys, docs/config.md), and the result still
// counts; a key the schema no longer knows, or a value it refuses, does not.
bool computed_with(const cfg::Schema& schema, const std::string& stored_toml, const PlannedReplica& r);

// "r0003 (seed 2, circle, V = 1.03 m/s, D = 0.045 m)", for messages.
std::string describe(const PlanTable& table, std::size_t replica);

// A deterministic slice of the plan for one of several processes: whole beds, bed k to shard k % count, so
// that no bed is settled by two shards and the work is spread evenly.
struct Shard {
  std::size_t index = 0, count = 1;
  bool has_bed(std::size_t bed) const { return bed % count == index; }
};
// "I/N" with 0 <= I < N (Slurm's array index: --shard $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT).
Shard parse_shard(std::string_view text);

}  // namespace gd::sweep
