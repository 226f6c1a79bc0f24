#pragma once
// The one exception of the configuration library: a user's mistake in a config file, a sweep file or a --set.
#include <stdexcept>
#include <string>

namespace gd::cfg {

// what() is one line, "<source>: <message>", where source is "file.toml:line", "file.toml:line:column" or
// "--set". key() is the offending key, or empty when the text is not even TOML.
class Error : public std::runtime_error {
 public:
  Error(std::string source, std::string key, const std::string& message)
      : std::runtime_error(source + ": " + message), source_(std::move(source)), key_(std::move(key)) {}
  const std::string& source() const noexcept { return source_; }
  const std::string& key() const noexcept { return key_; }

 private:
  std::string source_, key_;
};

}  // namespace gd::cfg
