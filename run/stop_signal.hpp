#pragma once

#include "core/eval/cancellation.hpp"

namespace evocpg {

// Cancelled by the first SIGINT/SIGTERM once install_stop_handlers() ran: no new task is
// started, the running ones are abandoned, and the generation they belong to is not
// committed. A second signal ends the process at once.
extern Cancellation stop_requested;
void install_stop_handlers();

// Waits `seconds`, or less once the stop signal has arrived: false then. What a command that
// looks again and again (status --watch, report --watch) waits with between looks.
bool wait_unless_stopped(double seconds);

}  // namespace evocpg
