// main.cpp — gimbal-convert: one rotation from flags, --batch JSON lines, or
// the optimiser lab (optimise).
// The work is in gimbal_convert_lib; this file only wires it to the streams.
#include "cli/batch.h"
#include "cli/command_line.h"
#include "cli/output.h"

#include <cstdio>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    const std::vector<std::string> args(argv + 1, argv + argc);
    const auto commandLine = gimbal::parseCommandLine(args);
    if (!commandLine) {
        std::fprintf(stderr, "gimbal-convert: %s; see gimbal-convert --help\n", commandLine.error().c_str());
        return gimbal::kExitUsage;
    }
    switch (commandLine.value().mode) {
        case gimbal::CliMode::Help:
            std::fputs(gimbal::helpText(), stdout);
            return gimbal::kExitOk;
        case gimbal::CliMode::Batch: {
            const gimbal::BatchSummary summary = gimbal::runBatch(0, 1);
            if (!summary.ioError.empty()) {
                std::fprintf(stderr, "gimbal-convert: %s\n", summary.ioError.c_str());
                return gimbal::kExitBadInput;
            }
            return summary.badLines > 0 ? gimbal::kExitBadInput : gimbal::kExitOk;
        }
        case gimbal::CliMode::Optimise: {
            const auto json = gimbal::runOptimise(commandLine.value().optimise);
            if (!json) {
                std::fprintf(stderr, "gimbal-convert: %s\n", json.error().c_str());
                return gimbal::kExitBadInput;
            }
            std::fputs(json.value().c_str(), stdout);
            return std::fflush(stdout) == 0 ? gimbal::kExitOk : gimbal::kExitBadInput;
        }
        case gimbal::CliMode::Convert: break;
    }
    const auto conversion = gimbal::convert(commandLine.value().request);
    if (!conversion) {
        std::fprintf(stderr, "gimbal-convert: %s\n", conversion.error().c_str());
        return gimbal::kExitBadInput;
    }
    std::string out;
    if (commandLine.value().json) {
        gimbal::appendConversionJson(conversion.value(), out);
        out += '\n';
    } else {
        out = gimbal::formatConversionText(conversion.value());
    }
    std::fputs(out.c_str(), stdout);
    return std::fflush(stdout) == 0 ? gimbal::kExitOk : gimbal::kExitBadInput;
}
