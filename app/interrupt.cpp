#include "app/interrupt.h"

namespace rubsim {

namespace {

volatile std::sig_atomic_t g_stop = 0;

extern "C" void on_interrupt(int signal) {
  if (g_stop != 0) {  // the second signal: its default action, at once
    std::signal(signal, SIG_DFL);
    std::raise(signal);
    return;
  }
  g_stop = signal;
}

}  // namespace

const volatile std::sig_atomic_t* install_interrupt_handlers() {
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);  // one handler at a time: the second signal sees the first
  sigaddset(&action.sa_mask, SIGINT);
  sigaddset(&action.sa_mask, SIGTERM);
  action.sa_flags = 0;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  return &g_stop;
}

int interrupt_signal() { return static_cast<int>(g_stop); }

int interrupt_exit_code() { return 128 + interrupt_signal(); }

}  // namespace rubsim
