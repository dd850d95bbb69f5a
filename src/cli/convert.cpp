// convert.cpp — the checks of one gimbal-convert request, then the core's
// conversions (see convert.h).
#include "cli/convert.h"

#include "core/matrix.h"
#include "io/messages.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace gimbal {

namespace {

// Longest piece of user text quoted back in a message.
constexpr std::size_t kMaxQuotedBytes = 40;

// A field name such as "matrix[2][0]", built only when a message needs it:
// most lines are good, and a string per number would cost more than the maths.
struct Field {
    const char* base;
    int index = -1;
    int subIndex = -1;

    std::string str() const {
        std::string name = base;
        for (int n : {index, subIndex})
            if (n >= 0) name += '[' + std::to_string(n) + ']';
        return name;
    }
};

// The checks succeed with no allocation (an empty message), as most lines do.
using Check = Result<bool>;

Check checkFinite(double value, const Field& field) {
    if (std::isfinite(value)) return Check::success(true);
    return Check::failure(field.str() + ": " + formatNumber(value) + " is not a finite number");
}

Check checkAngle(double value, const Field& field, double limit, const char* unit) {
    if (auto finite = checkFinite(value, field); !finite) return finite;
    if (std::abs(value) <= limit) return Check::success(true);
    return Check::failure(field.str() + ": " + formatNumber(value) + unit + " is beyond ±" + formatNumber(limit) +
                          unit + ", where a double no longer holds the angle to a useful precision");
}

// Wrapping in degrees first is exact (remainder() is), so 360030° gives
// exactly the rotation of 30°; converting first would carry the rounding of
// the large radian value into sin and cos.
double wrappedDegToRad(double angleDeg) { return degToRad(std::remainder(angleDeg, 360.0)); }

template <std::size_t N>
Check checkAllFinite(const std::array<double, N>& values, const char* field) {
    for (std::size_t n = 0; n < N; ++n)
        if (auto finite = checkFinite(values[n], {field, static_cast<int>(n)}); !finite) return finite;
    return Check::success(true);
}

Result<Quat> fail(std::string message) { return Result<Quat>::failure(std::move(message)); }

Result<Quat> quatOf(const EulerInput& input) {
    const auto seq = parseEulerSeq(input.seq, "euler.seq");
    if (!seq) return fail(seq.error());
    glm::dvec3 anglesRad;
    for (std::size_t n = 0; n < 3; ++n) {
        if (auto angle = checkAngle(input.deg[n], {"euler.deg", static_cast<int>(n)}, kMaxAngleDeg, "°"); !angle)
            return fail(angle.error());
        anglesRad[static_cast<glm::length_t>(n)] = wrappedDegToRad(input.deg[n]);
    }
    return Result<Quat>::success(eulerToQuat(seq.value(), anglesRad));
}

// q normalised, if its norm is within kQuatNormTolerance of 1; field names it
// in the message. Its components are finite.
Result<Quat> unitWithinTolerance(const Quat& q, const char* field) {
    const double n = norm(q);
    if (n == 0.0) return fail(std::string(field) + ": (0, 0, 0, 0) has norm 0 and is not a rotation");
    if (!(std::abs(n - 1.0) <= kQuatNormTolerance))
        return fail(std::string(field) + ": norm " + formatNumber(n) + " is not within " +
                    formatNumber(kQuatNormTolerance) + " of 1; a rotation quaternion has norm 1");
    return normalized(q);
}

Result<Quat> quatOf(const QuatInput& input) {
    if (auto finite = checkAllFinite(input.wxyz, "quat"); !finite) return fail(finite.error());
    const auto& c = input.wxyz;
    return unitWithinTolerance(Quat(c[0], c[1], c[2], c[3]), "quat");
}

Result<Quat> quatOf(const MatrixInput& input) {
    glm::dvec3 rows[3];
    for (std::size_t r = 0; r < 3; ++r) {
        for (std::size_t c = 0; c < 3; ++c) {
            const double entry = input.rows[r][c];
            if (auto finite = checkFinite(entry, {"matrix", static_cast<int>(r), static_cast<int>(c)}); !finite)
                return fail(finite.error());
            rows[r][static_cast<glm::length_t>(c)] = entry;
        }
    }
    const auto rotation = asRotation(matrixFromRows(rows[0], rows[1], rows[2]));
    if (!rotation) {
        // The core's messages already start with "matrix ..." (the field).
        const std::string& why = rotation.error();
        return fail(why.rfind("matrix", 0) == 0 ? why : "matrix: " + why);
    }
    return Result<Quat>::success(matrixToQuat(rotation.value()));
}

Result<Quat> quatOf(const AxisAngleInput& input) {
    if (auto finite = checkAllFinite(input.axis, "axis_angle.axis"); !finite) return fail(finite.error());
    if (auto angle = checkAngle(input.deg, {"axis_angle.deg"}, kMaxAngleDeg, "°"); !angle) return fail(angle.error());
    glm::dvec3 axis(input.axis[0], input.axis[1], input.axis[2]);
    // Scaling by the largest component first keeps the squares in the length
    // from overflowing (1e200) or underflowing (1e-200) to a false zero.
    const double largest = std::max({std::abs(axis.x), std::abs(axis.y), std::abs(axis.z)});
    if (largest == 0.0) return fail("axis_angle.axis: (0, 0, 0) has zero length; an axis needs a direction");
    axis /= largest;
    axis /= glm::length(axis);
    return Result<Quat>::success(quatFromAxisAngle(axis, wrappedDegToRad(input.deg)));
}

Result<Quat> quatOf(const RotvecInput& input) {
    for (std::size_t n = 0; n < 3; ++n)
        if (auto angle = checkAngle(input.rad[n], {"rotvec", static_cast<int>(n)}, kMaxAngleRad, " rad"); !angle)
            return fail(angle.error());
    return Result<Quat>::success(quatFromRotationVector({input.rad[0], input.rad[1], input.rad[2]}));
}

Result<Quat> quatOf(const ToolInput& input) {
    const auto tool = kToolNames.parse(input.tool);
    if (!tool)
        return fail("from_tool.tool: unknown tool " + quoteForMessage(input.tool) + "; expected " + kToolNames.oneOf());
    if (auto order = toolVariant(*tool, input.order); !order) return fail("from_tool.order: " + order.error());
    const ToolConvention& convention = toolConvention(*tool);
    const std::size_t count = input.values.size();
    const bool angles = convention.writesAngles && count == 3;
    const bool quaternion = convention.writesQuat && count == 4;
    if (angles || quaternion) {
        const bool deg = convention.angleUnit == ToolUnit::Deg;
        for (std::size_t n = 0; n < count; ++n) {
            const Field field{"from_tool.values", static_cast<int>(n)};
            const auto ok =
                angles ? checkAngle(input.values[n], field, deg ? kMaxAngleDeg : kMaxAngleRad, deg ? "°" : " rad")
                       : checkFinite(input.values[n], field);
            if (!ok) return fail(ok.error());
        }
    }
    if (quaternion) {
        const auto& v = input.values;
        if (auto unit = unitWithinTolerance(Quat(v[3], v[0], v[1], v[2]), "from_tool.values"); !unit) return unit;
    }
    // The core checks the count of numbers, in the tool's own words.
    const auto q = fromTool(*tool, input.order, input.values);
    if (!q) return fail("from_tool: " + q.error());
    return q;
}

}  // namespace

