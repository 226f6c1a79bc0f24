// Interchange with LAMMPS (docs/lammps.md): data files round trip exactly, a hand-written file reads as its
// numbers say, bad files are refused with exit 2 naming the file and the line, the deck's coefficients give back
// the config's kappa, sigma, mu and dt through LAMMPS's own formulas, a run from the exported data file is the
// run from the bed, and, where `lmp` is installed, LAMMPS reads and runs the deck with our masses.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <tuple>

#include "io/h5.hpp"
#include "store/bed_file.hpp"
#include "store/lammps_data.hpp"
#include "store/lammps_deck.hpp"
#include "tests/cli_support.hpp"

namespace gd::test {
namespace {

void write(const std::filesystem::path& p, const std::string& text) { std::ofstream(p) << text; }
std::string read(const std::filesystem::path& p) {
  std::ostringstream s;
  s << std::ifstream(p).rdbuf();
  return s.str();
}

// Rows of the paper's two species under the held intruder of small.toml, every grain moving and spinning: not
// settled, but a valid bed (no overlap, inside the container).
// `rows` rows of 40 grains, without those that would touch `hole` (where a run's config holds its intruder).
Particles lattice(int rows = 6, const std::optional<Intruder>& hole = std::nullopt) {
  Particles p;
  const double d1 = 0.003, d2 = 0.0034, m1 = 34.9e-6, m2 = 50.8e-6;
  for (int row = 0; row < rows; ++row)
    for (int col = 0; col < 40; ++col) {
      const bool large = (row + col) % 3 == 0;
      const double d = large ? d2 : d1, m = large ? m2 : m1, a = 0.5 * d;
      const double x = 0.002 + col * 0.0036 + 0.0003 * (row % 2), y = 0.0018 + row * 0.0035;
      if (hole && std::hypot(x - hole->x, y - hole->y) < hole->radius + a) continue;
      p.add(x, y, a, m, 0.4 * m * a * a);
      p.vx.back() = 1e-3 * std::sin(row + 0.1 * col);
      p.vy.back() = -2e-3 * std::cos(0.3 * row * col);
      p.omega.back() = 0.7 * std::sin(col * 1.3);
    }
  // Ids in another order than the slots, as after the engine's sorting.
  for (std::size_t i = 0; i < p.size(); ++i) p.id[i] = static_cast<std::uint32_t>((i * 7) % p.size());
  return p;
}

TEST(LammpsData, RoundTripIsExactForEveryGrain) {
  const auto dir = scratch("lammps-roundtrip");
  const Particles p = lattice();
  std::vector<int> types(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) types[i] = p.radius[i] < 0.0016 ? 1 : 2;
  write(dir / "bed.data", store::lammps_data_text(p, types, 2, {0, 0.15, 0, 0.1, -0.0034, 0.0034}, "round trip"));
  const Particles q = store::read_lammps_data(dir / "bed.data", 0.4, 0.15);
  ASSERT_EQ(q.size(), p.size());
  std::map<std::uint32_t, std::size_t> slot;  // read back in id order
  for (std::size_t i = 0; i < p.size(); ++i) slot[p.id[i]] = i;
  for (std::size_t k = 0; k < q.size(); ++k) {
    const std::size_t i = slot.at(q.id[k]);
    EXPECT_EQ(q.id[k], k);
    EXPECT_EQ(q.x[k], p.x[i]);
    EXPECT_EQ(q.y[k], p.y[i]);
    EXPECT_EQ(q.vx[k], p.vx[i]);
    EXPECT_EQ(q.vy[k], p.vy[i]);
    EXPECT_EQ(q.omega[k], p.omega[i]);
    EXPECT_EQ(q.radius[k], p.radius[i]);
    EXPECT_EQ(q.mass[k], p.mass[i]) << "the density must give the mass back bit for bit";
    EXPECT_EQ(q.inertia[k], p.inertia[i]);
  }
}

TEST(LammpsData, AHandWrittenFileReadsAsItsNumbersSay) {
  const auto dir = scratch("lammps-hand");
  write(dir / "hand.lmp",
        "hand-written, ids out of order, comments, image flags\n"
        "\n"
        "  3 atoms   # three\n"
        "2 atom types\n"
        "0 bonds\n"
        "-0.01 0.2 xlo xhi\n"
        "0 0.1 ylo yhi\n"
        "-0.5 0.5 zlo zhi\n"
        "\n"
        "Atoms # sphere\n"
        "\n"
        "7 2 0.004 1000 0.05 0.02 0 0 0 0\n"
        "2 1 0.002 2500 0.01 0.001 0\n"
        "5 1 0.002 2500 0.1 0.05 0   # the last\n"
        "\n"
        "Velocities\n"
        "\n"
        "5 0.5 -0.25 0 0 0 3\n"
        "7 -1 2 0 0 0 -4\n"
        "2 0 0 0 0 0 0\n");
  const Particles p = store::read_lammps_data(dir / "hand.lmp", 0.5, 0.2);
  ASSERT_EQ(p.size(), 3u);
  // In id order: 2, 5, 7.
  const double pi = std::numbers::pi;
  const std::array<double, 3> x{0.01, 0.1, 0.05}, y{0.001, 0.05, 0.02}, a{0.001, 0.001, 0.002},
      rho{2500, 2500, 1000}, vx{0, 0.5, -1}, vy{0, -0.25, 2}, w{0, 3, -4};
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(p.id[k], k);
    EXPECT_EQ(p.x[k], x[k]);
    EXPECT_EQ(p.y[k], y[k]);
    EXPECT_EQ(p.radius[k], a[k]);
    EXPECT_DOUBLE_EQ(p.mass[k], rho[k] * 4.0 / 3.0 * pi * a[k] * a[k] * a[k]);
    EXPECT_DOUBLE_EQ(p.inertia[k], 0.5 * p.mass[k] * a[k] * a[k]);
    EXPECT_EQ(p.vx[k], vx[k]);
    EXPECT_EQ(p.vy[k], vy[k]);
    EXPECT_EQ(p.omega[k], w[k]);
  }
  EXPECT_TRUE(store::is_lammps_data(dir / "hand.lmp"));
  std::filesystem::copy_file(dir / "hand.lmp", dir / "hand.txt");
  EXPECT_TRUE(store::is_lammps_data(dir / "hand.txt")) << "by content";
}

// A valid file, with one line (1-based number `line`) replaced; the error names line `reported`.
struct BadFile {
  std::string name;
  std::size_t line;
  std::string text, must_mention;
  std::size_t reported = line;
};

std::string with_line(std::size_t line, const std::string& text) {
  std::istringstream in(
      "bad\n\n2 atoms\n2 atom types\n0 0.15 xlo xhi\n0 0.1 ylo yhi\n-0.01 0.01 zlo zhi\n\nAtoms # sphere\n\n"
      "1 1 0.003 2470 0.02 0.0015 0\n2 2 0.0034 2470 0.03 0.0017 0\n\nVelocities\n\n1 0 0 0 0 0 0\n2 0 0 0 0 0 0\n");
  std::string out, l;
  for (std::size_t k = 1; std::getline(in, l); ++k) out += (k == line ? text : l) + "\n";
  return out;
}

class BadLammpsFile : public ::testing::TestWithParam<BadFile> {};

TEST_P(BadLammpsFile, RunAndSettleExitWith2NamingTheFileAndTheLineAndWriteNothing) {
  const auto dir = scratch("lammps-bad-" + GetParam().name);
  const std::filesystem::path bed = dir / "bed.data";
  write(bed, with_line(GetParam().line, GetParam().text));
  for (const char* command : {"run", "settle"}) {
    const Outcome o = graindrag(std::string(command) + " " + small + " --bed " + bed.string() + " --out " +
                                (dir / "out.h5").string());
    EXPECT_EQ(o.status, 2) << o.err;
    EXPECT_NE(o.err.find(bed.string() + ":" + std::to_string(GetParam().reported) + ":"), std::string::npos) << o.err;
    EXPECT_NE(o.err.find(GetParam().must_mention), std::string::npos) << o.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out.h5"));
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadLammpsFile,
    ::testing::Values(BadFile{"negative_diameter", 11, "1 1 -0.003 2470 0.02 0.0015 0", "diameter"},
                      BadFile{"not_a_number", 12, "2 2 0.0034 dense 0.03 0.0017 0", "density 'dense'"},
                      BadFile{"out_of_plane", 12, "2 2 0.0034 2470 0.03 0.0017 0.001", "z = 0.001"},
                      BadFile{"columns", 11, "1 1 0.003 2470 0.02 0.0015", "7 values"},
                      BadFile{"same_id", 12, "1 2 0.0034 2470 0.03 0.0017 0", "appears twice"},
                      BadFile{"type_beyond", 12, "2 3 0.0034 2470 0.03 0.0017 0", "atom type 3"},
                      BadFile{"outside", 12, "2 2 0.0034 2470 0.3 0.0017 0", "outside the container"},
                      BadFile{"other_style", 9, "Atoms # atomic", "atom_style sphere"},
                      BadFile{"unknown_header", 4, "2 atom kinds", "header line"},
                      BadFile{"spinning_out_of_plane", 17, "2 0 0 0 1 0 0", "wx and wy"},
                      BadFile{"too_few_atoms", 3, "3 atoms", "section Atoms has 2 lines", 14}),
    [](const ::testing::TestParamInfo<BadFile>& i) { return i.param.name; });

// The config places the intruder, not the file: a file whose grains lie below it, or on it, is refused naming the
// file (it ran a drag through nothing and reported drag 0 +- 0).
TEST(LammpsBed, AnIntruderTheFileHasNoRoomForIsRefused) {
  const auto dir = scratch("lammps-no-room");
  const ReplicaSpec spec = to_spec(small_config(), "small.toml");
  const Intruder in{spec.shape, 0.5 * spec.intruder_diameter, spec.start_x, spec.intruder_height()};
  // One grain 0.4 of its diameter into the intruder (safety.max_overlap is 0.3), the others clear of it: as
  // the run measures overlaps, not as a fraction of the radii's sum (0.08 here).
  Intruder room = in;  // a hole 4 mm wider than the intruder, so the grain put into it touches no other
  room.radius += 0.004;
  Particles one_in = lattice(22, room);
  one_in.add(in.x + in.radius + 0.0015 - 0.4 * 0.003, in.y, 0.0015, 34.9e-6, 0.4 * 34.9e-6 * 0.0015 * 0.0015);
  for (const auto& [name, grains, mention] : std::vector<std::tuple<std::string, Particles, std::string>>{
           {"shallow", lattice(6), "not under the file's surface"},
           {"on it", lattice(22), "overlaps the intruder"},
           {"one grain in it", one_in, "overlaps the intruder by 0.4 of its diameter"}}) {
    SCOPED_TRACE(name);
    std::vector<int> types(grains.size());
    for (std::size_t i = 0; i < grains.size(); ++i) types[i] = grains.radius[i] < 0.0016 ? 1 : 2;
    const std::filesystem::path bed = dir / "bed.data";
    write(bed, store::lammps_data_text(grains, types, 2, {0, 0.15, 0, 0.1, -0.0034, 0.0034}, name));
    const Outcome o = graindrag("run " + small + " --bed " + bed.string() + " --out " + (dir / "out.h5").string());
    EXPECT_EQ(o.status, 2) << o.err;
    EXPECT_NE(o.err.find(bed.string()), std::string::npos) << o.err;
    EXPECT_NE(o.err.find(mention), std::string::npos) << o.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out.h5"));
  }
}

// The numbers of a deck's lines that start with `head`, as words.
std::vector<std::vector<std::string>> lines_of(const std::string& deck, const std::string& head) {
  std::vector<std::vector<std::string>> out;
  std::istringstream in(deck);
  for (std::string l; std::getline(in, l);) {
    if (l.rfind(head, 0) != 0) continue;
    std::istringstream w(l);
    out.emplace_back();
    for (std::string s; w >> s;) out.back().push_back(s);
  }
  return out;
}
std::size_t at(const std::vector<std::string>& w, const std::string& word) {
  return static_cast<std::size_t>(std::find(w.begin(), w.end(), word) - w.begin());
}

class Exported : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = scratch("lammps-export-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));

    spec = to_spec(config, "small.toml");
    // Rows up to the config's expected surface, with room for its intruder: a bed a run from its data file can use.
    bed = bed_from_grains(spec, lattice(22, Intruder{spec.shape, 0.5 * spec.intruder_diameter, spec.start_x,
                                                     spec.intruder_height()}));
    store::write_bed(dir / "bed.h5", bed, config);
    const Outcome o = graindrag("export-lammps " + (dir / "bed.h5").string() + " --out " + (dir / "lmp").string());
    ASSERT_EQ(o.status, 0) << o.err;
    deck = read(dir / "lmp" / "bed.in");
  }
  std::filesystem::path dir;
  cfg::Config config = small_config();
  ReplicaSpec spec;
  Bed bed;
  std::string deck;
};

TEST_F(Exported, TheDataFileHoldsTheBedExactly) {
  const Particles q = store::read_lammps_data(dir / "lmp" / "bed.data", 0.4, spec.bed.width);
  ASSERT_EQ(q.size(), bed.grains.size());
  for (std::size_t i = 0; i < q.size(); ++i) {
    const std::size_t k = bed.grains.id[i];
    EXPECT_EQ(q.x[k], bed.grains.x[i]);
    EXPECT_EQ(q.y[k], bed.grains.y[i]);
    EXPECT_EQ(q.vx[k], bed.grains.vx[i]);
    EXPECT_EQ(q.vy[k], bed.grains.vy[i]);
    EXPECT_EQ(q.omega[k], bed.grains.omega[i]);
    EXPECT_EQ(q.radius[k], bed.grains.radius[i]);
    EXPECT_EQ(q.mass[k], bed.grains.mass[i]);
  }
}

TEST_F(Exported, TheDeckGivesBackTheConfigsContactLawTimeStepGravityAndWalls) {
  const double kappa = config.real("contact.kappa"), sigma = config.real("contact.sigma");
  // Types by increasing radius: 1 small, 2 large (docs/lammps.md).
  const std::array<double, 3> a{0, 0.5 * config.real("bed.d_small"), 0.5 * config.real("bed.d_large")},
      m{0, config.real("bed.m_small"), config.real("bed.m_large")};
  const auto pairs = lines_of(deck, "pair_coeff");
  ASSERT_EQ(pairs.size(), 3u);
  for (const auto& w : pairs) {
    const int i = std::stoi(w[1]), j = std::stoi(w[2]);
    const std::size_t h = at(w, "hertz");
    ASSERT_LT(h + 2, w.size());
    // LAMMPS: F = k_n sqrt(R_eff delta) delta + eta_n m_eff sqrt(R_eff delta) v_n (pair granular's documentation).
    const double r_eff = a[i] * a[j] / (a[i] + a[j]), m_eff = m[i] * m[j] / (m[i] + m[j]);
    EXPECT_NEAR(std::stod(w[h + 1]) * std::sqrt(r_eff), kappa, 1e-12 * kappa);
    EXPECT_NEAR(std::stod(w[h + 2]) * m_eff * std::sqrt(r_eff), sigma, 1e-12 * sigma);
    EXPECT_EQ(w[h + 3], "damping");
    EXPECT_EQ(w[h + 4], "viscoelastic");
    const std::size_t t = at(w, "linear_nohistory");
    ASSERT_LT(t + 2, w.size());
    EXPECT_EQ(std::stod(w[t + 2]), config.real("contact.mu_pp"));
    EXPECT_EQ(w.back(), "limit_damping") << "contact.clamp_normal = true";
  }
  EXPECT_EQ(std::stod(lines_of(deck, "timestep").at(0).at(1)), config.real("time.dt"));
  const auto gravity = lines_of(deck, "fix             gravity").at(0);
  EXPECT_EQ(std::stod(gravity.at(4)), config.real("gravity.g"));
  EXPECT_EQ(std::stoull(lines_of(deck, "run").at(0).at(1)), spec.drag_steps());
  // Walls: flat (R_eff = a, m_eff = m); the intruder: LAMMPS's cylinder curvature 2R, mu_pi.
  const double R = 0.5 * config.real("intruder.diameter");
  int walls = 0, intruders = 0;
  for (const auto& w : lines_of(deck, "fix")) {
    if (w.size() < 4 || (w[3] != "wall/gran" && w[3] != "wall/gran/region")) continue;
    const int type = std::stoi(w[2].substr(4));
    const bool intruder = w[3] == "wall/gran/region";
    const double r_eff = intruder ? a[type] * 2 * R / (a[type] + 2 * R) : a[type];
    const std::size_t h = at(w, "hertz"), t = at(w, "linear_nohistory");
    EXPECT_NEAR(std::stod(w[h + 1]) * std::sqrt(r_eff), kappa, 1e-12 * kappa) << w[1];
    EXPECT_NEAR(std::stod(w[h + 2]) * m[type] * std::sqrt(r_eff), sigma, 1e-12 * sigma) << w[1];
    EXPECT_EQ(std::stod(w[t + 2]), config.real(intruder ? "contact.mu_pi" : "contact.mu_pw")) << w[1];
    if (const std::size_t x = at(w, "xplane"); x + 2 < w.size()) {
      EXPECT_EQ(w[x + 1], "0");
      EXPECT_EQ(std::stod(w[x + 2]), config.real("bed.width"));
    }
    (intruder ? intruders : walls)++;
  }
  EXPECT_EQ(walls, 4);
  EXPECT_EQ(intruders, 2);
  const auto region = lines_of(deck, "region").at(0);
  EXPECT_EQ(std::stod(region.at(4)), spec.start_x);
  EXPECT_EQ(std::stod(region.at(5)), spec.intruder_height());
  EXPECT_EQ(std::stod(region.at(6)), R);
  const std::string travel = lines_of(deck, "variable        travel").at(0).at(3);  // "V*time"
  EXPECT_EQ(std::stod(travel.substr(0, travel.find('*'))), config.real("drag.speed"));
}

TEST_F(Exported, ARunFromTheDataFileIsTheRunFromTheBed) {
  const std::string data = (dir / "lmp" / "bed.data").string();
  for (const auto& [bed_file, out] : {std::pair{(dir / "bed.h5").string(), (dir / "a.h5").string()},
                                      std::pair{data, (dir / "b.h5").string()}}) {
    const Outcome o = graindrag("run " + small + " --bed " + bed_file + " --out " + out);
    ASSERT_EQ(o.status, 0) << o.err;
  }
  const io::h5::File a = io::h5::File::open((dir / "a.h5").string()), b = io::h5::File::open((dir / "b.h5").string());
  for (const char* name : {"drag_mean", "lift_mean", "contacts_mean", "surface_height"})
    EXPECT_EQ(a.root().open_group("summary").attr_f64(name), b.root().open_group("summary").attr_f64(name)) << name;
}

TEST_F(Exported, AFrameOfAResultIsExportedWithItsSpinsTheIntruderWhereItWasAndTheRestOfTheDrag) {
  const Outcome run = graindrag("run " + small + " --bed " + (dir / "bed.h5").string() + " --out " + (dir / "r.h5").string());
  ASSERT_EQ(run.status, 0) << run.err;
  const Outcome o = graindrag("export-lammps " + (dir / "r.h5").string() + " --out " + (dir / "f").string() + " --frame 1");
  ASSERT_EQ(o.status, 0) << o.err;
  // The frame as the result holds it (H5MD, docs/results.md).
  const io::h5::File f = io::h5::File::open((dir / "r.h5").string());
  const io::h5::Group all = f.root().open_group("particles/all");
  const std::vector<double> position = all.open_group("position").read<double>("value"),
                            velocity = all.open_group("velocity").read<double>("value"),
                            radius = all.open_group("radius").read<double>("value"),
                            omega = all.open_group("omega").read<double>("value"),
                            intruder = f.root().open_group("particles/intruder/position").read<double>("value"),
                            times = all.open_group("position").read<double>("time");
  const std::vector<std::int64_t> steps = all.open_group("position").read<std::int64_t>("step");
  const std::size_t n = bed.grains.size();
  const Particles q = store::read_lammps_data(dir / "f" / "r-frame1.data", 0.4, spec.bed.width);
  ASSERT_EQ(q.size(), n);
  std::size_t spinning = 0;
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(q.omega[i], omega[n + i]);  // the Velocities section's wz
    spinning += omega[n + i] != 0.0;
    EXPECT_EQ(q.x[i], position[2 * (n + i)]);
    EXPECT_EQ(q.y[i], position[2 * (n + i) + 1]);
    EXPECT_EQ(q.vx[i], velocity[2 * (n + i)]);
    EXPECT_EQ(q.vy[i], velocity[2 * (n + i) + 1]);
    EXPECT_EQ(q.radius[i], radius[n + i]);
    EXPECT_EQ(q.mass[i], q.radius[i] < 0.0016 ? config.real("bed.m_small") : config.real("bed.m_large"));
  }
  EXPECT_GT(spinning, n / 2);  // grains dragged aside turn
  const std::string frame_deck = read(dir / "f" / "r-frame1.in");
  // The intruder's centre of frame 1 (/particles/intruder/position), bit for bit: at x = start_x + V t up to the
  // rounding of its step-by-step motion.
  const auto region = lines_of(frame_deck, "region").at(0);
  EXPECT_EQ(std::stod(region.at(4)), intruder[2]);
  EXPECT_EQ(std::stod(region.at(5)), intruder[3]);
  EXPECT_NEAR(intruder[2], spec.start_x + spec.drag.speed * times[1], 1e-12);
  EXPECT_EQ(intruder[3], spec.intruder_height());
  EXPECT_EQ(std::stoll(lines_of(frame_deck, "run").at(0).at(1)), static_cast<long long>(spec.drag_steps()) - steps[1]);
  const Outcome no_frame = graindrag("export-lammps " + (dir / "r.h5").string() + " --out " + (dir / "g").string());
  EXPECT_EQ(no_frame.status, 2);
  EXPECT_NE(no_frame.err.find("--frame 0 .. 1"), std::string::npos) << no_frame.err;
}

