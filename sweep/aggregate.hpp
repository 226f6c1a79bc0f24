#pragma once
// The results table of a sweep: one row per cell (replicas that differ only in their seed), in plan order,
// with the means over the seeds of each replica's window averages and their standard errors across seeds.
//
//   results.csv  a "# units: " line (each column's unit), then the header and rows:
//                shape, speed (m/s), depth (m, as configured), the extra keys, froude = V^2/(g d_I), runs
//                (results found), planned, failed, complete, then <q>_mean and <q>_sem for drag, lift,
//                lift_top, lift_bottom, lift_flat (N), contacts, contacts_top, contacts_bottom, and
//                depth_measured (m, below the settled surface). A mean of no run is nan, a sem of fewer
//                than two is nan. Reals are printed in their shortest round-trip form, so the table is a
//                pure function of the result files.
//   results.h5   every column under /table (result_schema.hpp), and per cell /cells/c0000: the seed-averaged profiles
//                (phi, lift, drag, contacts) and fields (x, y, number_density, packing_fraction, count, and
//                vx, vy weighted by the grain counts), with the cell's columns and replica ids as attributes;
//                /result_builds: each build of graindrag that computed results, with their number.
#include <cstddef>
#include <map>
#include <string>

#include "sweep/layout.hpp"
#include "sweep/plan.hpp"

namespace gd::sweep {

struct TableReport {
  std::size_t rows = 0, complete = 0, results = 0;
  // How many results each build of graindrag ("version commit") computed: more than one when a sweep was
  // resumed with another build, whose results may differ in their bits (results.h5: /result_builds).
  std::map<std::string, std::size_t> builds;
};

// Reads every result the directory has (checking each against the manifest's config hash) and writes both
// files atomically.
TableReport aggregate(const Layout& layout, const PlanTable& table);

}  // namespace gd::sweep
