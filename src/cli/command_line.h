// command_line.h — the flags of gimbal-convert and its --help text.
//
//   gimbal-convert (--euler SEQ A1 A2 A3 | --quat W X Y Z | --matrix M00 ... M22
//                   | --axis-angle AX AY AZ DEG | --rotvec RX RY RZ
//                   | --from-tool TOOL[:ORDER] N1 N2 N3 [N4])
//                  [--to-seq SEQ] [--tools] [--json]
//   gimbal-convert --batch
//   gimbal-convert compose ROTATION then ROTATION [--to-seq SEQ] [--json]
//   gimbal-convert apply ROTATION --vector VX VY VZ [--json]
//   gimbal-convert interp ROTATION to ROTATION --t T [--no-shortest] [--json]
//   gimbal-convert optimise (--preset NAME | [--seq SEQ] --from-deg A1 A2 A3 --to-quat W X Y Z)
//                           [--method gd|gn] [--max-iter N] [--tol RAD] [--trace]
//   gimbal-convert trace FILE [--seq SEQ] [--margin DEG] [--jump DEG] [--format jsonl|csv]
//                  [--summary-only] [--joint NAME] [--quat-order wxyz|xyzw] [--euler SEQ --unit deg|rad]
//   gimbal-convert --help
//
// ROTATION is one input flag (--euler, --quat, ...); in an operation its values
// are named by the operand's path, as --batch names them ("compose.a.quat[1]").
// Parsing only reads the command line: a flag that is unknown, a value that is
// missing or is not a decimal number (so "nan", "inf", 0x1p3 and 1e999 are
// refused here) is a usage error, exit status kExitUsage. Whether the numbers
// make a rotation is convert()'s business, or the operation's (exit status
// kExitBadInput).
#pragma once

#include "cli/convert.h"
#include "cli/operations.h"
#include "cli/optimise.h"
#include "cli/trace.h"

#include <string>
#include <vector>

namespace gimbal {

inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 1;  // not a rotation; in --batch, any bad line
inline constexpr int kExitUsage = 2;  // the command line cannot be read

enum class CliMode { Convert, Batch, Compose, Apply, Interp, Optimise, Trace, Help };

struct CommandLine {
    CliMode mode = CliMode::Convert;
    ConversionRequest request;
    bool json = false;  // one JSON object, as --batch writes, instead of text
    ComposeRequest compose;  // for CliMode::Compose
    ApplyRequest apply;  // for CliMode::Apply
    InterpRequest interp;  // for CliMode::Interp
    OptimiseRequest optimise;  // for CliMode::Optimise
    TraceRequest trace;  // for CliMode::Trace
};

// args excludes the program name.
Result<CommandLine> parseCommandLine(const std::vector<std::string>& args);

const char* helpText();

}  // namespace gimbal
