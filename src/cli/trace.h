// trace.h — gimbal-convert trace: a recording (scene/recording.h) read as
// Euler angles sample by sample (core/euler_track.h), as JSON lines or CSV,
// and a summary of its lock events and jumps.
//
//   gimbal-convert trace FILE [--seq SEQ] [--margin DEG] [--jump DEG]
//                  [--format jsonl|csv] [--summary-only] [--joint NAME]
//                  [--quat-order wxyz|xyzw] [--euler SEQ --unit deg|rad]
//
// The flags are read here (a bad one is a usage error, kExitUsage); a file
// that cannot be read is an error of the input (kExitBadInput), one line
// from the reader. Nothing is written before the whole file has been read.
#pragma once

#include "core/result.h"
#include "scene/recording.h"

#include <string>
#include <vector>

namespace gimbal {

enum class TraceFormat { Jsonl, Csv };

struct TraceRequest {
    std::string path;
    EulerSeq seq;  // of the output angles
    double marginDeg = 5.0;
    double jumpThresholdDeg = 30.0;
    TraceFormat format = TraceFormat::Jsonl;
    bool summaryOnly = false;
    RecordingOptions recording;
};

// The arguments after "trace".
Result<TraceRequest> parseTraceArguments(const std::vector<std::string>& args, std::size_t next);

// Reads and analyses the recording and writes the trace through
// writeStandardOutput (io/files.h), in pieces; an error when the file
// cannot be read (nothing is written then).
Result<bool> runTrace(const TraceRequest& request);

}  // namespace gimbal
