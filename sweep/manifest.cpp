#include "sweep/manifest.hpp"

#include <fmt/format.h>

#include <map>
#include <sstream>

#include "config/error.hpp"
#include "config/load.hpp"
#include "config/value.hpp"
#include "io/atomic.hpp"
#include "replica/schema.hpp"
#include "sweep/text.hpp"

namespace gd::sweep {

using namespace gd::replica;  // the replica this file reads, writes or runs

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kHeader =
    "# graindrag sweep manifest, format 2 (docs/sweep.md): the plan of this directory, written when it was made.\n"
    "# Every later `graindrag sweep` on it must give the same lines, \"source\" aside. Tab-separated. The last\n"
    "# line, end, counts the replicas and hashes every line before it but source: a manifest cut short or\n"
    "# edited is refused by every command.\n";

std::vector<std::string> lines_of(std::string_view text) {
  std::vector<std::string> out;
  std::istringstream in{std::string(text)};
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

bool is_source(const std::string& line) { return line.starts_with("source\t"); }

// The integrity line's hash: FNV-1a over every line but source and end, each with its newline.
std::string integrity_hash(const std::vector<std::string>& lines) {
  std::string body;
  for (const std::string& l : lines)
    if (!is_source(l) && !l.starts_with("end\t")) body += l + "\n";
  return config_hash(body);
}

// The resolved config of a directory's base.toml against this sweep's: the first key that differs.
std::string base_difference(const Layout& layout, const cfg::Config& common) {
  std::error_code ec;
  if (!fs::exists(layout.base(), ec)) return "";
  const cfg::Config made = cfg::parse_stored(replica_schema(), cfg::read_text(layout.base()), layout.base().string());
  const std::string key = cfg::first_difference(made, common);
  if (key.empty()) return "";
  return fmt::format("it was made with {} = {}, this sweep has {} = {}", key, cfg::to_toml(made.value(key)), key,
                     cfg::to_toml(common.value(key)));
}

std::string first_difference(const Layout& layout, const Plan& plan, const std::string& existing) {
  if (std::string d = base_difference(layout, plan.common); !d.empty()) return d;
  const PlanTable made = parse_manifest(existing, layout.manifest().string());
  const PlanTable& now = plan.table;
  for (std::size_t i = 0; i < std::min(made.replicas.size(), now.replicas.size()); ++i) {
    if (describe(made, i) != describe(now, i))
      return fmt::format("it has replica {} where this sweep has {}", describe(made, i), describe(now, i));
    if (made.replicas[i].config_hash != now.replicas[i].config_hash)
      return fmt::format("replica {} has another resolved config there", describe(now, i));
  }
  if (made.replicas.size() != now.replicas.size())
    return fmt::format("it plans {} replicas, this sweep {}", made.replicas.size(), now.replicas.size());
  return "its beds or cells are grouped differently (another version of graindrag?)";
}

}  // namespace

void check_manifest(const Layout& layout, const Plan& plan, const fs::path& source) {
  read_manifest(layout);  // whole, or refused as such (not as "another sweep")
  const std::string existing = cfg::read_text(layout.manifest());
  std::vector<std::string> a = lines_of(existing), b = lines_of(manifest_text(plan.table, source));
  std::erase_if(a, is_source);
  std::erase_if(b, is_source);
  if (a == b) return;
  std::string made_by = "another sweep";
  for (const std::string& line : lines_of(existing))
    if (is_source(line)) made_by = line.substr(7);
  throw cfg::Error(layout.manifest().string(), "",
                   fmt::format("this directory belongs to another sweep: {}; resume it with the sweep file that "
                               "made it ({}) or choose another --dir",
                               first_difference(layout, plan, existing), made_by));
}

std::string manifest_text(const PlanTable& t, const fs::path& source) {
  std::string out(kHeader);
  out += "source\t" + escaped_field(source.string()) + "\n";
  out += "extra_keys";
  for (const std::string& k : t.extra_keys) out += "\t" + k;
  out += "\n#bed\tid\tfirst\tgrains\tsettle_steps_estimate\n";
  for (const PlannedBed& b : t.beds)
    out += fmt::format("bed\t{}\t{}\t{}\t{}\n", b.id, t.replicas[b.first].id, b.grains, b.settle_steps);
  out += "#replica\tid\tbed\tcell\tconfig_hash\tgrains\tdrag_steps\tseed\tshape\tspeed\tdepth\tfroude";
  for (const std::string& k : t.extra_keys) out += "\t" + k;
  out += "\n";
  for (const PlannedReplica& r : t.replicas) {
    out += fmt::format("replica\t{}\t{}\t{}\t{}\t{}\t{}\t{}\t{}\t{}\t{}\t{}", r.id, t.beds[r.bed].id, r.cell,
                       r.config_hash, r.grains, r.drag_steps, r.seed, r.shape, real_text(r.speed), real_text(r.depth),
                       real_text(r.froude));
    for (const std::string& v : r.extras) out += "\t" + v;
    out += "\n";
  }
  return out + fmt::format("end\t{}\t{}\n", t.replicas.size(), integrity_hash(lines_of(out)));
}

PlanTable parse_manifest(std::string_view text, const std::string& name) {
  {
    const std::vector<std::string> lines = lines_of(text);
    const std::vector<std::string> end = lines.empty() ? std::vector<std::string>{} : split_tabs(lines.back());
    if (end.size() != 3 || end[0] != "end")
      throw std::runtime_error(fmt::format("{}: the manifest has no end line: it was cut short, or made by an older "
                                           "graindrag (remake the sweep in a new --dir)", name));
    if (end[2] != integrity_hash(lines))
      throw std::runtime_error(fmt::format("{}: the manifest's lines do not match its end line's hash: it was "
                                           "damaged or edited", name));
  }
  PlanTable t;
  std::map<std::string, std::size_t> bed_index, replica_index;
  std::vector<std::string> first_of_bed;
  std::size_t number = 0;
  try {
    for (const std::string& line : lines_of(text)) {
      ++number;
      if (line.empty() || line.starts_with('#')) continue;
      const std::vector<std::string> f = split_tabs(line);
      if (f[0] == "extra_keys") {
        t.extra_keys.assign(f.begin() + 1, f.end());
      } else if (f[0] == "bed" && f.size() == 5) {
        bed_index[f[1]] = t.beds.size();
        first_of_bed.push_back(f[2]);
        t.beds.push_back({f[1], 0, {}, std::stoull(f[3]), std::stoull(f[4])});
      } else if (f[0] == "replica" && f.size() == 12 + t.extra_keys.size()) {
        PlannedReplica r;
        r.id = f[1];
        r.bed = bed_index.at(f[2]);
        r.cell = std::stoull(f[3]);
        r.config_hash = f[4];
        r.grains = std::stoull(f[5]);
        r.drag_steps = std::stoull(f[6]);
        r.seed = std::stoll(f[7]);
        r.shape = f[8];
        r.speed = parse_real(f[9]);
        r.depth = parse_real(f[10]);
        r.froude = parse_real(f[11]);
        r.extras.assign(f.begin() + 12, f.end());
        replica_index[r.id] = t.replicas.size();
        t.beds[r.bed].replicas.push_back(t.replicas.size());
        t.cells = std::max(t.cells, r.cell + 1);
        t.replicas.push_back(std::move(r));
      } else if (f[0] == "end") {
        if (std::stoull(f[1]) != t.replicas.size()) throw std::runtime_error("the end line counts other replicas");
      } else if (f[0] != "source") {
        throw std::runtime_error("unexpected line");
      }
    }
    for (std::size_t b = 0; b < t.beds.size(); ++b) t.beds[b].first = replica_index.at(first_of_bed[b]);
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("{}:{}: not a sweep manifest ({})", name, number, e.what()));
  }
  return t;
}