// The bed of a config with `set` (a lattice, as the fixture's): its export exits 2 naming `key`, writing nothing.
::testing::AssertionResult export_refused(const std::string& name, const std::string& set, const std::string& key) {
  const auto other = scratch("lammps-" + name);
  const cfg::Config config = small_config({set});
  store::write_bed(other / "bed.h5", bed_from_grains(to_spec(config, "small.toml"), lattice()), config);
  const Outcome o = graindrag("export-lammps " + (other / "bed.h5").string() + " --out " + (other / "lmp").string());
  if (o.status != 2 || o.err.find(key) == std::string::npos || std::filesystem::exists(other / "lmp"))
    return ::testing::AssertionFailure() << "exit " << o.status << ": " << o.err;
  return ::testing::AssertionSuccess();
}

TEST_F(Exported, AHalfCircleIsRefusedWithNothingWritten) {
  EXPECT_TRUE(export_refused("half", "intruder.shape=half-circle", "intruder.shape"));
}

// A shared bed (bed.shared) holds no intruder: there is no scene to export until one is placed into it.
TEST_F(Exported, ASharedBedIsRefusedWithNothingWritten) {
  EXPECT_TRUE(export_refused("shared", "bed.shared=true", "bed.shared"));
}

TEST_F(Exported, AnOutputInAMissingDirectoryIsRefused) {
  const Outcome o = graindrag("export-lammps " + (dir / "bed.h5").string() + " --out " + (dir / "no" / "lmp").string());
  EXPECT_EQ(o.status, 2) << o.err;
  EXPECT_NE(o.err.find("--out"), std::string::npos) << o.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "no"));
}

