#pragma once
// graindrag presets: the shipped configs (config/*.toml beside the sources), each with its first comment line.
namespace gd::app {
int presets_command();
}  // namespace gd::app
