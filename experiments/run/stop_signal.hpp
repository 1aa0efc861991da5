#pragma once

#include "core/eval/cancellation.hpp"

namespace evocpg {

// Cancelled by the first SIGINT/SIGTERM once install_stop_handlers() ran: no new task is
// started, the running ones are abandoned, and the generation they belong to is not
// committed. A second signal ends the process at once.
extern Cancellation stop_requested;
void install_stop_handlers();

}  // namespace evocpg
