add_library(forage_common
  atomic_file.cpp
  json_fields.cpp
  evaluation.cpp
  interrupt.cpp
  line_file.cpp
  parallel.cpp
  progress.cpp
  settings.cpp
  toml_reader.cpp
)
target_include_directories(forage_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(forage_common PUBLIC fmt::fmt tomlplusplus::tomlplusplus Threads::Threads
  ZLIB::ZLIB nlohmann_json::nlohmann_json)
