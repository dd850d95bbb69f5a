// recording.h — recorded orientations read from files: CSV tables and BVH
// motion capture, each as one track of (time, unit quaternion) samples in
// our axes (docs/recordings.md states both formats key by key).
//
// Reading is strict, as for scenes (scene_json.h): the first problem ends
// the read with one line, "FILE:LINE:COLUMN: problem" (COLUMN counts bytes
// from 1), or "FILE: joint NAME, frame N: problem" for what BVH's motion
// data lacks; nothing is half loaded.
// - CSV: a header row naming the columns, then one sample a row, fields
//   separated by commas (spaces around a field are ignored). Lines starting
//   with '#' are comments; empty lines only at the end. The time column is
//   "t" or "time" (seconds, not decreasing). The orientation is either a
//   quaternion — columns w,x,y,z or qw,qx,qy,qz in any order, or q0..q3 in
//   the order CsvOptions::quatOrder states (w first unless told x,y,z,w) —
//   or three Euler angles: columns "SEQ_UNIT_1", "SEQ_UNIT_2", "SEQ_UNIT_3"
//   (e.g. "ZYX_deg_1"), or a1, a2, a3 with the sequence and unit given as
//   options. Other columns are ignored. A quaternion's norm must be within
//   kRecordingQuatNormTolerance of 1 (it is then normalised).
// - BVH: HIERARCHY (ROOT, JOINT, End Site, OFFSET, CHANNELS) and MOTION
//   (Frames:, Frame Time:, one row of channel values per frame). A joint's
//   rotation is the product of its rotation channels in the order they are
//   listed, each Rx, Ry or Rz of degrees (intrinsic, as BVH writers use it);
//   the chosen joint's orientation is its ancestors' rotations, root first,
//   times its own. Offsets and positions do not turn anything and are read
//   only to be checked. BVH's axes (y up, z forward, x left: right-handed)
//   become ours by kBvhFromOurs.
// Depends on the core and gimbal_io.
#pragma once

#include "core/euler.h"
#include "core/euler_track.h"
#include "core/result.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gimbal {

// Limits, each far above a real recording and low enough that a hostile file
// ends in an error instead of exhausting memory.
// 1 GiB of text: 10 million CSV rows of about 100 bytes.
inline constexpr std::uint64_t kMaxRecordingBytes = 1024ull * 1024ull * 1024ull;
inline constexpr std::size_t kMaxRecordingSamples = 10'000'000;  // CSV rows, BVH frames
inline constexpr std::size_t kMaxCsvColumns = 256;
inline constexpr std::size_t kMaxBvhJoints = 1024;
inline constexpr std::size_t kMaxBvhDepth = 256;  // nesting of joints
inline constexpr double kMaxBvhFrameTimeS = 86400.0;  // a day a frame
// As gimbal-convert's --quat: |‖q‖ − 1| at most this, then normalised.
inline constexpr double kRecordingQuatNormTolerance = 1e-3;
// Euler angles in a CSV, in degrees: larger ones lose the precision of a
// degree's fraction in double and are a wrong unit more likely than a turn.
inline constexpr double kMaxRecordingAngleDeg = 1e6;

// v_bvh = kBvhFromOurs · v_ours: our x (forward) is BVH's z, our y (left)
// BVH's x, our z (up) BVH's y — glTF's mapping (core/conventions.h), a
// rotation (det +1). A BVH rotation R_bvh is R = Mᵀ·R_bvh·M in our axes.
// Columns, as GLM stores them: the images of our x, y, z.
inline const glm::dmat3 kBvhFromOurs{glm::dvec3(0, 0, 1), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0)};

enum class QuatOrder { Wxyz, Xyzw };
enum class AngleUnit { Deg, Rad };

struct RecordingOptions {
    QuatOrder quatOrder = QuatOrder::Wxyz;  // of q0..q3 columns only
    std::optional<EulerSeq> eulerSeq;  // for a1, a2, a3 columns
    std::optional<AngleUnit> eulerUnit;
    std::string joint;  // BVH: the joint to follow; "" for the root
    // CSV rows, BVH frames: at most kMaxRecordingSamples (tests lower it).
    std::size_t maxSamples = kMaxRecordingSamples;
};

enum class RecordingFormat { Csv, Bvh };

struct Recording {
    RecordingFormat format = RecordingFormat::Csv;
    std::string source;  // the file, as given
    std::string joint;  // BVH: the joint followed
    std::vector<std::string> joints;  // BVH: every joint, in file order
    std::vector<TimedQuat> samples;  // in our axes
};

Result<Recording> parseCsvRecording(std::string_view text, const std::string& source, const RecordingOptions& options);
Result<Recording> parseBvhRecording(std::string_view text, const std::string& source, const RecordingOptions& options);

// "the file is SIZE bytes; recordings are limited to ...", for every reader.
std::string recordingSizeProblem(const std::string& size);

// By its extension (.csv or .bvh, any case), through io/files.h's reader
// (regular files only, at most kMaxRecordingBytes).
Result<Recording> readRecordingFile(const std::string& path, const RecordingOptions& options);

}  // namespace gimbal
