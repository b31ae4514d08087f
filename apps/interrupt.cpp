// SPDX-License-Identifier: GPL-3.0-or-later
#include "apps/interrupt.h"

#include <csignal>

namespace driftstrip::app {
namespace {
volatile std::sig_atomic_t g_signal = 0;
extern "C" void on_signal(int sig) { g_signal = sig; }
}  // namespace

void install_interrupt_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool interrupted() { return g_signal != 0; }

void check_interrupt() {
  if (g_signal) throw Interrupted();
}

}  // namespace driftstrip::app
