#pragma once
// A progress line on stderr for long runs: "label  12/300  4.0%  elapsed 1m02s  eta 24m51s".
// Redrawn in place on a terminal, one line per update (at most every few seconds) otherwise.
#include <chrono>
#include <string>

namespace forage {

class Progress {
 public:
  Progress(std::string label, long total);
  // Reports that `done` of `total` units are finished; `detail` is appended (e.g. "best 123").
  void update(long done, const std::string& detail = "");
  void finish(const std::string& detail = "");
  double elapsed_seconds() const;

  static std::string format_duration(double seconds);

 private:
  std::string label_;
  long total_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
  bool tty_;
  bool quiet_;
};

}  // namespace forage
