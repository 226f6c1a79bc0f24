#pragma once
// The names, units and kinds of the values a replica result and a sweep's table hold (docs/results.md): what
// Replica::summary() and store/ write, what sweep/aggregate.cpp reads back, in one place. Units are in H5MD's
// notation (its units module: factors separated by spaces, signed integer powers, "1" for a pure number).
#include <array>
#include <cstdint>
#include <string_view>

namespace gd::replica::result {

enum class Kind : std::uint8_t {
  real,   // float64
  count,  // an integer: stored as uint64
};

struct Field {
  std::string_view name;
  std::string_view unit;
  Kind kind = Kind::real;
};

// The groups of a replica's result file (docs/results.md); /profiles and /fields also name the groups of a
// sweep's cells in results.h5.
namespace group {
inline constexpr std::string_view summary = "summary";
inline constexpr std::string_view settle = "settle";
inline constexpr std::string_view timeseries = "timeseries";
inline constexpr std::string_view observables = "observables";
inline constexpr std::string_view profiles = "profiles";
inline constexpr std::string_view fields = "fields";
}  // namespace group

// The time series' columns, in the order of TimeSeries::Column: /timeseries/<name>, and /summary's <name>_mean,
// <name>_sem over the averaging window.
inline constexpr std::array<Field, 13> kSeries{{{"time", "s"},
                                                {"x", "m"},
                                                {"drag", "N"},
                                                {"lift", "N"},
                                                {"lift_top", "N"},
                                                {"lift_bottom", "N"},
                                                {"lift_flat", "N"},
                                                {"torque", "N m"},
                                                {"contacts", "1"},
                                                {"contacts_top", "1"},
                                                {"contacts_bottom", "1"},
                                                {"contacts_flat", "1"},
                                                {"awake_fraction", "1"}}};

// /summary, after the time series' means and standard errors.
namespace summary {
inline constexpr Field speed{"speed", "m s-1"};
inline constexpr Field froude{"froude", "1"};
inline constexpr Field surface_height{"surface_height", "m"};
inline constexpr Field intruder_height{"intruder_height", "m"};
inline constexpr Field depth{"depth", "m"};  // below the measured surface
inline constexpr Field depth_nominal{"depth_nominal", "m"};
inline constexpr Field window_start{"window_start", "m"};
inline constexpr Field window_end{"window_end", "m"};
inline constexpr Field window_samples{"window_samples", "1", Kind::count};
inline constexpr Field grains{"grains", "1", Kind::count};
inline constexpr Field steps{"steps", "1", Kind::count};
inline constexpr Field particle_steps{"particle_steps", "1", Kind::count};
inline constexpr Field wall_seconds{"wall_seconds", "s"};
inline constexpr Field settle_time{"settle_time", "s"};
inline constexpr Field seed{"seed", "1", Kind::count};
inline constexpr std::string_view shape = "shape";  // text
}  // namespace summary

// /settle (beds, checkpoints and results).
namespace settle {
inline constexpr Field time{"time", "s"};
inline constexpr Field ke_per_grain{"ke_per_grain", "J"};
inline constexpr Field median_speed{"median_speed", "m s-1"};
inline constexpr Field max_speed{"max_speed", "m s-1"};
inline constexpr Field surface_height{"surface_height", "m"};
inline constexpr Field steps{"steps", "1", Kind::count};
inline constexpr Field wall_seconds{"wall_seconds", "s"};
// A shared bed's (bed.shared), once its intruder is placed: only then are these written.
inline constexpr Field grains_removed{"grains_removed", "1", Kind::count};
inline constexpr Field relax_time{"relax_time", "s"};
inline constexpr Field relax_steps{"relax_steps", "1", Kind::count};
inline constexpr Field relax_wall_seconds{"relax_wall_seconds", "s"};
}  // namespace settle

// /profiles: per bin of phi, means per step over the window.
namespace profiles {
inline constexpr Field phi{"phi", "rad"};
inline constexpr Field phi_edges{"phi_edges", "rad"};
inline constexpr Field lift{"lift", "N"};
inline constexpr Field drag{"drag", "N"};
inline constexpr Field contacts{"contacts", "1"};
inline constexpr Field steps{"steps", "1", Kind::count};  // attribute
}  // namespace profiles

// /fields: [y][x] maps in the intruder's frame, time averages over the field frames.
namespace fields {
inline constexpr Field x{"x", "m"};
inline constexpr Field y{"y", "m"};
inline constexpr Field number_density{"number_density", "m-2"};
inline constexpr Field packing_fraction{"packing_fraction", "1"};
inline constexpr Field vx{"vx", "m s-1"};
inline constexpr Field vy{"vy", "m s-1"};
inline constexpr Field count{"count", "1", Kind::count};  // grain samples per cell (a mean over seeds in a table)
inline constexpr Field frames{"frames", "1", Kind::count};  // attribute
}  // namespace fields

// A sweep's table (results.csv, results.h5 /table), besides the config's extra keys and the quantities below.
namespace table {
inline constexpr std::string_view shape = "shape";  // text
inline constexpr Field speed{"speed", "m s-1"};
inline constexpr Field depth{"depth", "m"};  // as configured
inline constexpr Field froude{"froude", "1"};
inline constexpr Field runs{"runs", "1", Kind::count};
inline constexpr Field planned{"planned", "1", Kind::count};
inline constexpr Field failed{"failed", "1", Kind::count};
inline constexpr std::string_view complete = "complete";  // a boolean
}  // namespace table

// The table's quantities: <column>_mean and <column>_sem over the seeds of one /summary value of each result.
struct Quantity {
  std::string_view column;
  Field source;
};
inline constexpr std::array<Quantity, 9> kTableQuantities{{{"drag", {"drag_mean", "N"}},
                                                           {"lift", {"lift_mean", "N"}},
                                                           {"lift_top", {"lift_top_mean", "N"}},
                                                           {"lift_bottom", {"lift_bottom_mean", "N"}},
                                                           {"lift_flat", {"lift_flat_mean", "N"}},
                                                           {"contacts", {"contacts_mean", "1"}},
                                                           {"contacts_top", {"contacts_top_mean", "1"}},
                                                           {"contacts_bottom", {"contacts_bottom_mean", "1"}},
                                                           {"depth_measured", summary::depth}}};

// Each quantity but the last is the window mean of the time-series column it is named after, in its unit.
constexpr bool table_follows_series() {
  for (std::size_t q = 0; q + 1 < kTableQuantities.size(); ++q) {
    bool found = false;
    for (const Field& c : kSeries)
      found = found || (c.name == kTableQuantities[q].column && c.unit == kTableQuantities[q].source.unit &&
                        kTableQuantities[q].source.name.substr(0, c.name.size()) == c.name &&
                        kTableQuantities[q].source.name.substr(c.name.size()) == "_mean");
    if (!found) return false;
  }
  return true;
}
static_assert(table_follows_series());

}  // namespace gd::replica::result
