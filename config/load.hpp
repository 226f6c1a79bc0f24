#pragma once
// Reading a config: the schema's defaults, then the file, then each --set in order (the last one wins).
//
// In a file a key may be written as a table ([drag] speed = 1), a dotted key (drag.speed = 1) or a quoted
// dotted key ("drag.speed" = 1, as sweep files write them); writing the same key twice is an error.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "config/config.hpp"
#include "config/schema.hpp"

namespace gd::cfg {

// "key=value", with the value in TOML (2.06, true, [0.1, 0.2], "text"). For a string key, text that does
// not start with a quote is the string itself: intruder.shape=half-circle. Errors name the source "--set".
Override parse_set(const Schema& schema, std::string_view assignment);

// toml is the text of a config file; source_name names it in errors.
Config parse(const Schema& schema, std::string_view toml, std::string_view source_name,
             const std::vector<std::string>& sets = {});

Config load(const Schema& schema, const std::filesystem::path& file, const std::vector<std::string>& sets = {});

// A config this program wrote (Config::to_toml, stored in a result, a bed, a sweep directory): a key declared
// later that it leaves out is at the value it was made with (KeySpec::absent), not at today's default.
Config parse_stored(const Schema& schema, std::string_view toml, std::string_view source_name);
// Several files in order, each key taking the value of the last file that sets it (a sweep variant's base
// followed by its overlay, config/sweep_file.hpp).
Config load(const Schema& schema, const std::vector<std::filesystem::path>& files,
            const std::vector<std::string>& sets = {});

// The whole of a regular file, or an Error naming it "cannot read file" (bad input, like any other).
std::string read_text(const std::filesystem::path& file);

}  // namespace gd::cfg
