#pragma once

#include <pthread.h>
#include <signal.h>

namespace evocpg::testing {

// Blocks SIGTERM in the calling thread and every thread it starts afterwards (Cyclone's
// included), so that only a thread waiting for it with sigwait takes it: the first thing a
// test program's main does. Returns the set to wait for.
inline sigset_t block_sigterm() {
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  return signals;
}

}  // namespace evocpg::testing
