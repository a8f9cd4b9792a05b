#include "common/interrupt.hpp"

#include <csignal>
#include <cstdlib>

#include <atomic>

namespace forage {
namespace {

std::atomic<bool> g_stop{false};

extern "C" void on_stop_signal(int sig) {
  if (g_stop.exchange(true)) std::_Exit(128 + sig);
}

}  // namespace

void install_stop_handlers() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
}

bool stop_requested() {
  return g_stop.load();
}
void request_stop() {
  g_stop = true;
}
void clear_stop_request() {
  g_stop = false;
}

}  // namespace forage
