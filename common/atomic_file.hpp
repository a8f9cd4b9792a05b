#pragma once
// Files that matter are replaced atomically: written to a temporary file in the same folder,
// flushed to disk, then renamed over the target. A reader (or a crash) sees the old version or
// the new one, never a torn one.
#include <filesystem>
#include <string>
#include <string_view>

namespace forage {

void write_file_atomically(const std::filesystem::path& path, std::string_view contents);

// Appends a line (a newline is added) and flushes it to disk: for logs such as generations.csv,
// where a crash may lose at most the line being written.
void append_line_durably(const std::filesystem::path& path, std::string_view line);

// Reads a whole file; a missing or unreadable file is a UserError naming it.
std::string read_file(const std::filesystem::path& path);

// A UserError naming `path` unless it is a regular file (or a symbolic link to one), saying what
// it is instead: missing, a folder, a FIFO, a device... (a FIFO would block the read forever).
void require_regular_file(const std::filesystem::path& path);

}  // namespace forage