// LAMMPS's forces at step 0 of a deck written for two grains meeting head on (no slip, so no friction) and a grain
// pressed on the intruder at rest (LAMMPS has no wall velocity yet at step 0): our law, evaluated by hand.
TEST(LammpsForces, TheDecksNormalForceIsOursGrainOnGrainAndGrainOnIntruder) {
  if (shell("command -v lmp >/dev/null 2>&1").status != 0) GTEST_SKIP() << "lmp (Debian package lammps) is not installed";
  const auto dir = scratch("lammps-forces");
  const cfg::Config config = small_config();
  const ReplicaSpec spec = to_spec(config, "small.toml");
  const double kappa = config.real("contact.kappa"), sigma = config.real("contact.sigma");
  const double a1 = 0.5 * config.real("bed.d_small"), a2 = 0.5 * config.real("bed.d_large"), R = 0.0127;
  const double delta = 2e-5, v = 0.3, delta_i = 3e-5;
  Particles p;
  p.add(0.09, 0.06, a1, config.real("bed.m_small"), 0.4 * config.real("bed.m_small") * a1 * a1);
  p.add(0.09 + a1 + a2 - delta, 0.06, a2, config.real("bed.m_large"), 0.4 * config.real("bed.m_large") * a2 * a2);
  p.vx[0] = v;  // towards grain 1
  p.add(spec.start_x + R + a1 - delta_i, spec.intruder_height(), a1, config.real("bed.m_small"),
        0.4 * config.real("bed.m_small") * a1 * a1);
  std::vector<int> type_of;
  const store::LammpsScene scene{"s.data", "two grains", store::lammps_types(p, type_of), spec.start_x,
                                 spec.intruder_height(), 1, 1e-5};
  write(dir / "s.data", store::lammps_data_text(p, type_of, 2, {0, 0.15, 0, 0.1, -0.01, 0.01}, "forces"));
  std::string deck = store::lammps_deck_text(spec, scene);
  deck = deck.substr(0, deck.find("\nrun ")) +
         "\ndump f all custom 1 forces.txt id fx\ndump_modify f format float %.17g sort id\nrun 0\n";
  write(dir / "s.in", deck);
  const Outcome o = shell("cd " + dir.string() + " && lmp -in s.in -log none 2>&1");  // err: all of it
  ASSERT_EQ(o.status, 0) << o.err;
  std::istringstream in(read(dir / "forces.txt"));
  std::map<int, double> fx;
  bool atoms = false;
  for (std::string l; std::getline(in, l);) {
    if (l.rfind("ITEM:", 0) == 0) {
      atoms = l.rfind("ITEM: ATOMS", 0) == 0;
      continue;
    }
    if (!atoms) continue;
    std::istringstream w(l);
    int id;
    double f;
    w >> id >> f;
    fx[id] = f;
  }
  ASSERT_EQ(fx.size(), 3u);
  // n from 1 to 0 is -x; v_n = (v_0 - v_1) . n_01 = -v: approaching, the damping adds to the repulsion.
  const double pair = kappa * std::pow(delta, 1.5) + sigma * v * std::sqrt(delta);
  EXPECT_NEAR(fx[1], -pair, 1e-12 * pair);
  EXPECT_NEAR(fx[2], pair, 1e-12 * pair);
  const double intruder = kappa * std::pow(delta_i, 1.5);
  EXPECT_NEAR(fx[3], intruder, 1e-12 * intruder);
}

