#pragma once
// A progress line on stderr for long runs: "label  12/300  4.0%  elapsed 1m02s  eta 24m51s".
// Redrawn in place on a terminal, one line per update (at most every few seconds) otherwise.
#include <chrono>
#include <string>

namespace forage {

class Progress {
 public:
  Progress(std::string label, long total);
  // A resumed run: `done` units were finished before this process began.
  void resume_at(long done) { done_at_start_ = done; }
  // Reports that `done` of `total` units are finished; `detail` is appended (e.g. "best 123").
  void update(long done, const std::string& detail = "");
  void finish(const std::string& detail = "");
  double elapsed_seconds() const;

  static std::string format_duration(double seconds);
  // Seconds left at the rate of this process's own work: the units a resumed run finished
  // before (`done_at_start`) took no time here, so they do not count toward the rate. NaN
  // until one unit is done here.
  static double remaining_seconds(double elapsed, long done, long total, long done_at_start);

 private:
  std::string label_;
  long total_;
  long done_at_start_ = 0;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
  bool tty_;
  bool quiet_;
};

}  // namespace forage
