#pragma once
// SIGINT and SIGTERM end a run cleanly: the handlers only record the signal, and the run
// loops, writers and renderers call throw_if_interrupted() at points where unwinding removes
// every temporary file (and stops an ffmpeg child). `tss` then exits with 128 + signal.

#include <stdexcept>

namespace tss::io {

class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(int signal);
  int signal() const { return signal_; }

 private:
  int signal_;
};

// Installs the handlers for SIGINT and SIGTERM (once, from main).
void install_interrupt_handlers();
// The signal received, 0 when none.
int interrupt_signal();
inline void throw_if_interrupted() {
  if (const int signal = interrupt_signal(); signal != 0) throw Interrupted(signal);
}

}  // namespace tss::io
