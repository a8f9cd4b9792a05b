#include "common/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <fmt/format.h>

namespace forage {

Progress::Progress(std::string label, long total)
    : label_(std::move(label)),
      total_(total),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_ - std::chrono::hours(1)),
      tty_(::isatty(STDERR_FILENO) != 0),
      quiet_(std::getenv("FORAGE_QUIET") != nullptr) {}

double Progress::elapsed_seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

std::string Progress::format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  if (s >= 3600) return fmt::format("{}h{:02}m", s / 3600, (s / 60) % 60);
  if (s >= 60) return fmt::format("{}m{:02}s", s / 60, s % 60);
  return fmt::format("{}s", s);
}

double Progress::remaining_seconds(double elapsed, long done, long total, long done_at_start) {
  const long done_here = done - done_at_start;
  if (done_here <= 0) return NAN;
  return elapsed * static_cast<double>(total - done) / static_cast<double>(done_here);
}

void Progress::update(long done, const std::string& detail) {
  if (quiet_) return;
  const auto now = std::chrono::steady_clock::now();
  const auto min_gap = tty_ ? std::chrono::milliseconds(200) : std::chrono::milliseconds(5000);
  if (done < total_ && now - last_print_ < min_gap) return;
  last_print_ = now;
  const double elapsed = elapsed_seconds();
  const double eta = remaining_seconds(elapsed, done, total_, done_at_start_);
  const std::string line =
      fmt::format("{}  {}/{}  {:.1f}%  elapsed {}  eta {}{}{}", label_, done, total_,
                  total_ > 0 ? 100.0 * done / total_ : 100.0, format_duration(elapsed),
                  format_duration(eta), detail.empty() ? "" : "  ", detail);
  if (tty_) {
    std::fprintf(stderr, "\r\033[K%s", line.c_str());
  } else {
    std::fprintf(stderr, "%s\n", line.c_str());
  }
  std::fflush(stderr);
}

void Progress::finish(const std::string& detail) {
  if (quiet_) return;
  last_print_ = std::chrono::steady_clock::now() - std::chrono::hours(1);
  update(total_, detail);
  if (tty_) std::fprintf(stderr, "\n");
}

}  // namespace forage
