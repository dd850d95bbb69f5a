// command_line.cpp — flag parsing and help for gimbal-convert (see command_line.h).
#include "cli/command_line.h"

#include "io/numbers.h"

#include <array>
#include <cassert>
#include <optional>
#include <utility>

namespace gimbal {

namespace {

struct InputFlag {
    const char* name;
    const char* valueNames;  // for messages
    std::size_t valueCount;  // at most
    std::size_t fewestValues = 0;  // at least; 0 for exactly valueCount
};

constexpr InputFlag kInputFlags[] = {
    {"--euler", "SEQ A1 A2 A3", 4},
    {"--quat", "W X Y Z", 4},
    {"--matrix", "M00 M01 M02 M10 M11 M12 M20 M21 M22", 9},
    {"--axis-angle", "AX AY AZ DEG", 4},
    {"--rotvec", "RX RY RZ", 3},
    {"--from-tool", "TOOL[:ORDER] N1 N2 N3 [N4]", 5, 4},
};

bool isFlagLike(const std::string& arg) { return arg.size() >= 2 && arg[0] == '-' && arg[1] == '-'; }

// A plain decimal number (io/numbers.h: no "nan", "inf" or hexadecimal).
Result<double> parseDecimal(const std::string& text, const std::string& field) {
    using R = Result<double>;
    double number = 0.0;
    switch (parseDecimalNumber(text, number)) {
        case NumberError::None: return R::success(number);
        case NumberError::OutOfRange:
            return R::failure(field + ": " + quoteForMessage(text) + " overflows a double (not a finite number)");
        case NumberError::NotANumber: break;
    }
    return R::failure(field + ": " + quoteForMessage(text) + " is not a decimal number");
}

// The values after flag, checked for count; the caller parses them. They end
// early at a flag or at stopWord, an operation's "then" or "to".
Result<std::vector<std::string>> takeValues(const std::vector<std::string>& args, std::size_t& next,
                                            const InputFlag& flag, const char* stopWord = nullptr) {
    using R = Result<std::vector<std::string>>;
    std::vector<std::string> values;
    while (values.size() < flag.valueCount && next < args.size()) {
        const std::string& arg = args[next];
        if (isFlagLike(arg) || (stopWord && arg == stopWord)) break;
        values.push_back(arg);
        ++next;
    }
    const std::size_t fewest = flag.fewestValues > 0 ? flag.fewestValues : flag.valueCount;
    if (values.size() < fewest) {
        const std::string count = (fewest < flag.valueCount ? std::to_string(fewest) + " or " : std::string()) +
                                  std::to_string(flag.valueCount);
        return R::failure(std::string(flag.name) + ": expected " + count + " values (" + flag.valueNames + "), got " +
                          std::to_string(values.size()));
    }
    return R::success(std::move(values));
}

// texts[first], ..., texts[first + N - 1] as numbers, named field[0], field[1], ...
template <std::size_t N>
Result<std::array<double, N>> parseNumbers(const std::vector<std::string>& texts, std::size_t first,
                                           const std::string& field) {
    using R = Result<std::array<double, N>>;
    std::array<double, N> numbers{};
    for (std::size_t n = 0; n < N; ++n) {
        const auto number = parseDecimal(texts[first + n], field + '[' + std::to_string(n) + ']');
        if (!number) return R::failure(number.error());
        numbers[n] = number.value();
    }
    return R::success(numbers);
}

// The input of one input flag. Fields are named as in the batch JSON, so that
// a message reads the same in both modes; in an operation, after the
// operand's path (prefix "compose.a.").
Result<RotationInput> parseInput(const InputFlag& flag, const std::vector<std::string>& values,
                                 const std::string& prefix = "") {
    using R = Result<RotationInput>;
    const std::string name = flag.name;
    if (name == "--euler") {
        const auto deg = parseNumbers<3>(values, 1, prefix + "euler.deg");
        if (!deg) return R::failure(deg.error());
        return R::success(EulerInput{values[0], deg.value()});
    }
    if (name == "--quat") {
        const auto wxyz = parseNumbers<4>(values, 0, prefix + "quat");
        if (!wxyz) return R::failure(wxyz.error());
        return R::success(QuatInput{wxyz.value()});
    }
    if (name == "--matrix") {
        MatrixInput matrix;
        for (std::size_t r = 0; r < 3; ++r) {
            const auto row = parseNumbers<3>(values, 3 * r, prefix + "matrix[" + std::to_string(r) + "]");
            if (!row) return R::failure(row.error());
            matrix.rows[r] = row.value();
        }
        return R::success(matrix);
    }
    if (name == "--axis-angle") {
        const auto axis = parseNumbers<3>(values, 0, prefix + "axis_angle.axis");
        if (!axis) return R::failure(axis.error());
        const auto deg = parseDecimal(values[3], prefix + "axis_angle.deg");
        if (!deg) return R::failure(deg.error());
        return R::success(AxisAngleInput{axis.value(), deg.value()});
    }
    if (name == "--from-tool") {
        // "unity" or "threejs:ZYX": the tool, then its Euler order.
        const std::size_t colon = values[0].find(':');
        ToolInput tool{values[0].substr(0, colon), colon == std::string::npos ? "" : values[0].substr(colon + 1), {}};
        for (std::size_t n = 1; n < values.size(); ++n) {
            const auto number = parseDecimal(values[n], prefix + "from_tool.values[" + std::to_string(n - 1) + "]");
            if (!number) return R::failure(number.error());
            tool.values.push_back(number.value());
        }
        return R::success(tool);
    }
    const auto rad = parseNumbers<3>(values, 0, prefix + "rotvec");
    if (!rad) return R::failure(rad.error());
    return R::success(RotvecInput{rad.value()});
}

// The one value after an optimise flag such as --method.
Result<std::string> takeValue(const std::vector<std::string>& args, std::size_t& next, const std::string& flag,
                              const char* expected) {
    using R = Result<std::string>;
    if (next == args.size() || isFlagLike(args[next])) return R::failure(flag + ": expected " + expected);
    return R::success(args[next++]);
}

Result<int> parseIterationCount(const std::string& text) {
    int count = 0;
    if (parseWholeNumber(text, 1, kMaxOptimiseIterations, count) == NumberError::None)
        return Result<int>::success(count);
    return Result<int>::failure("--max-iter: " + quoteForMessage(text) + " is not a whole number from 1 to " +
                                std::to_string(kMaxOptimiseIterations));
}

constexpr InputFlag kFromDegFlag = {"--from-deg", "A1 A2 A3", 3};
constexpr InputFlag kToQuatFlag = {"--to-quat", "W X Y Z", 4};

// The N numbers after an optimise flag such as --from-deg, named after it.
template <std::size_t N>
Result<std::array<double, N>> takeNumbers(const std::vector<std::string>& args, std::size_t& next,
                                          const InputFlag& flag) {
    assert(flag.valueCount == N);
    const auto values = takeValues(args, next, flag);
    if (!values) return Result<std::array<double, N>>::failure(values.error());
    return parseNumbers<N>(values.value(), 0, flag.name);
}

// The flags after "optimise" (see optimise.h).
Result<OptimiseRequest> parseOptimise(const std::vector<std::string>& args, std::size_t next) {
    using R = Result<OptimiseRequest>;
    OptimiseRequest request;
    std::vector<std::string> seen;
    while (next < args.size()) {
        const std::string& arg = args[next++];
        if (isFlagLike(arg)) {
            for (const std::string& earlier : seen)
                if (earlier == arg) return R::failure(arg + " given twice");
            seen.push_back(arg);
        }
        if (arg == "--preset") {
            const auto preset = takeValue(args, next, arg, "a preset name (lock or harmless)");
            if (!preset) return R::failure(preset.error());
            if (!findOptimiserPreset(preset.value()))
                return R::failure("--preset: unknown preset " + quoteForMessage(preset.value()) +
                                  "; expected lock or harmless");
            request.preset = preset.value();
        } else if (arg == "--seq") {
            const auto seq = takeValue(args, next, arg, "a sequence such as XYZ");
            if (!seq) return R::failure(seq.error());
            request.seq = seq.value();
        } else if (arg == kFromDegFlag.name) {
            const auto deg = takeNumbers<3>(args, next, kFromDegFlag);
            if (!deg) return R::failure(deg.error());
            request.fromDeg = deg.value();
        } else if (arg == kToQuatFlag.name) {
            const auto wxyz = takeNumbers<4>(args, next, kToQuatFlag);
            if (!wxyz) return R::failure(wxyz.error());
            request.toQuat = QuatInput{wxyz.value()};
        } else if (arg == "--method") {
            const auto name = takeValue(args, next, arg, "gd or gn");
            if (!name) return R::failure(name.error());
            const auto method = kOptimiserMethodNames.parse(name.value());
            if (!method)
                return R::failure("--method: unknown method " + quoteForMessage(name.value()) +
                                  "; expected gd (gradient descent) or gn (Gauss-Newton)");
            request.settings.method = *method;
        } else if (arg == "--max-iter") {
            const auto text = takeValue(args, next, arg, "a number of steps");
            if (!text) return R::failure(text.error());
            const auto count = parseIterationCount(text.value());
            if (!count) return R::failure(count.error());
            request.settings.maxIterations = count.value();
        } else if (arg == "--tol") {
            const auto text = takeValue(args, next, arg, "a tolerance in radians");
            if (!text) return R::failure(text.error());
            const auto toleranceRad = parseDecimal(text.value(), arg);
            if (!toleranceRad) return R::failure(toleranceRad.error());
            if (!(toleranceRad.value() > 0.0))
                return R::failure("--tol: " + quoteForMessage(text.value()) + " is not a positive angle in radians");
            request.settings.toleranceRad = toleranceRad.value();
        } else if (arg == "--trace") {
            request.trace = true;
        } else if (isFlagLike(arg) || (arg.size() > 1 && arg[0] == '-')) {
            return R::failure("optimise: unknown flag " + quoteForMessage(arg));
        } else {
            return R::failure("optimise: unexpected argument " + quoteForMessage(arg));
        }
    }
    const bool own = request.seq || request.fromDeg || request.toQuat;
    if (request.preset && own)
        return R::failure("optimise: give --preset or your own problem (--seq, --from-deg, --to-quat), not both");
    if (!request.preset && !own)
        return R::failure(
            "optimise: no problem given: use --preset lock, --preset harmless, or --from-deg and --to-quat");
    if (!request.preset && !request.fromDeg) return R::failure("optimise: --to-quat needs --from-deg, the start");
    if (!request.preset && !request.toQuat) return R::failure("optimise: --from-deg needs --to-quat, the target");
    return R::success(request);
}

const InputFlag* findInputFlag(const std::string& arg) {
    for (const InputFlag& candidate : kInputFlags)
        if (arg == candidate.name) return &candidate;
    return nullptr;
}

constexpr InputFlag kVectorFlag = {"--vector", "VX VY VZ", 3};

// How an operation reads: its name, the word between its two rotations
// (none for one rotation), its operands' paths and an example.
struct OperationSyntax {
    CliMode mode;
    const char* name;
    const char* separator;
    const char* operands[2];
    const char* example;
};

constexpr OperationSyntax kOperationSyntaxes[] = {
    {CliMode::Compose,
     "compose",
     "then",
     {"compose.a", "compose.b"},
     "compose --axis-angle 0 1 0 90 then --axis-angle 1 0 0 -30"},
    {CliMode::Apply, "apply", nullptr, {"apply.rotation", nullptr}, "apply --axis-angle 0 0 1 90 --vector 1 0 0"},
    {CliMode::Interp,
     "interp",
     "to",
     {"interp.a", "interp.b"},
     "interp --axis-angle 0 0 1 170 to --axis-angle 0 0 1 -169 --t 0.5"},
};

// The arguments after an operation's name (see command_line.h).
Result<CommandLine> parseOperation(const std::vector<std::string>& args, const OperationSyntax& syntax) {
    using R = Result<CommandLine>;
    const std::string name = syntax.name;
    const std::string example = "; for example " + std::string(syntax.example);
    CommandLine commandLine;
    commandLine.mode = syntax.mode;
    std::array<std::optional<RotationInput>, 2> operands;
    std::array<const InputFlag*, 2> operandFlags{};
    std::size_t current = 0;
    std::vector<std::string> seen;
    bool vectorGiven = false;
    bool tGiven = false;
    for (std::size_t next = 1; next < args.size();) {
        const std::string& arg = args[next++];
        if (const InputFlag* flag = findInputFlag(arg)) {
            if (operandFlags[current] && !syntax.separator)
                return R::failure(name + ": give exactly one rotation: " + operandFlags[current]->name + " and " +
                                  flag->name + " both given");
            if (operandFlags[current])
                return R::failure(name + ": two rotations (" + operandFlags[current]->name + " and " + flag->name +
                                  ") where one is expected; put " + syntax.separator + " between the two");
            const std::string path = syntax.operands[current];
            const auto values = takeValues(args, next, *flag, syntax.separator);
            if (!values) return R::failure(path + ": " + values.error());
            auto input = parseInput(*flag, values.value(), path + ".");
            if (!input) return R::failure(input.error());
            operands[current] = input.take();
            operandFlags[current] = flag;
            continue;
        }
        if (syntax.separator && arg == syntax.separator) {
            if (current == 1) return R::failure(name + ": " + arg + " given twice" + example);
            if (!operandFlags[0]) return R::failure(name + ": no rotation before " + arg + example);
            current = 1;
            continue;
        }
        if (!isFlagLike(arg)) {
            if (arg.size() > 1 && arg[0] == '-') return R::failure(name + ": unknown flag " + quoteForMessage(arg));
            return R::failure(name + ": unexpected argument " + quoteForMessage(arg) + example);
        }
        for (const std::string& earlier : seen)
            if (earlier == arg) return R::failure(name + ": " + arg + " given twice");
        seen.push_back(arg);
        if (arg == "--json") {
            commandLine.json = true;
        } else if (arg == "--to-seq" && syntax.mode == CliMode::Compose) {
            const auto seq = takeValue(args, next, arg, "a sequence such as ZYX");
            if (!seq) return R::failure(seq.error());
            commandLine.compose.toSeq = seq.value();
        } else if (arg == "--to-seq") {
            return R::failure("--to-seq: only a conversion and compose answer with Euler angles; " + name +
                              " has none");
        } else if (arg == kVectorFlag.name && syntax.mode == CliMode::Apply) {
            const auto values = takeValues(args, next, kVectorFlag);
            if (!values) return R::failure(values.error());
            const auto vector = parseNumbers<3>(values.value(), 0, "apply.vector");
            if (!vector) return R::failure(vector.error());
            commandLine.apply.vector = vector.value();
            vectorGiven = true;
        } else if (arg == "--t" && syntax.mode == CliMode::Interp) {
            const auto text = takeValue(args, next, arg, "a number from 0 (at A) to 1 (at B)");
            if (!text) return R::failure(text.error());
            const auto t = parseDecimal(text.value(), "interp.t");
            if (!t) return R::failure(t.error());
            commandLine.interp.t = t.value();
            tGiven = true;
        } else if (arg == "--no-shortest" && syntax.mode == CliMode::Interp) {
            commandLine.interp.shortest = false;
        } else {
            return R::failure(name + ": unknown flag " + quoteForMessage(arg));
        }
    }
    if (!operandFlags[0]) return R::failure(name + ": no rotation given" + example);
    if (syntax.separator && current == 0)
        return R::failure(name + ": expected " + syntax.separator + " and a second rotation" + example);
    if (syntax.separator && !operandFlags[1])
        return R::failure(name + ": no rotation after " + syntax.separator + example);
    switch (syntax.mode) {
        case CliMode::Compose:
            commandLine.compose.a = *operands[0];
            commandLine.compose.b = *operands[1];
            break;
        case CliMode::Apply:
            if (!vectorGiven) return R::failure("apply: --vector VX VY VZ is missing, the vector to rotate" + example);
            commandLine.apply.rotation = *operands[0];
            break;
        default:
            if (!tGiven) return R::failure("interp: --t T is missing, from 0 (at A) to 1 (at B)" + example);
            commandLine.interp.a = *operands[0];
            commandLine.interp.b = *operands[1];
            break;
    }
    return R::success(commandLine);
}

}  // namespace

Result<CommandLine> parseCommandLine(const std::vector<std::string>& args) {
    using R = Result<CommandLine>;
    CommandLine commandLine;
    for (const std::string& arg : args) {
        if (arg == "--help" || arg == "-h") {
            commandLine.mode = CliMode::Help;
            return R::success(commandLine);
        }
    }

    for (const OperationSyntax& syntax : kOperationSyntaxes)
        if (!args.empty() && args[0] == syntax.name) return parseOperation(args, syntax);

    if (!args.empty() && args[0] == "trace") {
        auto trace = parseTraceArguments(args, 1);
        if (!trace) return R::failure(trace.error());
        commandLine.mode = CliMode::Trace;
        commandLine.trace = trace.take();
        return R::success(commandLine);
    }

    if (!args.empty() && args[0] == "optimise") {
        auto optimise = parseOptimise(args, 1);
        if (!optimise) return R::failure(optimise.error());
        commandLine.mode = CliMode::Optimise;
        commandLine.optimise = optimise.value();
        return R::success(commandLine);
    }

    const InputFlag* inputFlag = nullptr;
    bool batch = false;
    bool toSeqGiven = false;
    for (std::size_t next = 0; next < args.size();) {
        const std::string& arg = args[next++];
        if (const InputFlag* flag = findInputFlag(arg)) {
            if (inputFlag)
                return R::failure(std::string("give exactly one rotation: ") + inputFlag->name + " and " + flag->name +
                                  " both given");
            inputFlag = flag;
            const auto values = takeValues(args, next, *flag);
            if (!values) return R::failure(values.error());
            auto input = parseInput(*flag, values.value());
            if (!input) return R::failure(input.error());
            commandLine.request.input = input.take();
        } else if (arg == "--to-seq") {
            if (toSeqGiven) return R::failure("--to-seq given twice");
            if (next == args.size() || isFlagLike(args[next]))
                return R::failure("--to-seq: expected a sequence such as ZYX");
            toSeqGiven = true;
            commandLine.request.toSeq = args[next++];
        } else if (arg == "--json") {
            commandLine.json = true;
        } else if (arg == "--tools") {
            commandLine.request.tools = true;
        } else if (arg == "--batch") {
            batch = true;
        } else if (isFlagLike(arg) || (arg.size() > 1 && arg[0] == '-')) {
            return R::failure("unknown flag " + quoteForMessage(arg));
        } else {
            return R::failure("unexpected argument " + quoteForMessage(arg));
        }
    }

    if (batch) {
        if (args.size() != 1)
            return R::failure("--batch takes no other arguments: it reads one JSON object per line from stdin");
        commandLine.mode = CliMode::Batch;
        return R::success(commandLine);
    }
    if (!inputFlag)
        return R::failure(
            "no rotation given: use one of --euler, --quat, --matrix, --axis-angle, --rotvec, --from-tool, or --batch");
    return R::success(commandLine);
}

const char* helpText() {
    return R"(gimbal-convert: convert one 3D rotation into every form the lecture uses:
quaternion, rotation matrix, axis-angle, rotation vector and Euler angles,
with the gimbal-lock flag; compose two rotations in both orders, apply one to
a vector, interpolate between two; trace a recorded motion through the
Euler angles of a sequence, with its lock events and jumps.

Usage:
  gimbal-convert ROTATION [--to-seq SEQ] [--tools] [--json]
  gimbal-convert --batch  < lines.jsonl > answers.jsonl
  gimbal-convert compose ROTATION then ROTATION [--to-seq SEQ] [--json]
  gimbal-convert apply ROTATION --vector VX VY VZ [--json]
  gimbal-convert interp ROTATION to ROTATION --t T [--no-shortest] [--json]
  gimbal-convert optimise (--preset NAME | [--seq SEQ] --from-deg A1 A2 A3 --to-quat W X Y Z)
                          [--method gd|gn] [--max-iter N] [--tol RAD] [--trace]
  gimbal-convert trace FILE [--seq SEQ] [--margin DEG] [--jump DEG] [--format jsonl|csv]
                       [--summary-only] [--joint NAME] [--quat-order wxyz|xyzw]
                       [--euler SEQ --unit deg|rad]
  gimbal-convert --help

ROTATION is exactly one of:
  --euler SEQ A1 A2 A3      Euler angles in degrees. SEQ is three of X, Y, Z with
                            no two neighbours equal: UPPERCASE is intrinsic,
                            XYZ(a1,a2,a3) = Rx(a1)·Ry(a2)·Rz(a3); lowercase is
                            extrinsic, xyz(a1,a2,a3) = Rz(a3)·Ry(a2)·Rx(a1).
  --quat W X Y Z            quaternion; its norm must be within 0.001 of 1
                            (it is then normalised).
  --matrix M00 M01 M02 M10 M11 M12 M20 M21 M22
                            rotation matrix, row by row; it must be a proper
                            rotation within 1e-4 (max |(MᵀM − I)ij|).
  --axis-angle AX AY AZ DEG axis (any non-zero length, normalised) and angle
                            in degrees.
  --rotvec RX RY RZ         rotation vector: angle times unit axis, in radians.
  --from-tool TOOL[:ORDER] N1 N2 N3 [N4]
                            numbers as another tool writes them, in its own
                            axes, order and unit (docs/conventions.md), turned
                            into ours (x forward, y left, z up): three angles,
                            or for ros, gltf and scipy a quaternion x, y, z, w.
                            TOOL is one of
                              threejs:ORDER  new THREE.Euler(x, y, z, 'ORDER'), rad,
                                             ORDER XYZ (default) YXZ ZXY ZYX YZX XZY;
                                             x left, y up, z forward
                              unity          transform.eulerAngles (x, y, z), deg;
                                             x right, y up, z forward, left-handed
                              unreal         FRotator(Pitch, Yaw, Roll), deg;
                                             x forward, y right, z up, left-handed
                              ros            roll, pitch, yaw (fixed axes), rad, or
                                             x, y, z, w; x forward, y left, z up
                              aerospace      yaw, pitch, roll (intrinsic ZYX), deg;
                                             NED: x forward, y right, z down
                              blender:MODE   rotation_euler (x, y, z), rad, MODE as
                                             three.js's but extrinsic; z up
                              gltf           node.rotation x, y, z, w; y up, z forward
                              eigen:SEQ      R.eulerAngles(a0, a1, a2) = (e0, e1, e2),
                                             rad; SEQ intrinsic, as --euler (ZYX)
                              glm            glm::eulerAngles (pitch, yaw, roll), rad
                              scipy:SEQ      from_euler(SEQ, angles) as --euler (xyz),
                                             rad, or as_quat x, y, z, w
Options:
  --to-seq SEQ              Euler sequence of the output (default: the input's
                            sequence for --euler, else XYZ).
  --tools                   also the rotation as each of those tools writes it
                            (each in its default order, or in the order given
                            to --from-tool for its own tool), with the lock flag.
  --json                    print one JSON object (as --batch does) instead of text.

Angles up to 1e9 degrees in magnitude are accepted and wrapped.
Output: quaternion (w, x, y, z) with w >= 0; matrix rows; axis-angle with the
angle in [0°, 180°]; rotation vector (rad); Euler a1, a3 in (−180°, 180°],
a2 in [−90°, 90°] (XYZ-like) or [0°, 180°] (ZXZ-like). At gimbal lock a3 is
set to 0 and a1 carries the whole turn.

Examples (from the lecture):
  gimbal-convert --euler XYZ 10 90 30
      gimbal lock: R = Rx(10°)·Ry(90°)·Rz(30°) depends only on 10° + 30°,
      so it reads back as XYZ (40°, 90°, 0°) with gimbal lock: yes.
  gimbal-convert --axis-angle 0 1 0 90
      90° about y: quaternion (cos π/4, 0, sin π/4, 0) = (0.707107, 0, 0.707107, 0).
  gimbal-convert --quat 0.683013 -0.183013 0.683013 -0.183013
      the sword: q = q1·q0 with q0 = 90° about y, q1 = −30° about x
      (w = cos(−π/12)cos(π/4), x = sin(−π/12)cos(π/4), y = cos(−π/12)sin(π/4),
      z = sin(−π/12)sin(π/4)); the same rotation as --euler yxz 90 -30 0.
  gimbal-convert --euler xyz 10 20 30 --to-seq XYZ --json
      extrinsic xyz (10°, 20°, 30°) written as intrinsic XYZ, as one JSON object.
  gimbal-convert --from-tool unity 0 90 0 --tools
      Unity's yaw of 90° (clockwise seen from above, y up) is 90° about our
      −z (z up), and FRotator(0, 90, 0) in Unreal.

Operations (the first ROTATION is A, the second B; each is any of the forms above):
  compose A then B          both orders of the product: "A then B" = qB·qA (the
                            lecture's "q0 then q1" is q1·q0) and "B then A" =
                            qA·qB, each in every form, Euler angles in --to-seq
                            (default: the sequence of the first --euler, else
                            XYZ), and the angle between the two, 0 only when A
                            and B commute.
  apply R --vector VX VY VZ v rotated by R as R·v, and the whole quaternion
                            sandwich q·(0, v)·q⁻¹ (its w is 0): the two agree.
  interp A to B --t T       at T in [0, 1]: LERP (1 − T)·qA + T·qB, not
                            normalised, with its norm; NLERP; SLERP. If
                            dot(qA, qB) < 0, qB is negated first, which takes
                            the shorter arc, and the output says so.
                            --no-shortest keeps qB's sign: then the path may go
                            the long way round (339° for keyframes 21° apart).
                            A --quat keeps the sign it is given; the other forms
                            are canonical (w >= 0). Both arcs' angles are shown.
  Examples:
    gimbal-convert compose --axis-angle 0 1 0 90 then --axis-angle 1 0 0 -30
        the lecture's sword: A then B = q1·q0 = (0.683013, -0.183013, 0.683013, -0.183013)
    gimbal-convert apply --axis-angle 0 1 0 90 --vector 1 0 0
        90° about y takes x to -z.
    gimbal-convert interp --axis-angle 0 0 1 170 to --axis-angle 0 0 1 -169 --t 0.5 --no-shortest
        21° apart, the long way: 339°.
  Messages name the operand as --batch does: compose.a.quat, interp.t.

Batch mode (--batch):
  Reads stdin, one JSON object per line; writes one JSON object per line, in
  the same order. Each line holds exactly one of
    "euler": {"seq": "XYZ", "deg": [a1, a2, a3]}
    "quat": [w, x, y, z]
    "matrix": [[m00, m01, m02], [m10, m11, m12], [m20, m21, m22]]
    "axis_angle": {"axis": [x, y, z], "deg": angle}
    "rotvec": [x, y, z]                       (radians)
    "from_tool": {"tool": "threejs", "order": "ZYX", "values": [x, y, z]}
                                              (order optional, as --from-tool)
  and optionally "to_seq": "ZYX" and "tools": true. The answer has the keys
    "quat", "matrix", "axis_angle" {"axis", "deg"}, "rotvec",
    "euler" {"seq", "deg", "gimbal_lock"}, and with "tools" also
    "tools": [{"tool", "label", "axes", "form", "order", "names", "values",
               "unit", "gimbal_lock", "code"}, ...]
  with numbers at full precision. A line may instead hold one operation, its
  rotations written as {"quat": [...]} and so on:
    "compose": {"a": {...}, "b": {...}}       (and optionally "to_seq")
    "apply": {"rotation": {...}, "vector": [x, y, z]}
    "interp": {"a": {...}, "b": {...}, "t": t, "shortest": true}  (shortest optional)
  answered with the keys of the JSON form of the same command line
  (gimbal-convert compose ... --json). A bad line (malformed JSON, unknown or
  duplicate key, wrong count or type, not a rotation, an empty line, a line
  over 1 MiB) is answered by {"error": "line N: ..."} and the rest goes on.
  Example:
    printf '%s\n' '{"euler": {"seq": "XYZ", "deg": [10, 90, 30]}}' \
                  '{"quat": [0.7071, 0, 0.7071, 0], "to_seq": "ZYX"}' \
        | gimbal-convert --batch

Optimiser lab (optimise):
  Minimises the angle between a start and a target orientation twice with the
  same step rule: over the three Euler angles, and on the rotation itself (a
  step in the tangent space applied to the quaternion). Prints one JSON object
  with both runs' "iterations", "converged" and "final_error_rad", the
  smallest singular value of the Euler Jacobian ("sigma_min") at their start
  and end, and "iteration_ratio" (Euler over quaternion iterations).
  --preset NAME             lock: XYZ (0°, 89°, 90°), then 20° about world z,
                            the direction the gimbal has lost near the lock;
                            harmless: the same turn from XYZ (0°, 10°, 90°).
  --seq SEQ --from-deg A1 A2 A3 --to-quat W X Y Z
                            your own problem instead: start as Euler angles in
                            degrees (SEQ as for --euler, default XYZ), target
                            as a quaternion (norm within 0.001 of 1).
  --method gd|gn            gradient descent, step 0.5 (default), or
                            Gauss-Newton, damping 0.001.
  --max-iter N              at most N steps per run (default 10000).
  --tol RAD                 converged when the angle is at most RAD (default 1e-8).
  --trace                   add each run's "error_rad" and "sigma_min_trace",
                            one number per step, the start first.
  Example:
    gimbal-convert optimise --preset lock
      the Euler descent takes about 26 times the steps of the quaternion one.

Recordings (trace, docs/recordings.md):
  Reads a recorded orientation, FILE.csv or FILE.bvh, and writes each sample
  as Euler angles in SEQ, then a summary line.
    CSV: a header row, a time column t or time (seconds), and a quaternion
         (columns w,x,y,z or qw,qx,qy,qz in any order, or q0..q3) or three
         Euler angles (columns like ZYX_deg_1, ZYX_deg_2, ZYX_deg_3, or
         a1,a2,a3 with --euler and --unit); '#' lines are comments.
    BVH: HIERARCHY and MOTION; the orientation of one joint (default the
         root): its ancestors' and its own channel rotations, BVH's y-up
         axes turned into ours (x forward, y left, z up).
  --seq SEQ                 the sequence of the output angles (default XYZ).
  --margin DEG              a sample is locked when its middle angle is within
                            DEG of the lock (default 5).
  --jump DEG                a jump: a raw angle changing by more than DEG
                            between samples while the body turns less (default 30).
  --format jsonl|csv        JSON lines (default) or CSV with a header; the CSV's
                            summary line starts with "# summary ".
  --summary-only            only the summary.
  --joint NAME              BVH: the joint to follow.
  --quat-order wxyz|xyzw    CSV: the order of q0..q3 (default wxyz).
  --euler SEQ --unit deg|rad
                            CSV: the convention of columns a1, a2, a3.
  Each sample: {"t", "raw_deg" (as extracted), "filtered_deg" (unwrapped,
  continuous: the Euler filter), "lock", "lock_distance_deg", "jump"}; the
  summary: {"summary": {"file", "format", "seq", "margin_deg", "samples",
  "closest_lock_distance_deg", "lock_events": [{"start_s", "end_s",
  "samples"}], "jumps", "largest_jump": {"t", "angle", "change_deg"} or null}}.
  Example:
    gimbal-convert trace assets/recordings/aircraft_loop.csv --seq ZYX --summary-only
      an aircraft loop: locked from 2.84 s to 3.16 s (nose up) and from
      8.84 s to 9.16 s (nose down); yaw and roll flip by about 180° there.
  A file that cannot be read is one line naming the file and the line and
  column (or the BVH joint and frame), exit status 1.

Exit status: 0 on success; 1 if the input is not a rotation (in --batch: if
any line was bad); 2 if the command line cannot be read. A run that does not
converge within --max-iter is reported, not an error.
)";
}

}  // namespace gimbal
