// gimbal-lab — the interactive lecture window (app.h).
//
//   gimbal-lab [SCENE.json] [--model FILE.glb] [--fullscreen] [--ui-scale S]
//   gimbal-lab SCENE.json --frames N --screenshot OUT.png
//   gimbal-lab [SCENE.json] --bench-frames N
//
// The command line is parsed here; everything else is runLectureWindow().
// SIGINT, SIGTERM and SIGHUP remove any half-written screenshot, dump or
// scene and end the program with 128 + the signal (io/signals.h).
#include <cstdio>
#include <string>
#include <vector>

#include "app/app.h"
#include "io/files.h"
#include "io/messages.h"
#include "io/signals.h"

namespace {

int printError(int status, const std::string& message) {
    gimbal::cleanUpNow();
    std::fprintf(stderr, "gimbal-lab: %s\n", gimbal::oneLine(message).c_str());
    return status;
}

}  // namespace

int main(int argc, char** argv) {
    gimbal::guardStandardStreams();
    gimbal::installCleanupOnSignals();
    gimbal::exitWhenMemoryRunsOut("gimbal-lab: out of memory");
    const std::vector<std::string> args(argv + 1, argv + argc);
    auto options = gimbal::parseCommandLine(args);
    if (!options) return printError(2, options.error() + " (see gimbal-lab --help)");
    int status = 0;
    if (options.value().help) {
        gimbal::writeStandardOutput(gimbal::usageText());
    } else {
        status = gimbal::runLectureWindow(options.value());
    }
    if (const std::string problem = gimbal::finishStandardOutput(); !problem.empty()) return printError(1, problem);
    return status;
}
