// signals.cpp — the cleanup table and its signal handler (see signals.h).
#include "io/signals.h"

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstring>
#include <new>

#include <limits.h>
#include <signal.h>
#include <unistd.h>

namespace gimbal {

namespace {

constexpr int kTemporarySlots = 16;
constexpr int kChildSlots = 4;

// A C library forces this to be global: a signal handler sees nothing else.
struct TemporarySlot {
    std::atomic<bool> used{false};
    char path[PATH_MAX + 1] = {};
};
TemporarySlot gTemporaries[kTemporarySlots];
std::atomic<pid_t> gChildren[kChildSlots];
std::atomic<bool> gInstalled{false};
char gOutOfMemoryLine[512] = "out of memory\n";

void onOutOfMemory() {
    const std::size_t length = std::strlen(gOutOfMemoryLine);
    (void)!write(2, gOutOfMemoryLine, length);
    cleanUpNow();
    _exit(1);
}

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

void onSignal(int signal) {
    cleanUpNow();
    _exit(128 + signal);
}

sigset_t heldSignals() {
    sigset_t set;
    sigemptyset(&set);
    for (int s : kSignals) sigaddset(&set, s);
    return set;
}

}  // namespace

void installCleanupOnSignals() {
    if (gInstalled.exchange(true)) return;
    for (int s : kSignals) {
        struct sigaction old {};
        if (sigaction(s, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
        struct sigaction action {};
        action.sa_handler = onSignal;
        sigfillset(&action.sa_mask);  // no second signal inside the handler
        action.sa_flags = 0;
        sigaction(s, &action, nullptr);
    }
}

SignalsHeld::SignalsHeld() {
    const sigset_t set = heldSignals();
    pthread_sigmask(SIG_BLOCK, &set, &saved_);
}

SignalsHeld::~SignalsHeld() { pthread_sigmask(SIG_SETMASK, &saved_, nullptr); }

void exitWhenMemoryRunsOut(const char* line) {
    const std::size_t length = std::min(std::strlen(line), sizeof gOutOfMemoryLine - 2);
    std::memcpy(gOutOfMemoryLine, line, length);
    gOutOfMemoryLine[length] = '\n';
    gOutOfMemoryLine[length + 1] = '\0';
    std::set_new_handler(onOutOfMemory);
}

int registerTemporaryFile(const char* path) {
    const std::size_t length = std::strlen(path);
    if (length > PATH_MAX) return -1;
    for (int i = 0; i < kTemporarySlots; ++i) {
        TemporarySlot& slot = gTemporaries[i];
        if (slot.used.load()) continue;
        std::memcpy(slot.path, path, length + 1);
        slot.used.store(true);
        return i;
    }
    return -1;
}

void unregisterTemporaryFile(int slot) {
    if (slot >= 0 && slot < kTemporarySlots) gTemporaries[slot].used.store(false);
}

int registerChildProcess(pid_t pid) {
    for (int i = 0; i < kChildSlots; ++i) {
        pid_t expected = 0;
        if (gChildren[i].compare_exchange_strong(expected, pid)) return i;
    }
    return -1;
}

void unregisterChildProcess(int slot) {
    if (slot >= 0 && slot < kChildSlots) gChildren[slot].store(0);
}

void cleanUpNow() {
    // Children first: a stopped ffmpeg writes nothing more.
    for (std::atomic<pid_t>& child : gChildren) {
        const pid_t pid = child.load();
        if (pid > 0) kill(pid, SIGTERM);
    }
    for (TemporarySlot& slot : gTemporaries) {
        if (slot.used.load()) unlink(slot.path);
    }
}

}  // namespace gimbal