// LAMMPS itself (Debian's `lammps`), when installed: it reads the data file and the deck, runs a few steps, and
// its per-atom masses are ours.
TEST_F(Exported, LammpsRunsAFewStepsOfTheDeckWithOurMasses) {
  if (shell("command -v lmp >/dev/null 2>&1").status != 0) GTEST_SKIP() << "lmp (Debian package lammps) is not installed";
  std::string few = deck.substr(0, deck.find("\nrun "));
  few += "\ndump masses all custom 5 masses.txt id mass radius x y\ndump_modify masses format float %.17g\nrun 5\n";
  write(dir / "lmp" / "few.in", few);
  const Outcome o = shell("cd " + (dir / "lmp").string() + " && lmp -in few.in -log none 2>&1");  // err: all of it
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_NE(o.err.find("5 steps with " + std::to_string(bed.grains.size()) + " atoms"), std::string::npos) << o.err;
  std::istringstream in(read(dir / "lmp" / "masses.txt"));
  std::string l;
  std::size_t rows = 0;
  for (bool atoms = false; std::getline(in, l);) {  // the first frame (step 0) only
    if (l.rfind("ITEM:", 0) == 0) {
      if (atoms) break;
      atoms = l.rfind("ITEM: ATOMS", 0) == 0;
      continue;
    }
    if (!atoms) continue;
    std::istringstream w(l);
    std::uint32_t id;
    double mass, radius;
    w >> id >> mass >> radius;
    for (std::size_t i = 0; i < bed.grains.size(); ++i)
      if (bed.grains.id[i] + 1 == id) {
        EXPECT_EQ(mass, bed.grains.mass[i]) << "atom " << id;
        EXPECT_EQ(radius, bed.grains.radius[i]) << "atom " << id;
        ++rows;
      }
  }
  EXPECT_EQ(rows, bed.grains.size());
}

}  // namespace
}  // namespace gd::test
