#pragma once
// Options that several commands share, and the checks that go with them. An option left out
// is an empty std::optional, or for a file or folder an empty string that nobody can type
// (non_empty() refuses it), never a value a user could also type: a typed 0 or "" is checked
// like any other value instead of silently meaning "the default".
#include <optional>

#include <CLI/CLI.hpp>

namespace forage::cli {

// A validator refusing an empty value ("--out ''"), for options naming a file or a folder.
CLI::Validator non_empty();

// Adds --threads,-j to `command`: threads per process, 1 to 1024; without it, every core.
void add_threads_option(CLI::App& command, std::optional<int>& threads);

// The --threads value for make_backend: 0 when it was not given, make_backend's "each process
// its share of its node's cores" (under MPI each rank works that out on its own node).
int backend_threads(const std::optional<int>& threads);
// The --threads value as this process's thread count.
int thread_count(const std::optional<int>& threads);

}  // namespace forage::cli
