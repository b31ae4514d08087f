// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file interrupt.h
/// Ctrl-C (SIGINT) and SIGTERM set a flag instead of killing the program, so that a file being
/// written is finished and renamed, and a long run stops at the next wave with its temporary
/// output removed. The flag is the one piece of process-wide state: signals leave no other way.
#include <stdexcept>

namespace driftstrip::app {

/// Thrown at the next check after SIGINT or SIGTERM; the program exits with status 130.
struct Interrupted : std::runtime_error {
  Interrupted() : std::runtime_error("interrupted") {}
};

/// Install the handlers (once, from main).
void install_interrupt_handlers();
/// @throws Interrupted if a signal arrived
void check_interrupt();
/// @return true once a signal arrived (for polling from worker threads)
bool interrupted();

}  // namespace driftstrip::app