std::string cutForMessage(std::string_view text, std::size_t maxBytes) {
    if (text.size() <= maxBytes) return std::string(text);
    std::size_t cut = maxBytes;
    // Back off over UTF-8 continuation bytes to the start of a letter.
    while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
    return std::string(text.substr(0, cut)) + "...";
}

std::string quoteForMessage(std::string_view text) {
    std::string quoted = "\"" + cutForMessage(text, kMaxQuotedBytes) + "\"";
    for (char& letter : quoted)
        if (static_cast<unsigned char>(letter) < 0x20 || letter == 0x7F) letter = '?';
    return quoted;
}

const char* inputKindName(const RotationInput& input) {
    static constexpr const char* kNames[] = {"euler", "quat", "matrix", "axis_angle", "rotvec", "from_tool"};
    return kNames[input.index()];
}

Result<EulerSeq> parseEulerSeq(std::string_view text, std::string_view field) {
    if (auto seq = EulerSeq::parse(text)) return Result<EulerSeq>::success(*seq);
    return Result<EulerSeq>::failure(
        std::string(field) + ": unknown Euler sequence " + quoteForMessage(text) +
        ": expected three of the letters X, Y, Z with no two neighbours equal, all uppercase "
        "(intrinsic, e.g. \"XYZ\") or all lowercase (extrinsic, e.g. \"zxz\")");
}

Result<Quat> unitQuatOf(const RotationInput& input) {
    const Result<Quat> q = std::visit([](const auto& form) { return quatOf(form); }, input);
    if (!q || std::holds_alternative<QuatInput>(input)) return q;
    return Result<Quat>::success(canonical(q.value()));
}

Result<EulerSeq> outputSeq(const std::optional<std::string>& toSeq,
                           std::initializer_list<const RotationInput*> inputs) {
    if (toSeq) return parseEulerSeq(*toSeq, "to_seq");
    for (const RotationInput* input : inputs)
        if (const auto* euler = std::get_if<EulerInput>(input))
            if (auto seq = EulerSeq::parse(euler->seq)) return Result<EulerSeq>::success(*seq);
    return Result<EulerSeq>::success(EulerSeq{});  // intrinsic XYZ
}

Conversion conversionOf(const Quat& unitQ, const EulerSeq& seq) {
    Conversion result;
    result.quat = canonical(unitQ);
    result.matrix = quatToMatrix(result.quat);
    result.axisAngle = toAxisAngle(result.quat);
    result.rotationVectorRad = toRotationVector(result.quat);
    result.seq = seq;
    result.euler = quatToEuler(seq, result.quat);
    return result;
}

Result<Conversion> convert(const ConversionRequest& request) {
    const Result<Quat> q = unitQuatOf(request.input);
    if (!q) return Result<Conversion>::failure(q.error());
    const Result<EulerSeq> seq = outputSeq(request.toSeq, {&request.input});
    if (!seq) return Result<Conversion>::failure(seq.error());
    Conversion conversion = conversionOf(q.value(), seq.value());
    if (request.tools) {
        const auto* typed = std::get_if<ToolInput>(&request.input);
        for (Tool tool : allTools()) {
            // The tool the numbers were typed in answers in the order typed.
            const bool same = typed && kToolNames.parse(typed->tool) == tool;
            for (ToolForm& form : toToolForms(tool, conversion.quat, same ? typed->order : ""))
                conversion.tools.push_back(std::move(form));
        }
    }
    return Result<Conversion>::success(std::move(conversion));
}

}  // namespace gimbal
