// main.cpp — gimbal-convert: one rotation from flags, an operation on
// rotations (compose, apply, interp), --batch JSON lines, or the optimiser lab
// (optimise), or the trace of a recording (trace).
// The work is in gimbal_convert_lib; this file only wires it to the streams.
// Every message is one bounded line (io/messages.h), and output that does not
// reach standard output (a full disk, a closed descriptor) is an error.
#include "cli/batch.h"
#include "cli/command_line.h"
#include "cli/output.h"
#include "io/files.h"
#include "io/messages.h"
#include "io/signals.h"

#include <cstdio>
#include <string>
#include <vector>

namespace {

int printError(int status, const std::string& message) {
    std::fprintf(stderr, "gimbal-convert: %s\n", gimbal::oneLine(message).c_str());
    return status;
}

// What the program printed must have arrived; else one line and exit 1.
int finish(int status) {
    const std::string problem = gimbal::finishStandardOutput();
    return problem.empty() ? status : printError(gimbal::kExitBadInput, problem);
}

int run(const std::vector<std::string>& args) {
    const auto commandLine = gimbal::parseCommandLine(args);
    if (!commandLine) return printError(gimbal::kExitUsage, commandLine.error() + "; see gimbal-convert --help");
    switch (commandLine.value().mode) {
        case gimbal::CliMode::Help: gimbal::writeStandardOutput(gimbal::helpText()); return finish(gimbal::kExitOk);
        case gimbal::CliMode::Batch: {
            // Straight to descriptor 1, checked write by write; a standard
            // output closed from the start is reported before any work.
            if (!gimbal::writeStandardOutput("")) return finish(gimbal::kExitBadInput);
            const gimbal::BatchSummary summary = gimbal::runBatch(0, 1);
            if (!summary.ioError.empty()) return printError(gimbal::kExitBadInput, summary.ioError);
            return finish(summary.badLines > 0 ? gimbal::kExitBadInput : gimbal::kExitOk);
        }
        case gimbal::CliMode::Optimise: {
            const auto json = gimbal::runOptimise(commandLine.value().optimise);
            if (!json) return printError(gimbal::kExitBadInput, json.error());
            gimbal::writeStandardOutput(json.value());
            return finish(gimbal::kExitOk);
        }
        case gimbal::CliMode::Trace: {
            const auto traced = gimbal::runTrace(commandLine.value().trace);
            if (!traced) return printError(gimbal::kExitBadInput, traced.error());
            return finish(gimbal::kExitOk);
        }
        case gimbal::CliMode::Convert:
        case gimbal::CliMode::Compose:
        case gimbal::CliMode::Apply:
        case gimbal::CliMode::Interp: break;
    }
    const gimbal::CommandLine& c = commandLine.value();
    const gimbal::Request request = c.mode == gimbal::CliMode::Compose  ? gimbal::Request(c.compose)
                                    : c.mode == gimbal::CliMode::Apply  ? gimbal::Request(c.apply)
                                    : c.mode == gimbal::CliMode::Interp ? gimbal::Request(c.interp)
                                                                        : gimbal::Request(c.request);
    std::string out;
    const auto answered =
        gimbal::appendAnswer(request, c.json ? gimbal::AnswerForm::Json : gimbal::AnswerForm::Text, out);
    if (!answered) return printError(gimbal::kExitBadInput, answered.error());
    if (c.json) out += '\n';
    gimbal::writeStandardOutput(out);
    return finish(gimbal::kExitOk);
}

}  // namespace

int main(int argc, char** argv) {
    gimbal::guardStandardStreams();
    gimbal::exitWhenMemoryRunsOut("gimbal-convert: out of memory");
    return run(std::vector<std::string>(argv + 1, argv + argc));
}
