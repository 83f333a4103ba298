#include "sim/cli/interrupt.h"

#include <atomic>
#include <csignal>
#include <unistd.h>

#include "sim/cli/exit_codes.h"
#include "sim/trace/atomic_file.h"

namespace gap8::cli {

namespace {

std::atomic<Scheduler*> g_run{nullptr};
std::atomic<CoreClock*> g_leader{nullptr};
volatile std::sig_atomic_t g_signal = 0;

/// Only async-signal-safe calls: unlink(2) in unlink_open_partials, write(2), _exit, atomic stores.
extern "C" void on_signal(int sig) {
    Scheduler* run = g_run.exchange(nullptr);
    if (run && !g_signal) {
        g_signal = sig;
        run->request_interrupt(); // the run reports; a second signal comes here with g_run null
        if (CoreClock* leader = g_leader.load()) leader->interrupt();
        return;
    }
    trace::AtomicFile::unlink_open_partials();
    static constexpr char kMessage[] = "gap8sim: interrupted: the output files being written were removed\n";
    [[maybe_unused]] ssize_t n = write(STDERR_FILENO, kMessage, sizeof kMessage - 1);
    _exit(kExitInterrupted);
}

void set_handler() {
    struct sigaction sa = {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    for (int sig : {SIGINT, SIGTERM}) {
        // A signal ignored at start stays ignored (the convention: e.g. a shell starts background jobs
        // with SIGINT ignored, so that Ctrl-C at the terminal does not reach them).
        struct sigaction old = {};
        if (sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
        sigaction(sig, &sa, nullptr);
    }
}

} // namespace

void install_interrupt_handlers() { set_handler(); }

void defer_interrupts_to_exit() {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &set, nullptr);
}

InterruptibleRun::InterruptibleRun(Scheduler& scheduler, CoreClock& leader) {
    g_leader.store(&leader);
    g_run.store(&scheduler);
}

InterruptibleRun::~InterruptibleRun() {
    g_run.store(nullptr);
    g_leader.store(nullptr);
}

int InterruptibleRun::signal_caught() { return g_signal; }

} // namespace gap8::cli
