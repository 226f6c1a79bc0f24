#include "aggregate.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <map>
#include <string_view>

#include "atomic.hpp"
#include "config/load.hpp"
#include "h5.hpp"
#include "provenance.hpp"  // project_version
#include "replica_file.hpp"
#include "statistics.hpp"  // mean_sem
#include "text.hpp"

namespace gd::sweep {

namespace fs = std::filesystem;

namespace {

// A column pair <column>_mean, <column>_sem of the table, from one /summary attribute of each result.
struct Quantity {
  const char* column;
  const char* attribute;
  const char* units;
};
constexpr std::array<Quantity, 9> kQuantities{{{"drag", "drag_mean", "N"},
                                               {"lift", "lift_mean", "N"},
                                               {"lift_top", "lift_top_mean", "N"},
                                               {"lift_bottom", "lift_bottom_mean", "N"},
                                               {"lift_flat", "lift_flat_mean", "N"},
                                               {"contacts", "contacts_mean", "1"},
                                               {"contacts_top", "contacts_top_mean", "1"},
                                               {"contacts_bottom", "contacts_bottom_mean", "1"},
                                               {"depth_measured", "depth", "m"}}};
constexpr std::array<std::pair<const char*, const char*>, 4> kProfiles{
    {{"phi", "rad"}, {"lift", "N"}, {"drag", "N"}, {"contacts", "1"}}};
constexpr std::array<std::pair<const char*, const char*>, 3> kFields{
    {{"number_density", "1/m^2"}, {"packing_fraction", "1"}, {"count", "1"}}};
constexpr std::size_t kCount = 2;  // the grain counts, which weight the velocities
static_assert(std::string_view(kFields[kCount].first) == "count");

// What the table takes from one result file.
struct Result {
  std::array<double, kQuantities.size()> values;
  std::array<std::vector<double>, kProfiles.size()> profiles;
  std::vector<double> x, y;
  h5::Dims grid;
  std::array<std::vector<double>, kFields.size()> fields;
  std::vector<double> vx, vy;
  bool has_fields = true;  // a digest (results/paper) may keep only the summary and profiles
  std::string build;       // graindrag's version and commit that computed it
};

Result read_result(const fs::path& file, const PlannedReplica& planned) {
  const h5::File f = h5::File::open(file.string());
  const h5::Group root = f.root();
  if (config_hash(root.read_string("config")) != planned.config_hash)
    throw std::runtime_error(file.string() + " was computed with another config than the manifest's " + planned.id);
  Result r;
  const h5::Group summary = root.open_group("summary");
  for (std::size_t q = 0; q < kQuantities.size(); ++q) r.values[q] = summary.attr_f64(kQuantities[q].attribute);
  const h5::Group profiles = root.open_group("profiles");
  for (std::size_t p = 0; p < kProfiles.size(); ++p) r.profiles[p] = profiles.read<double>(kProfiles[p].first);
  r.has_fields = root.exists("fields");
  if (r.has_fields) {
    const h5::Group fields = root.open_group("fields");
    r.x = fields.read<double>("x");
    r.y = fields.read<double>("y");
    for (std::size_t k = 0; k < kFields.size(); ++k) r.fields[k] = fields.read<double>(kFields[k].first, &r.grid);
    r.vx = fields.read<double>("vx");
    r.vy = fields.read<double>("vy");
  }
  const h5::Group provenance = root.open_group("provenance");
  r.build = provenance.attr_str("version") + " " + provenance.attr_str("commit");
  return r;
}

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

// A CSV field: a TOML string without its quotes, itself quoted when it holds a comma, quote or line break.
std::string csv_field(std::string text) {
  if (text.size() >= 2 && text.front() == '"' && text.back() == '"') text = text.substr(1, text.size() - 2);
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

struct Row {
  std::vector<std::size_t> replicas;  // planned, in plan order
  std::vector<std::size_t> found;     // of those, with a result
  std::size_t failed = 0;
  std::array<MeanSem, kQuantities.size()> stats;
};

std::string csv_text(const PlanTable& t, const std::vector<Row>& rows) {
  std::string out = "shape,speed,depth";
  for (const std::string& k : t.extra_keys) out += fmt::format(",{}", csv_field(k));
  out += ",froude,runs,planned,failed,complete";
  for (const Quantity& q : kQuantities) out += fmt::format(",{0}_mean,{0}_sem", q.column);
  out += "\n";
  for (const Row& row : rows) {
    const PlannedReplica& first = t.replicas[row.replicas.front()];
    out += fmt::format("{},{},{}", csv_field(first.shape), real_text(first.speed), real_text(first.depth));
    for (const std::string& v : first.extras) out += fmt::format(",{}", csv_field(v));
    out += fmt::format(",{},{},{},{},{}", real_text(first.froude), row.found.size(), row.replicas.size(), row.failed,
                       row.found.size() == row.replicas.size() ? "true" : "false");
    for (const MeanSem& s : row.stats) out += fmt::format(",{},{}", real_text(s.mean), real_text(s.sem));
    out += "\n";
  }
  return out;
}

// One cell's results, read, summarised and written to its group /cells/c0000; only the summary stays.
void aggregate_cell(const Layout& layout, const PlanTable& t, Row& row, const h5::Group& cell,
                    std::map<std::string, std::size_t>& builds) {
  std::vector<Result> runs;
  for (std::size_t i : row.replicas) {
    const PlannedReplica& r = t.replicas[i];
    if (store::is_complete_result(layout.result(r.id))) {  // a damaged one is not counted: sweep reruns it
      runs.push_back(read_result(layout.result(r.id), r));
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
  cell.set_attr("shape", first.shape);
  cell.set_attr("speed", first.speed);
  cell.set_attr("depth", first.depth);
  cell.set_attr("froude", first.froude);
  for (std::size_t k = 0; k < t.extra_keys.size(); ++k) cell.set_attr(t.extra_keys[k], first.extras[k]);
  std::vector<std::string> ids;
  for (std::size_t i : row.found) ids.push_back(t.replicas[i].id);
  cell.set_attr("replicas", std::span<const std::string>(ids));
  if (runs.empty()) return;

  const h5::Group profiles = cell.group("profiles");
  for (std::size_t p = 0; p < kProfiles.size(); ++p) {
    const std::vector<double> m = mean_over(
        runs, [&](const Result& r) -> const auto& { return r.profiles[p]; });
    profiles.write(kProfiles[p].first, std::span<const double>(m), {m.size()}, kProfiles[p].second);
  }
  // The fields average the runs that kept theirs (every run, except digests made without them).
  std::erase_if(runs, [](const Result& r) { return !r.has_fields; });
  cell.set_attr("field_runs", static_cast<std::uint64_t>(runs.size()));
  if (runs.empty()) return;
  const Result& one = runs.front();
  const h5::Group fields = cell.group("fields");
  fields.write("x", std::span<const double>(one.x), {one.x.size()}, "m");
  fields.write("y", std::span<const double>(one.y), {one.y.size()}, "m");
  for (std::size_t k = 0; k < kFields.size(); ++k) {
    const std::vector<double> m = mean_over(
        runs, [&](const Result& r) -> const auto& { return r.fields[k]; });
    fields.write(kFields[k].first, std::span<const double>(m), one.grid, kFields[k].second);
  }
  const std::vector<double> vx = count_weighted(runs, &Result::vx), vy = count_weighted(runs, &Result::vy);
  fields.write("vx", std::span<const double>(vx), one.grid, "m/s");
  fields.write("vy", std::span<const double>(vy), one.grid, "m/s");
}

// The table's columns as datasets of /table, one element per row.
void write_table(const h5::Group& table, const PlanTable& t, const std::vector<Row>& rows) {
  const std::size_t n = rows.size();
  std::vector<std::string> shapes;
  std::vector<std::vector<std::string>> extras(t.extra_keys.size());
  std::vector<double> speed, depth, froude, runs, planned, failed;
  std::array<std::vector<double>, kQuantities.size()> means, sems;
  for (const Row& row : rows) {
    const PlannedReplica& first = t.replicas[row.replicas.front()];
    shapes.push_back(first.shape);
    for (std::size_t k = 0; k < extras.size(); ++k) extras[k].push_back(first.extras[k]);
    speed.push_back(first.speed);
    depth.push_back(first.depth);
    froude.push_back(first.froude);
    runs.push_back(static_cast<double>(row.found.size()));
    planned.push_back(static_cast<double>(row.replicas.size()));
    failed.push_back(static_cast<double>(row.failed));
    for (std::size_t q = 0; q < kQuantities.size(); ++q) {
      means[q].push_back(row.stats[q].mean);
      sems[q].push_back(row.stats[q].sem);
    }
  }
  table.set_attr("shape", std::span<const std::string>(shapes));
  for (std::size_t k = 0; k < extras.size(); ++k)
    table.set_attr(t.extra_keys[k], std::span<const std::string>(extras[k]));
  const auto column = [&](const std::string& name, const std::vector<double>& v, std::string_view units) {
    table.write(name, std::span<const double>(v), {n}, units);
  };
  column("speed", speed, "m/s");
  column("depth", depth, "m");
  column("froude", froude, "1");
  column("runs", runs, "1");
  column("planned", planned, "1");
  column("failed", failed, "1");
  for (std::size_t q = 0; q < kQuantities.size(); ++q) {
    column(kQuantities[q].column + std::string("_mean"), means[q], kQuantities[q].units);
    column(kQuantities[q].column + std::string("_sem"), sems[q], kQuantities[q].units);
  }
}

}  // namespace

TableReport aggregate(const Layout& layout, const PlanTable& t) {
  std::vector<Row> rows(t.cells);
  for (std::size_t i = 0; i < t.replicas.size(); ++i) rows[t.replicas[i].cell].replicas.push_back(i);
  TableReport report;
  // One cell at a time, so that memory holds one cell's results whatever the size of the sweep.
  io::write_atomically(layout.table_h5(), [&](const fs::path& tmp) {
    h5::File f = h5::File::create(tmp.string());
    const h5::Group root = f.root();
    root.set_attr("graindrag_version", io::project_version());
    root.write_string("manifest", cfg::read_text(layout.manifest()), "");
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
