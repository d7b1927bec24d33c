#include "evodyn/base/stop_request.hpp"

#include <signal.h>

#include <atomic>

#include "evodyn/base/pending_file.hpp"

namespace evodyn {
namespace {

std::atomic<int> requested{0};
static_assert(std::atomic<int>::is_always_lock_free, "the handler may only touch a lock-free atomic");

void on_stop_signal(int signal) {
  int none = 0;
  if (requested.compare_exchange_strong(none, signal)) return;
  // The second signal: no more waiting for a boundary. What is half-written is removed, then
  // the signal's default action ends the process, as the shell expects of a second Ctrl-C.
  remove_pending_files();
  struct sigaction fallback {};
  fallback.sa_handler = SIG_DFL;
  sigemptyset(&fallback.sa_mask);
  sigaction(signal, &fallback, nullptr);
  raise(signal);
}

void handle(int signal) {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  // Without SA_RESTART a blocking read or wait would fail with EINTR in code that does not expect it.
  action.sa_flags = SA_RESTART;
  sigaction(signal, &action, nullptr);
}

}  // namespace

void install_stop_handlers() {
  struct sigaction inherited {};
  sigaction(SIGINT, nullptr, &inherited);
  if (inherited.sa_handler != SIG_IGN) handle(SIGINT);
  handle(SIGTERM);
}

int stop_signal() { return requested.load(std::memory_order_relaxed); }
bool stop_requested() { return stop_signal() != 0; }

const char* signal_name(int signal) {
  switch (signal) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    default: return "a signal";
  }
}

int exit_status_for(int signal) { return 128 + signal; }

void throw_if_stop_requested() {
  if (const int signal = stop_signal()) throw StopRequested(signal);
}

}  // namespace evodyn
