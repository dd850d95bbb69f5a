// signals.h — what SIGINT, SIGTERM and SIGHUP do in gimbal-render and
// gimbal-lab: remove every temporary file still being written, stop every
// helper process still running (ffmpeg), and exit with 128 + the signal.
//
// Files that are already complete (frames renamed into place, a saved
// scene) stay; a file being replaced keeps its old contents, because the new
// one only ever lived under its temporary name. The handler uses only
// async-signal-safe calls (unlink, kill, _exit) on a fixed table that the
// program fills while these signals are blocked, so a signal that arrives
// at any moment finds the table whole. Mesa's worker threads block every
// signal, so the signals reach the thread that owns the table.
//
// AtomicFile (atomic_file.h) registers its temporary here itself; a shell
// only calls installCleanupOnSignals() once, first thing in main.
#pragma once

#include <signal.h>
#include <sys/types.h>

namespace gimbal {

// Installs the handler for SIGINT, SIGTERM and SIGHUP (once; later calls do
// nothing). A signal that was ignored when the program started (nohup) stays
// ignored.
void installCleanupOnSignals();

// Blocks SIGINT, SIGTERM and SIGHUP in this thread for its lifetime, so that
// a step and its registration happen together or not at all.
class SignalsHeld {
public:
    SignalsHeld();
    ~SignalsHeld();
    SignalsHeld(const SignalsHeld&) = delete;
    SignalsHeld& operator=(const SignalsHeld&) = delete;

private:
    sigset_t saved_;
};

// Slots of the table; -1 when the table is full (the file or process is then
// not cleaned up by a signal, which the caller reports as an error).
int registerTemporaryFile(const char* path);
void unregisterTemporaryFile(int slot);
int registerChildProcess(pid_t pid);
void unregisterChildProcess(int slot);

// When memory runs out (operator new, or ImGui's allocator, which calls the
// same handler): writes `line` and a newline to stderr, cleans up as for a
// signal, and exits with status 1, without unwinding: destroying a GL
// context that has just failed to allocate crashes inside Mesa. Call again
// to change the line (a shell that learns the image size says what it needs).
void exitWhenMemoryRunsOut(const char* line);

// What the handler does, callable without a signal (fatal errors that end the
// program without unwinding): removes the temporaries, stops the children.
void cleanUpNow();

}  // namespace gimbal
