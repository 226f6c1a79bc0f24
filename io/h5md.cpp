#include "io/h5md.hpp"

#include <pwd.h>
#include <unistd.h>

#include <cstdlib>
#include <vector>

#include "io/provenance.hpp"

namespace gd::io {

std::string author_name() {
  if (const char* given = std::getenv("GRAINDRAG_AUTHOR"); given && *given) return given;
  if (const passwd* pw = getpwuid(geteuid())) {
    // GECOS: "Real Name,room,phone,...".
    const std::string gecos = pw->pw_gecos ? pw->pw_gecos : "";
    const std::string real = gecos.substr(0, gecos.find(','));
    if (!real.empty()) return real;
    if (pw->pw_name && *pw->pw_name) return pw->pw_name;
  }
  return "unknown";
}

void write_h5md_metadata(h5::Group root) {
  const h5::Group h5md = root.group("h5md");
  h5md.set_attr("version", std::vector<std::int64_t>{1, 1});
  h5md.group("author").set_attr("name", author_name());
  const h5::Group creator = h5md.group("creator");
  creator.set_attr("name", "graindrag");
  creator.set_attr("version", project_version());
  const h5::Group units = h5md.group("modules/units");
  units.set_attr("version", std::vector<std::int64_t>{1, 0});
  units.set_attr("system", "SI");
}

}  // namespace gd::io
