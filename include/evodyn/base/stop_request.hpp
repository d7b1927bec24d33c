#pragma once
// A request to stop, from SIGINT or SIGTERM. The handler only records the signal (an atomic
// store, async-signal-safe); long loops check the request at points where stopping leaves every
// file whole (between generations, genomes, trials, frames) and unwind with StopRequested.
// A second signal does not wait: it removes the temporary files being written
// (base/pending_file.hpp) and ends the process by that signal's default action.
#include <exception>

namespace evodyn {

// Installs the handlers with sigaction; only a program whose loops check the request should (a
// command that never checks would make the first Ctrl-C do nothing). An inherited SIGINT
// disposition of SIG_IGN (a background job of a non-interactive shell) is kept.
void install_stop_handlers();

// The signal that asked to stop (SIGINT, SIGTERM), or 0.
int stop_signal();
bool stop_requested();
// "SIGINT", "SIGTERM", ...
const char* signal_name(int signal);
// 128 + the signal: what shells report for a process the signal ended (130, 143).
int exit_status_for(int signal);

// Not an evodyn::Error, so no `catch (const Error&)` on the way up mistakes it for bad input.
class StopRequested : public std::exception {
 public:
  explicit StopRequested(int signal) : signal_(signal) {}
  int signal() const { return signal_; }
  const char* what() const noexcept override { return "stop requested"; }

 private:
  int signal_;
};

// Throws StopRequested when a stop was requested.
void throw_if_stop_requested();

}  // namespace evodyn
