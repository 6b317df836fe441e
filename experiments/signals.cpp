#include "experiments/signals.h"

#include <csignal>

namespace gin::experiments {
namespace {
volatile std::sig_atomic_t g_stop = 0;

extern "C" void on_stop_signal(int) {
  if (g_stop < 2) g_stop = g_stop + 1;
}
}  // namespace

void install_stop_handlers() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

StopRequest stop_requested() { return static_cast<StopRequest>(g_stop); }

void clear_stop_request() { g_stop = 0; }

}  // namespace gin::experiments
