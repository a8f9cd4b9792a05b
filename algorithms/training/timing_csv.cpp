#include "algorithms/training/timing_csv.hpp"

#include <cstdio>
#include <sstream>

#include <fmt/format.h>

#include "common/atomic_file.hpp"

namespace forage {

std::string timing_csv_line(std::size_t generation, double wall_seconds) {
  return fmt::format("{},{:.3f}", generation, wall_seconds);
}

std::vector<double> read_timing_csv(const std::filesystem::path& path, std::size_t generations) {
  std::vector<double> wall(generations, 0.0);
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return wall;
  std::istringstream in(read_file(path));
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::size_t g = 0;
    double seconds = 0;
    if (std::sscanf(line.c_str(), "%zu,%lf", &g, &seconds) == 2 && g < generations) {
      wall[g] = seconds;
    }
  }
  return wall;
}

}  // namespace forage
