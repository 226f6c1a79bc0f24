# Configuration: a schema of keys, validated configs from TOML files and --set, canonical TOML, sweep files.
# toml++ is private: only toml_input.cpp and its users here see it. Include as "config/<header>.hpp".
add_library(graindrag_config STATIC
  config.cpp
  load.cpp
  schema.cpp
  schema_doc.cpp
  sweep_file.cpp
  toml_input.cpp
  value.cpp
)
target_include_directories(graindrag_config PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(graindrag_config PRIVATE tomlplusplus::tomlplusplus)
