#include "experiments/cli/options.hpp"

#include <charconv>
#include <string>

#include <fmt/format.h>

#include "common/parallel.hpp"

namespace forage::cli {
namespace {

constexpr int kMaxThreads = 1024;

}  // namespace

CLI::Validator non_empty() {
  return CLI::Validator(
      [](const std::string& value) { return value.empty() ? "must not be empty" : std::string(); },
      "");
}

void add_threads_option(CLI::App& command, std::optional<int>& threads) {
  // Checked as the command line is parsed, before any file is read.
  const CLI::Validator in_range(
      [](const std::string& text) {
        int n = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
        const bool ok =
            ec == std::errc() && end == text.data() + text.size() && n >= 1 && n <= kMaxThreads;
        return ok ? std::string()
                  : fmt::format("must be between 1 and {}, got {}", kMaxThreads, text);
      },
      "");
  command.add_option("--threads,-j", threads, "Threads (default: all cores)")->check(in_range);
}

int backend_threads(const std::optional<int>& threads) {
  return threads.value_or(0);
}

int thread_count(const std::optional<int>& threads) {
  return threads.value_or(default_thread_count());
}

}  // namespace forage::cli
