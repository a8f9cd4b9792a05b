#pragma once
// Small helpers shared by the test files: scripted worlds and running the forage binary.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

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

}  // namespace forage::testing
