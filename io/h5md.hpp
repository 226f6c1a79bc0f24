#pragma once
// The H5MD 1.1 metadata of a file (https://www.nongnu.org/h5md/h5md.html): /h5md with the specification's
// version, the author (a person), the creator (graindrag) and the units module, which says that the `unit`
// attributes follow its notation in the SI system.
#include <string>

#include "io/h5.hpp"

namespace gd::io {

// The person responsible for the run: $GRAINDRAG_AUTHOR, else the real name of the user's account (its GECOS
// field), else the login name, else "unknown".
std::string author_name();

void write_h5md_metadata(h5::Group root);

}  // namespace gd::io
