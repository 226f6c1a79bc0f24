#include "sweep/aggregate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <string_view>

#include "config/load.hpp"
#include "io/atomic.hpp"
#include "io/csv.hpp"
#include "io/h5.hpp"
#include "io/provenance.hpp"  // project_version
#include "replica/result_schema.hpp"
#include "replica/schema.hpp"
#include "replica/statistics.hpp"  // mean_sem
#include "store/field_io.hpp"
#include "store/replica_file.hpp"
#include "sweep/result_read.hpp"
#include "sweep/text.hpp"

namespace gd::sweep {

using namespace gd::replica;  // the replica this file reads, writes or runs

namespace fs = std::filesystem;

namespace {

namespace rq = result;
namespace rf = result::fields;
namespace rt = result::table;

// Element-wise mean over the runs of one of their arrays, get(run), in the runs' order.
template <class Get>
std::vector<double> mean_over(const std::vector<Result>& runs, Get get) {
  std::vector<double> m(get(runs.front()).size(), 0.0);
  for (const Result& r : runs)
    for (std::size_t k = 0; k < m.size(); ++k) m[k] += get(r)[k];
  for (double& v : m) v /= static_cast<double>(runs.size());
  return m;
}

// A velocity field averaged over every grain seen in each cell, whichever run saw it.
std::vector<double> count_weighted(const std::vector<Result>& runs, std::vector<double> Result::*v) {
  std::vector<double> sum((runs.front().*v).size(), 0.0), weight(sum.size(), 0.0);
  for (const Result& r : runs)
    for (std::size_t k = 0; k < sum.size(); ++k) {
      sum[k] += r.fields[kCount][k] * (r.*v)[k];
      weight[k] += r.fields[kCount][k];
    }
  for (std::size_t k = 0; k < sum.size(); ++k) sum[k] = weight[k] > 0 ? sum[k] / weight[k] : 0.0;
  return sum;
}

// A TOML string without its quotes (other values as they are).
std::string plain(std::string text) {
  if (text.size() >= 2 && text.front() == '"' && text.back() == '"') text = text.substr(1, text.size() - 2);
  return text;
}

// A config key's unit in H5MD's notation ("m/s^2" -> "m s-2"; "1" for a dimensionless number, "" for what is no
// number, or a unit with a power that is not an integer, which the notation cannot write: N/m^1.5).
std::string unit_of_key(const std::string& key) {
  const cfg::KeySpec* spec = replica_schema().find(key);
  if (!spec) return "";
  if (spec->type == cfg::Type::Integer) return "1";
  if (spec->type != cfg::Type::Real && spec->type != cfg::Type::Reals) return "";
  if (spec->units.empty()) return "1";
  std::string out;
  int sign = 1;
  std::size_t begin = 0;
  while (begin < spec->units.size()) {
    const std::size_t end = std::min(spec->units.find_first_of(" /", begin), spec->units.size());
    const std::string factor = spec->units.substr(begin, end - begin);
    const std::size_t caret = factor.find('^');
    const std::string power = caret == std::string::npos ? "1" : factor.substr(caret + 1);
    if (power.find_first_not_of("0123456789") != std::string::npos) return "";
    const int p = sign * std::stoi(power);
    if (!out.empty()) out += ' ';
    out += factor.substr(0, caret);
    if (p != 1) out += fmt::format("{:+d}", p);
    if (end < spec->units.size() && spec->units[end] == '/') sign = -1;
    begin = end + 1;
  }
  return out;
}

struct Row {
  std::vector<std::size_t> replicas;  // planned, in plan order
  std::vector<std::size_t> found;     // of those, with a result
  std::size_t failed = 0;
  std::array<MeanSem, kQuantities.size()> stats;
};

// The table's columns in order, with their units ("" for text and the booleans).
struct Column {
  std::string name, unit;
};
std::vector<Column> columns(const PlanTable& t) {
  std::vector<Column> out{{std::string(rt::shape), ""}};
  for (const rq::Field& f : {rt::speed, rt::depth}) out.push_back({std::string(f.name), std::string(f.unit)});
  for (const std::string& k : t.extra_keys) out.push_back({k, unit_of_key(k)});
  for (const rq::Field& f : {rt::froude, rt::runs, rt::planned, rt::failed})
    out.push_back({std::string(f.name), std::string(f.unit)});
  out.push_back({std::string(rt::complete), ""});
  for (const rq::Quantity& q : kQuantities)
    for (const char* stat : {"_mean", "_sem"})
      out.push_back({std::string(q.column) + stat, std::string(q.source.unit)});
  return out;
}

// The header names the columns; the comment line above it their units, one per column in the same order.
std::string csv_text(const PlanTable& t, const std::vector<Row>& rows) {
  std::string names, units;
  const std::vector<Column> cols = columns(t);
  for (std::size_t c = 0; c < cols.size(); ++c) {
    if (c > 0) names += ',', units += ',';
    names += io::csv_field(cols[c].name);
    units += cols[c].unit;
  }
  std::string out = "# units: " + units + "\n" + names + "\n";
  for (const Row& row : rows) {
    const PlannedReplica& first = t.replicas[row.replicas.front()];
    out += fmt::format("{},{},{}", io::csv_field(plain(first.shape)), real_text(first.speed), real_text(first.depth));
    for (const std::string& v : first.extras) out += fmt::format(",{}", io::csv_field(plain(v)));
    out += fmt::format(",{},{},{},{},{}", real_text(first.froude), row.found.size(), row.replicas.size(), row.failed,
                       row.found.size() == row.replicas.size() ? "true" : "false");
    for (const MeanSem& s : row.stats) out += fmt::format(",{},{}", real_text(s.mean), real_text(s.sem));
    out += "\n";
  }
  return out;
}

// One cell's results, read, summarised and written to its group /cells/c0000; only the summary stays.
void aggregate_cell(const Layout& layout, const PlanTable& t, Row& row, const io::h5::Group& cell,
                    std::map<std::string, std::size_t>& builds) {
  std::vector<Result> runs;
  for (std::size_t i : row.replicas) {
    const PlannedReplica& r = t.replicas[i];
    if (std::optional<Result> whole = whole_result(layout.result(r.id), r)) {  // a damaged one is not counted:
      runs.push_back(std::move(*whole));                                        // sweep reruns it
      ++builds[runs.back().build];
      row.found.push_back(i);
    } else if (fs::exists(layout.failure(r.id))) {
      ++row.failed;
    }
  }
  for (std::size_t q = 0; q < kQuantities.size(); ++q) {
    std::vector<double> x;
    for (const Result& r : runs) x.push_back(r.values[q]);
    row.stats[q] = mean_sem(x);
  }

  const PlannedReplica& first = t.replicas[row.replicas.front()];
  cell.set_attr(rt::shape, first.shape);
  cell.set_attr(rt::speed.name, first.speed);
  cell.set_attr(rt::depth.name, first.depth);
  cell.set_attr(rt::froude.name, first.froude);
  for (std::size_t k = 0; k < t.extra_keys.size(); ++k) cell.set_attr(t.extra_keys[k], first.extras[k]);
  std::vector<std::string> ids;
  for (std::size_t i : row.found) ids.push_back(t.replicas[i].id);
  cell.set_attr("replicas", std::span<const std::string>(ids));
  std::vector<io::h5::Group::NamedUnit> units;
  for (const rq::Field& f : {rt::speed, rt::depth, rt::froude})
    units.push_back({std::string(f.name), std::string(f.unit)});
  if (!runs.empty()) units.push_back({"field_runs", "1"});
  cell.set_units(units);
  if (runs.empty()) return;

  const io::h5::Group profiles = cell.group(result::group::profiles);
  for (std::size_t p = 0; p < kProfiles.size(); ++p) {
    const std::vector<double> m = mean_over(
        runs, [&](const Result& r) -> const auto& { return r.profiles[p]; });
    store::write_field(profiles, kProfiles[p], m, {m.size()});
  }
  store::attach_profile_scale(profiles);
  // The fields average the runs that kept theirs (every run, except digests made without them).
  std::erase_if(runs, [](const Result& r) { return !r.has_fields; });
  cell.set_attr("field_runs", static_cast<std::uint64_t>(runs.size()));
  if (runs.empty()) return;
  const Result& one = runs.front();
  const io::h5::Group fields = cell.group(result::group::fields);
  store::write_field(fields, rf::x, one.x, {one.x.size()});
  store::write_field(fields, rf::y, one.y, {one.y.size()});
  // A mean over seeds: the count is no longer an integer here.
  for (std::size_t k = 0; k < kFields.size(); ++k) {
    const std::vector<double> m = mean_over(
        runs, [&](const Result& r) -> const auto& { return r.fields[k]; });
    store::write_field(fields, kFields[k], m, one.grid);
  }
  const std::vector<double> vx = count_weighted(runs, &Result::vx), vy = count_weighted(runs, &Result::vy);
  store::write_field(fields, rf::vx, vx, one.grid);
  store::write_field(fields, rf::vy, vy, one.grid);
  store::attach_field_scales(fields);
}

// Every column of results.csv as a dataset of /table, one element per row, in the order the attribute `columns`
// lists: text as strings, counts as integers, `complete` as a boolean (h5py's enumeration FALSE, TRUE).
void write_table(const io::h5::Group& table, const PlanTable& t, const std::vector<Row>& rows) {
  const std::size_t n = rows.size();
  std::vector<std::string> shapes;
  std::vector<std::vector<std::string>> extras(t.extra_keys.size());
  std::vector<double> speed, depth, froude;
  std::vector<std::uint64_t> runs, planned, failed;
  std::vector<std::int8_t> complete;
  std::array<std::vector<double>, kQuantities.size()> means, sems;
  for (const Row& row : rows) {
    const PlannedReplica& first = t.replicas[row.replicas.front()];
    shapes.push_back(first.shape);
    for (std::size_t k = 0; k < extras.size(); ++k) extras[k].push_back(plain(first.extras[k]));
    speed.push_back(first.speed);
    depth.push_back(first.depth);
    froude.push_back(first.froude);
    runs.push_back(row.found.size());
    planned.push_back(row.replicas.size());
    failed.push_back(row.failed);
    complete.push_back(row.found.size() == row.replicas.size() ? 1 : 0);
    for (std::size_t q = 0; q < kQuantities.size(); ++q) {
      means[q].push_back(row.stats[q].mean);
      sems[q].push_back(row.stats[q].sem);
    }
  }
  const std::vector<Column> cols = columns(t);
  const auto unit = [&](const std::string& name) {
    return std::ranges::find(cols, name, &Column::name)->unit;
  };
  table.write_strings(rt::shape, shapes);
  // The extra keys' values as the config writes them (TOML), with the unit of the number they spell.
  for (std::size_t k = 0; k < extras.size(); ++k) table.write_strings(t.extra_keys[k], extras[k], unit(t.extra_keys[k]));
  for (const auto& [f, v] : {std::pair{rt::speed, &speed}, {rt::depth, &depth}, {rt::froude, &froude}})
    store::write_field(table, f, *v, {n});
  for (const auto& [f, v] : {std::pair{rt::runs, &runs}, {rt::planned, &planned}, {rt::failed, &failed}})
    table.write(f.name, std::span<const std::uint64_t>(*v), {n}, f.unit);
  table.write_enum(rt::complete, complete, {n}, {"FALSE", "TRUE"});
  for (std::size_t q = 0; q < kQuantities.size(); ++q) {
    const std::string column(kQuantities[q].column);
    table.write(column + "_mean", std::span<const double>(means[q]), {n}, kQuantities[q].source.unit);
    table.write(column + "_sem", std::span<const double>(sems[q]), {n}, kQuantities[q].source.unit);
  }
  std::vector<std::string> names;
  for (const Column& c : cols) names.push_back(c.name);
  table.set_attr("columns", std::span<const std::string>(names));
}

}  // namespace

TableReport aggregate(const Layout& layout, const PlanTable& t) {
  layout.remove_dead_writers_temporaries();
  std::vector<Row> rows(t.cells);
  for (std::size_t i = 0; i < t.replicas.size(); ++i) rows[t.replicas[i].cell].replicas.push_back(i);
  TableReport report;
  // One cell at a time, so that memory holds one cell's results whatever the size of the sweep.
  io::write_atomically(layout.table_h5(), [&](const fs::path& tmp) {
    io::h5::File f = io::h5::File::create(tmp.string());
    const io::h5::Group root = f.root();
    root.set_attr("graindrag_version", io::project_version());
    root.write_string("manifest", cfg::read_text(layout.manifest()));
    for (std::size_t c = 0; c < rows.size(); ++c)
      aggregate_cell(layout, t, rows[c], root.group(fmt::format("cells/c{:04}", c)), report.builds);
    write_table(root.group("table"), t, rows);
    std::vector<std::string> builds;
    for (const auto& [build, results] : report.builds) builds.push_back(fmt::format("{}: {} results", build, results));
    root.set_attr("result_builds", std::span<const std::string>(builds));
    f.close();
  });
  io::write_text_atomically(layout.table_csv(), csv_text(t, rows));
  report.rows = rows.size();
  for (const Row& row : rows) {
    report.results += row.found.size();
    report.complete += row.found.size() == row.replicas.size();
  }
  return report;
}

}  // namespace gd::sweep
