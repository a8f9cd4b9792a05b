#pragma once
// Graceful stops for long runs: SIGINT and SIGTERM set a flag that evolution loops check
// between generations, so the run ends on a complete checkpoint (a second signal exits at once).
namespace forage {

void install_stop_handlers();
bool stop_requested();
// For tests.
void request_stop();
void clear_stop_request();

}  // namespace forage
