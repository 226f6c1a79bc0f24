#include "store/lammps_data.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <fmt/format.h>

#include "store/mismatch.hpp"

namespace gd::store {

namespace {

// As LAMMPS's AtomVecSphere evaluates it, operation for operation, so that the density we write gives our mass.
double sphere_volume(double r) { return 4.0 * std::numbers::pi / 3.0 * r * r * r; }

// The sections read_data may hold after the header; only Atoms and Velocities carry what a bed needs.
bool is_section(std::string_view s) {
  for (std::string_view name : {"Atoms", "Velocities", "Masses", "Pair Coeffs", "PairIJ Coeffs", "Bonds", "Angles",
                                "Dihedrals", "Impropers", "Ellipsoids", "Lines", "Triangles", "Bodies"})
    if (s == name) return true;
  return false;
}

std::string_view trimmed(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::vector<std::string_view> words(std::string_view s) {
  std::vector<std::string_view> out;
  for (std::size_t i = 0; i < s.size();) {
    const auto b = s.find_first_not_of(" \t\r", i);
    if (b == std::string_view::npos) break;
    const auto e = std::min(s.find_first_of(" \t\r", b), s.size());
    out.push_back(s.substr(b, e - b));
    i = e;
  }
  return out;
}

class Reader {
 public:
  explicit Reader(const std::filesystem::path& path) : path_(path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Mismatch(path.string() + ": cannot be read");
    std::ostringstream s;
    s << in.rdbuf();
    text_ = s.str();
    for (std::size_t i = 0; i <= text_.size();) {
      const auto e = std::min(text_.find('\n', i), text_.size());
      lines_.emplace_back(std::string_view(text_).substr(i, e - i));
      i = e + 1;
    }
  }

  [[noreturn]] void fail(std::size_t line, const std::string& what) const {
    throw Mismatch(fmt::format("{}:{}: {}", path_.string(), line + 1, what));
  }

  // The next line that is not blank once its comment is removed (its index in lines_), or none at the end.
  std::optional<std::size_t> next() {
    while (at_ < lines_.size()) {
      const std::size_t k = at_++;
      if (!trimmed(content(k)).empty()) return k;
    }
    return std::nullopt;
  }
  std::string_view content(std::size_t k) const { return lines_[k].substr(0, lines_[k].find('#')); }
  std::string_view comment(std::size_t k) const {
    const auto h = lines_[k].find('#');
    return h == std::string_view::npos ? std::string_view{} : trimmed(lines_[k].substr(h + 1));
  }
  void skip_title() { at_ = 1; }

  double real(std::size_t k, std::string_view w, std::string_view what) const {
    double v = 0;
    const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
    if (ec != std::errc{} || end != w.data() + w.size() || !std::isfinite(v))
      fail(k, fmt::format("{} '{}' is not a finite number", what, w));
    return v;
  }
  static bool is_integer(std::string_view w) {
    long long v = 0;
    const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
    return ec == std::errc{} && end == w.data() + w.size();
  }
  long long integer(std::size_t k, std::string_view w, std::string_view what) const {
    long long v = 0;
    const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
    if (ec != std::errc{} || end != w.data() + w.size()) fail(k, fmt::format("{} '{}' is not an integer", what, w));
    return v;
  }

 private:
  std::filesystem::path path_;
  std::string text_;
  std::vector<std::string_view> lines_;
  std::size_t at_ = 0;
};

struct Atom {
  double diameter, density, x, y;
  double vx = 0, vy = 0, wz = 0;
  bool moving = false;  // a Velocities line was read
};

}  // namespace

double lammps_density(double mass, double radius) {
  const double v = sphere_volume(radius);
  const double guess = mass / v;
  // The quotient is within an ulp or two of a density whose product is the mass exactly, when there is one.
  double down = guess, up = guess;
  for (int k = 0; k < 4; ++k, down = std::nextafter(down, 0.0), up = std::nextafter(up, HUGE_VAL)) {
    if (down * v == mass) return down;
    if (up * v == mass) return up;
  }
  return guess;
}

std::string lammps_data_text(const Particles& p, const std::vector<int>& types, int ntypes, const LammpsBox& box,
                             std::string_view title) {
  std::string out = fmt::format("{}\n\n{} atoms\n{} atom types\n\n{} {} xlo xhi\n{} {} ylo yhi\n{} {} zlo zhi\n\n",
                                title, p.size(), ntypes, box.xlo, box.xhi, box.ylo, box.yhi, box.zlo, box.zhi);
  out += "Atoms # sphere\n\n";
  for (std::size_t i = 0; i < p.size(); ++i)
    out += fmt::format("{} {} {} {} {} {} 0\n", p.id[i] + 1, types[i], 2 * p.radius[i],
                       lammps_density(p.mass[i], p.radius[i]), p.x[i], p.y[i]);
  out += "\nVelocities\n\n";
  for (std::size_t i = 0; i < p.size(); ++i)
    out += fmt::format("{} {} {} 0 0 0 {}\n", p.id[i] + 1, p.vx[i], p.vy[i], p.omega[i]);
  return out;
}

bool is_lammps_data(const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  if (ext == ".data" || ext == ".lmp") return true;
  std::ifstream in(path, std::ios::binary);
  char signature[8] = {};
  in.read(signature, sizeof signature);
  if (!in || std::string_view(signature, 8) == "\x89HDF\r\n\x1a\n") return false;
  // The header (after the title line) of a data file starts with counts such as "4000 atoms".
  in.seekg(0);
  std::string line;
  std::getline(in, line);
  for (int k = 0; k < 8 && std::getline(in, line); ++k) {
    const std::vector<std::string_view> w = words(line.substr(0, line.find('#')));
    if (w.size() == 2 && w[1] == "atoms") return true;
  }
  return false;
}

Particles read_lammps_data(const std::filesystem::path& path, double inertia_factor, double width) {
  Reader r(path);
  r.skip_title();
  long long atoms = -1, ntypes = -1;
  bool box_x = false, box_y = false;
  std::optional<std::size_t> k = r.next();
  for (; k && !is_section(trimmed(r.content(*k))); k = r.next()) {
    const std::vector<std::string_view> w = words(r.content(*k));
    if (w.size() == 2 && w[1] == "atoms") {
      atoms = r.integer(*k, w[0], "the number of atoms");
    } else if (w.size() == 3 && w[1] == "atom" && w[2] == "types") {
      ntypes = r.integer(*k, w[0], "the number of atom types");
    } else if (w.size() == 4 && w[3].size() == 3 && w[2].size() == 3 && w[2].substr(1) == "lo" &&
               w[3].substr(1) == "hi" && w[2][0] == w[3][0] && (w[2][0] == 'x' || w[2][0] == 'y' || w[2][0] == 'z')) {
      if (!(r.real(*k, w[0], "the box's lower bound") < r.real(*k, w[1], "the box's upper bound")))
        r.fail(*k, "the box's lower bound is not below its upper bound");
      box_x = box_x || w[2][0] == 'x';
      box_y = box_y || w[2][0] == 'y';
    } else if (w.size() >= 2 && Reader::is_integer(w[0]) && r.integer(*k, w[0], "the count") == 0 &&
               std::all_of(w.begin() + 1, w.end(), [](std::string_view x) {
                 return std::all_of(x.begin(), x.end(), [](char c) { return std::isalpha(static_cast<unsigned char>(c)); });
               })) {
      // "0 bonds" and the like: nothing of a kind we do not read.
    } else {
      r.fail(*k, fmt::format("'{}' is not a header line graindrag reads (it reads atoms, atom types and the box)",
                             trimmed(r.content(*k))));
    }
  }
  if (atoms < 1) r.fail(k.value_or(0), "the header does not give a positive number of atoms ('N atoms')");
  if (ntypes < 1) r.fail(k.value_or(0), "the header does not give the number of atom types ('N atom types')");
  if (!box_x || !box_y) r.fail(k.value_or(0), "the header does not give the box (xlo xhi, ylo yhi)");

  std::map<long long, Atom> by_id;
  bool have_atoms = false;
  while (k) {
    const std::size_t head = *k;
    const std::string_view section = trimmed(r.content(head));
    const std::size_t rows = section == "PairIJ Coeffs" ? static_cast<std::size_t>(ntypes * (ntypes + 1) / 2)
                             : section == "Atoms" || section == "Velocities" ? static_cast<std::size_t>(atoms)
                                                                             : static_cast<std::size_t>(ntypes);
    if (section == "Atoms" && !r.comment(head).empty() && words(r.comment(head)).front() != "sphere")
      r.fail(head, fmt::format("atom style '{}': graindrag reads atom_style sphere", r.comment(head)));
    if (section != "Atoms" && section != "Velocities" && section != "Masses" && section != "Pair Coeffs" &&
        section != "PairIJ Coeffs")
      r.fail(head, fmt::format("section '{}': a bed of disks has only Atoms and Velocities", section));
    if (section == "Atoms") have_atoms = true;
    for (std::size_t row = 0; row < rows; ++row) {
      k = r.next();
      if (!k || is_section(trimmed(r.content(*k))))
        r.fail(k.value_or(head), fmt::format("section {} has {} lines, the header says {}", section, row, rows));
      const std::vector<std::string_view> w = words(r.content(*k));
      if (section == "Atoms") {
        if (w.size() != 7 && w.size() != 10)
          r.fail(*k, fmt::format("an atom_style sphere line has 7 values (id type diameter density x y z) or 10 "
                                 "(with image flags), not {}", w.size()));
        const long long id = r.integer(*k, w[0], "atom id"), type = r.integer(*k, w[1], "atom type");
        if (id < 1) r.fail(*k, fmt::format("atom id {} is not positive", id));
        if (by_id.count(id)) r.fail(*k, fmt::format("atom id {} appears twice", id));
        if (type < 1 || type > ntypes) r.fail(*k, fmt::format("atom type {} is not in 1 .. {}", type, ntypes));
        Atom a{r.real(*k, w[2], "diameter"), r.real(*k, w[3], "density"), r.real(*k, w[4], "x"),
               r.real(*k, w[5], "y")};
        if (!(a.diameter > 0)) r.fail(*k, fmt::format("diameter {} is not positive", w[2]));
        if (!(a.density > 0)) r.fail(*k, fmt::format("density {} is not positive", w[3]));
        if (r.real(*k, w[6], "z") != 0) r.fail(*k, fmt::format("z = {}: a 2D bed has every atom at z = 0", w[6]));
        if (a.x < 0 || a.x > width || a.y < 0)
          r.fail(*k, fmt::format("atom {} at x = {} m, y = {} m is outside the container (0 <= x <= bed.width = {} m, "
                                 "y >= 0)", id, a.x, a.y, width));
        by_id.emplace(id, a);
      } else if (section == "Velocities") {
        if (w.size() != 7) r.fail(*k, fmt::format("a Velocities line has 7 values (id vx vy vz wx wy wz), not {}", w.size()));
        const long long id = r.integer(*k, w[0], "atom id");
        const auto it = by_id.find(id);
        if (it == by_id.end()) r.fail(*k, fmt::format("atom id {} has a velocity but no Atoms line before", id));
        if (it->second.moving) r.fail(*k, fmt::format("atom id {} has two velocities", id));
        if (r.real(*k, w[3], "vz") != 0 || r.real(*k, w[4], "wx") != 0 || r.real(*k, w[5], "wy") != 0)
          r.fail(*k, "vz, wx and wy must be 0 in a 2D bed");
        it->second.vx = r.real(*k, w[1], "vx");
        it->second.vy = r.real(*k, w[2], "vy");
        it->second.wz = r.real(*k, w[6], "wz");
        it->second.moving = true;
      }
    }
    k = r.next();
    if (k && !is_section(trimmed(r.content(*k))))
      r.fail(*k, fmt::format("section {} has more lines than the {} the header says", section, rows));
  }
  if (!have_atoms) r.fail(0, "there is no Atoms section");

  Particles p;
  for (const auto& [id, a] : by_id) {
    const double radius = 0.5 * a.diameter, mass = a.density * sphere_volume(radius);
    p.add(a.x, a.y, radius, mass, inertia_factor * mass * radius * radius);
    p.vx.back() = a.vx;
    p.vy.back() = a.vy;
    p.omega.back() = a.wz;
  }
  return p;
}

}  // namespace gd::store
