// Interrupts of `rubsim run` and `rubsim sweep` (SIGINT from Ctrl-C, SIGTERM from kill or a batch
// system). The first signal asks the run to end after its current step (engine/simulate.h
// RunOptions::stop): the file is flushed and closed with every row and observer row so far, the
// summary so far is printed with "interrupted at t = ... s (k steps); file complete up to
// t = ... s", and rubsim exits with 128 + the signal (130 for SIGINT, 143 for SIGTERM). A second
// signal ends the process at once (the default action of the signal). `rubsim sweep` passes the
// request to every running case, records no interrupted case (so that the sweep resumes there)
// and starts no further case.
#pragma once

#include <csignal>

namespace rubsim {

/// Installs the handlers for SIGINT and SIGTERM (idempotent) and returns the stop flag, nonzero
/// (the signal number) once a signal came.
const volatile std::sig_atomic_t* install_interrupt_handlers();

/// The signal that asked to stop (SIGINT, SIGTERM), 0 if none came.
int interrupt_signal();

/// The documented exit code of an interrupted command: 128 + interrupt_signal().
int interrupt_exit_code();

}  // namespace rubsim
