#pragma once
// An input file that does not belong to the run reading it: not a graindrag file of the expected kind, or
// written for another configuration. Bad input (exit status 2), never a result.
#include <filesystem>
#include <stdexcept>
#include <string>

#include "io/h5.hpp"

namespace gd::store {

class Mismatch : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// read(), with an HDF5 error on the way (not an HDF5 file, a group or attribute missing) turned into a
// Mismatch naming the file and what it should have been.
template <class Read>
auto read_input(const std::filesystem::path& path, const std::string& kind, Read&& read) {
  try {
    return read();
  } catch (const io::h5::Error& e) {
    throw Mismatch(path.string() + " is not " + kind + " (" + e.what() + ")");
  }
}

}  // namespace gd::store
