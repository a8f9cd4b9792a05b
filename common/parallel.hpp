#pragma once
// Runs fn(i) for i in [0, n) on `threads` threads (dynamic scheduling: trials differ in length).
// Each call writes only its own result slot, so the outcome never depends on the thread count
// or the order in which work is picked up. The first exception thrown is rethrown after every
// thread has stopped.
#include <cstddef>
#include <functional>

namespace forage {

void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& fn);

// The thread count to use when the user did not say: every core, or this process's share of
// them when several processes share the machine (MPI ranks on one node).
int default_thread_count();
void set_processes_per_node(int processes);

}  // namespace forage
