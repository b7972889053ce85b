#pragma once
// How every diddy program ends cleanly on SIGINT or SIGTERM: block them in every thread
// before the first one starts, and wait for them in main() with sigwait, so that no
// signal handler ever runs in the middle of the program's own work.

#include <csignal>

namespace diddy::runtime {

// Blocks SIGINT, SIGTERM and `extra` (0 = none) in this thread and every thread it starts
// from now on. Returns the set to wait on. A program started in the background by a shell
// inherits SIGINT ignored, and an ignored signal never reaches sigwait: the dispositions
// go back to the default first, so `kill -INT` works however the program was started.
inline sigset_t block_termination_signals(int extra = 0) {
    sigset_t signals;
    sigemptyset(&signals);
    for (int signal : {SIGINT, SIGTERM, extra}) {
        if (signal == 0) continue;
        std::signal(signal, SIG_DFL);
        sigaddset(&signals, signal);
    }
    pthread_sigmask(SIG_BLOCK, &signals, nullptr);
    return signals;
}

// Waits for one of the blocked signals and returns it.
inline int wait_for_termination(const sigset_t& signals) {
    int signal = 0;
    sigwait(&signals, &signal);
    return signal;
}

}  // namespace diddy::runtime
