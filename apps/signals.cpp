#include "apps/signals.hpp"

#include <pthread.h>
#include <signal.h>

#include <atomic>
#include <csignal>
#include <cstdio>

namespace aw::apps {
namespace {

// The first stop signal's number; 0 while none has come.
std::atomic<int> stop_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free flag");

// How many stop signals have come.
std::atomic<int> stop_signals{0};

extern "C" void on_stop_signal(int signal) {
  int none = 0;
  stop_signal.compare_exchange_strong(none, signal, std::memory_order_relaxed);
  stop_signals.fetch_add(1, std::memory_order_relaxed);
}

}  // namespace

void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: a blocking call returns EINTR and the loop checks the flag
  for (const int signal : {SIGINT, SIGTERM, SIGHUP}) {
    // A signal ignored when the program started stays ignored: nohup's SIGHUP, a shell's
    // SIGINT for a background job. The caller asked for the run to outlive it.
    struct sigaction was {};
    if (sigaction(signal, nullptr, &was) == 0 && was.sa_handler == SIG_IGN) continue;
    sigaction(signal, &sa, nullptr);
  }
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  sigaction(SIGPIPE, &ignore, nullptr);
  sigaction(SIGXFSZ, &ignore, nullptr);
}

bool stop_requested() {
  return stop_signal.load(std::memory_order_relaxed) != 0;
}

int stop_signal_number() {
  return stop_signal.load(std::memory_order_relaxed);
}

int stop_signal_count() {
  return stop_signals.load(std::memory_order_relaxed);
}

void clear_stop_request() {
  stop_signal.store(0, std::memory_order_relaxed);
  stop_signals.store(0, std::memory_order_relaxed);
}

int end_by_stop_signal(int exit_code) {
  // This thread holds the stop signals from here; one that came to it since is pending,
  // and counts as one that came in time.
  sigset_t stops;
  sigemptyset(&stops);
  for (const int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&stops, s);
  pthread_sigmask(SIG_BLOCK, &stops, nullptr);
  int signal = stop_signal_number();
  sigset_t pending;
  if (signal == 0 && sigpending(&pending) == 0) {
    for (const int s : {SIGINT, SIGTERM, SIGHUP}) {
      if (sigismember(&pending, s) == 1) {
        signal = s;
        break;
      }
    }
  }
  if (signal == 0 || exit_code != 0) return exit_code;
  std::fflush(nullptr);
  struct sigaction fallback {};
  fallback.sa_handler = SIG_DFL;
  sigemptyset(&fallback.sa_mask);
  sigaction(signal, &fallback, nullptr);
  sigset_t unblock;
  sigemptyset(&unblock);
  sigaddset(&unblock, signal);
  pthread_sigmask(SIG_UNBLOCK, &unblock, nullptr);
  std::raise(signal);
  return 128 + signal;  // not reached: the default action of all three ends the process
}

}  // namespace aw::apps
