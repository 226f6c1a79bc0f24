#pragma once
// The manifest: the plan of a sweep directory as text (manifest.tsv), written once when the directory is
// made, so that every later run on it can check it is continuing the same sweep, and `status` and
// `aggregate` can work from the directory alone.
#include <filesystem>

#include "sweep/layout.hpp"
#include "sweep/plan.hpp"

namespace gd::sweep {

// Tab-separated lines: a comment header, "source" (the sweep file, for people; not compared; escaped, so
// that a newline or tab in its path does not break the lines: sweep/text.hpp escaped_field), the extra
// keys, one line per bed and one per replica. The same plan gives the same bytes, "source" aside.
std::string manifest_text(const PlanTable& table, const std::filesystem::path& source);
PlanTable parse_manifest(std::string_view text, const std::string& name);  // std::runtime_error if corrupt
PlanTable read_manifest(const Layout& layout);

// Checks that the directory's manifest is `plan`'s: a cfg::Error naming the manifest and the first difference
// (the key, when the base config or [set] changed) when not.
void check_manifest(const Layout& layout, const Plan& plan, const std::filesystem::path& source);

// Every check create_or_check makes, changing nothing (for --dry-run): a cfg::Error when `layout` cannot be
// `plan`'s directory. True when it already is (it has plan's manifest), false when it is new or empty.
bool check_directory(const Layout& layout, const Plan& plan, const std::filesystem::path& source);

// Makes the sweep directory for `plan` (or checks an existing one): a cfg::Error when it holds files that
// are not a sweep's.
void create_or_check(const Layout& layout, const Plan& plan, const std::filesystem::path& source);

}  // namespace gd::sweep