PlanTable read_manifest(const Layout& layout) {
  if (!fs::exists(layout.manifest()))
    throw cfg::Error(layout.dir().string(), "", "not a sweep directory: it has no manifest.tsv");
  try {
    return parse_manifest(cfg::read_text(layout.manifest()), layout.manifest().string());
  } catch (const std::runtime_error& e) {
    throw cfg::Error(layout.manifest().string(), "", e.what());
  }
}

bool check_directory(const Layout& layout, const Plan& plan, const fs::path& source) {
  if (fs::exists(layout.dir()) && !fs::is_directory(layout.dir()))
    throw cfg::Error(layout.dir().string(), "", "is not a directory: choose a new or empty --dir");
  if (fs::exists(layout.manifest())) {
    check_manifest(layout, plan, source);
    return true;
  }
  if (fs::exists(layout.dir()) && layout.has_foreign_entries())
    throw cfg::Error(layout.dir().string(), "",
                     "not a sweep directory (it holds other files and no manifest.tsv): choose a new or empty --dir");
  return false;
}

void create_or_check(const Layout& layout, const Plan& plan, const fs::path& source) {
  if (fs::is_directory(layout.dir())) layout.remove_dead_writers_temporaries();
  if (check_directory(layout, plan, source)) return;
  layout.create_directories();
  // base.toml first: a manifest in place means the directory is complete. Two processes making the same
  // directory at once write the same bytes; the check below catches two different sweeps racing.
  io::write_text_atomically(layout.base(), plan.common.to_toml());
  io::write_text_atomically(layout.manifest(), manifest_text(plan.table, source));
  check_manifest(layout, plan, source);
}

}  // namespace gd::sweep
