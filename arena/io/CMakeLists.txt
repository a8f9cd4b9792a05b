# The arena's files: traces (JSON lines, gzip), the world configuration's TOML and the rule
# sets as JSON. Apart from forage_arena, so that the simulation core reads and writes nothing.
add_library(forage_arena_io rules_json.cpp trace_reader.cpp trace_writer.cpp world_config.cpp)
target_link_libraries(forage_arena_io PUBLIC forage_arena nlohmann_json::nlohmann_json
  tomlplusplus::tomlplusplus ZLIB::ZLIB)
