#pragma once
// Line-oriented files (JSON lines), gzip-compressed when the name ends in ".gz".
//
// A LineWriter writes to a temporary file beside the target and renames it over the target only
// on commit(), so a file under the real name is always complete; a writer destroyed before
// commit() (an error, an exception) removes its temporary. A LineReader reads plain and gzip
// files alike and turns corrupt or truncated data into UserErrors naming the file and line.
#include <zlib.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace forage {

bool has_gzip_name(const std::filesystem::path& path);

class LineWriter {
 public:
  explicit LineWriter(std::filesystem::path path);
  ~LineWriter();
  LineWriter(const LineWriter&) = delete;
  LineWriter& operator=(const LineWriter&) = delete;

  // Appends `line` and a newline.
  void write_line(std::string_view line);
  // Flushes to disk and renames the temporary over the target.
  void commit();
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::string temp_;
  int fd_ = -1;
  gzFile gz_ = nullptr;
};

class LineReader {
 public:
  explicit LineReader(std::filesystem::path path);
  ~LineReader();
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;

  // The next line without its newline; false at the end of the file. A last line without a
  // newline means the file was cut short: a UserError.
  bool next(std::string& line);
  // 1-based number of the line last returned (for error messages).
  int64_t line_number() const { return line_number_; }
  const std::filesystem::path& path() const { return path_; }

  // Longest line accepted: a file without newlines (binary data, say) is not read whole.
  static constexpr std::size_t kMaxLineBytes = 64u << 20;

 private:
  bool refill();

  std::filesystem::path path_;
  gzFile gz_ = nullptr;
  std::string buffer_;
  std::size_t pos_ = 0;
  bool eof_ = false;
  int64_t line_number_ = 0;
};

}  // namespace forage
