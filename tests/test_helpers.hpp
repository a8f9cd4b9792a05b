#pragma once
// Small helpers shared by the test files: scripted worlds and running the forage binary.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "arena/sensor_lanes.hpp"
#include "arena/world.hpp"

namespace forage::testing {

// A NeatFA evolution of a second or so: the smoke run of the evolution and MPI tests.
inline const char* kSmokeNeatfaEvolution = R"([evolution]
seed = 11
generations = 5
robots = 4
distributions = ["random"]
trials = 2
environments = "fixed"
final_trials = 2
[neat]
population_size = 16
[world]
duration_s = 90
)";

// A range sector's gap to the walls as SPEC 2 puts it, in double with libm: every wall along
// the sector's ray nearest to its normal, by the angles themselves (the reference of the
// sensor tests; the sensor itself finds the cosines without angles).
inline double spec_wall_gap(const WorldConfig& c, const RobotPose& p, int sector) {
  const double r = c.robot_radius_m, h = c.arena_half_m;
  const double dist[4] = {h - p.position.x, h - p.position.y, h + p.position.x, h + p.position.y};
  double gap = c.range_reach_m;
  for (int w = 0; w < 4; ++w) {
    const double normal_rel = wrap_angle(w * 0.5 * kPi - p.heading_rad);
    const double phi =
        std::max(0.0, std::abs(wrap_angle(normal_rel - kEyeOffsets[sector])) - 0.25 * kPi);
    if (phi < 0.5 * kPi) gap = std::min(gap, std::max(0.0, dist[w] / std::cos(phi) - r));
  }
  return gap;
}

// A world with hand-placed seeds and robots.
inline std::unique_ptr<World> scripted_world(const WorldConfig& config, std::vector<Vec2> seeds,
                                             std::vector<RobotPose> poses,
                                             PhysicsKind physics = PhysicsKind::kinematic) {
  static thread_local std::vector<Vec2> seed_store;
  static thread_local std::vector<RobotPose> pose_store;
  seed_store = std::move(seeds);
  pose_store = std::move(poses);
  WorldSetup s;
  s.config = &config;
  s.seeds = &seed_store;
  s.poses = &pose_store;
  s.physics = physics;
  s.pheromone_decay_per_s = config.pheromone_decay_per_s;
  s.sensing = {config.pickup_radius_m, 1};
  return std::make_unique<World>(s);
}

struct CommandResult {
  int status = 0;
  std::string out;
  std::string err;
};

// Runs `forage ARGS` (the built binary), capturing stdout and stderr.
inline CommandResult run_forage(const std::string& args) {
  // One stderr file per process and call: test processes run in parallel.
  static int calls = 0;
  const std::string err_file = ::testing::TempDir() + "forage_stderr_" +
                               std::to_string(::getpid()) + "_" + std::to_string(++calls) + ".txt";
  const std::string cmd = std::string(FORAGE_BINARY) + " " + args + " 2>" + err_file;
  CommandResult r;
  FILE* p = ::popen(cmd.c_str(), "r");
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int st = ::pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  FILE* e = std::fopen(err_file.c_str(), "r");
  if (e) {
    while ((n = std::fread(buf.data(), 1, buf.size(), e)) > 0) r.err.append(buf.data(), n);
    std::fclose(e);
  }
  std::remove(err_file.c_str());
  return r;
}

// Starts `forage ARGS...` (the built binary) as a child process with FORAGE_QUIET set, its
// stdout and stderr sent to the files named (empty: inherited); returns its pid, for a test
// that signals it mid-run. wait_for() collects it.
inline pid_t start_forage(const std::vector<std::string>& args, const std::string& out_file = "",
                          const std::string& err_file = "") {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setenv("FORAGE_QUIET", "1", 1);
    if (!out_file.empty() && !std::freopen(out_file.c_str(), "w", stdout)) ::_exit(126);
    if (!err_file.empty() && !std::freopen(err_file.c_str(), "w", stderr)) ::_exit(126);
    std::vector<char*> argv{const_cast<char*>("forage")};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(FORAGE_BINARY, argv.data());
    ::_exit(127);
  }
  return pid;
}

// Waits for a child; returns its exit status, or minus the signal that ended it.
inline int wait_for(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

// Runs `forage ARGS` expecting a user error: status 2 and one line on stderr, starting
// "forage: error: " and holding `fragment`. Returns the result for further checks.
inline CommandResult expect_user_error(const std::string& args, const std::string& fragment) {
  const CommandResult r = run_forage(args);
  EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
  EXPECT_EQ(r.err.rfind("forage: error: ", 0), 0u) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(fragment), std::string::npos)
      << "expected '" << fragment << "' from " << args << "\n"
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << "\n" << r.err;
  return r;
}

// Writes `contents` to the test temporary folder as `name` (unique across the test programs,
// which run in parallel) and returns its path.
inline std::string temp_file(const std::string& name, const std::string& contents) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path, std::ios::binary) << contents;
  return path;
}

}  // namespace forage::testing
