// gimbal-lab — the interactive lecture window (app.h).
//
//   gimbal-lab [SCENE.json] [--model FILE.glb] [--fullscreen] [--ui-scale S]
//   gimbal-lab SCENE.json --frames N --screenshot OUT.png
//   gimbal-lab [SCENE.json] --bench-frames N
//
// The command line is parsed here; everything else is runLectureWindow().
#include <cstdio>
#include <string>
#include <vector>

#include "app/app.h"

int main(int argc, char** argv) {
    const std::vector<std::string> args(argv + 1, argv + argc);
    auto options = gimbal::parseCommandLine(args);
    if (!options) {
        std::fprintf(stderr, "gimbal-lab: %s (see gimbal-lab --help)\n", options.error().c_str());
        return 2;
    }
    if (options.value().help) {
        std::fputs(gimbal::usageText(), stdout);
        return 0;
    }
    return gimbal::runLectureWindow(options.value());
}
