// operations.cpp — compose, apply and interp over the core (see operations.h).
#include "cli/operations.h"

#include "core/interpolation.h"
#include "io/messages.h"

#include <algorithm>
#include <cmath>

namespace gimbal {

namespace {

// The unit quaternion of an operand, its messages prefixed with its path.
Result<Quat> operandQuat(const RotationInput& input, const char* path) {
    auto q = unitQuatOf(input);
    if (!q) return Result<Quat>::failure(std::string(path) + "." + q.error());
    return q;
}

}  // namespace

Result<Composition> composeRotations(const ComposeRequest& request) {
    using R = Result<Composition>;
    const auto a = operandQuat(request.a, "compose.a");
    if (!a) return R::failure(a.error());
    const auto b = operandQuat(request.b, "compose.b");
    if (!b) return R::failure(b.error());
    const auto seq = outputSeq(request.toSeq, {&request.a, &request.b});
    if (!seq) return R::failure(seq.error());
    Composition c;
    c.a = canonical(a.value());
    c.b = canonical(b.value());
    const Quat aThenB = hamilton(c.b, c.a);
    const Quat bThenA = hamilton(c.a, c.b);
    c.aThenB = conversionOf(aThenB, seq.value());
    c.bThenA = conversionOf(bThenA, seq.value());
    c.angleBetweenRad = angleBetween(aThenB, bThenA);
    return R::success(c);
}

Result<Application> applyRotation(const ApplyRequest& request) {
    using R = Result<Application>;
    const auto q = operandQuat(request.rotation, "apply.rotation");
    if (!q) return R::failure(q.error());
    Application result;
    for (std::size_t n = 0; n < 3; ++n) {
        const double component = request.vector[n];
        const std::string field = "apply.vector[" + std::to_string(n) + "]";
        if (!std::isfinite(component))
            return R::failure(field + ": " + formatNumber(component) + " is not a finite number");
        if (std::abs(component) > kMaxVectorComponent)
            return R::failure(field + ": " + formatNumber(component) + " is beyond ±" +
                              formatNumber(kMaxVectorComponent) + ", where R·v could overflow a double");
        result.vector[static_cast<glm::length_t>(n)] = component;
    }
    result.quat = canonical(q.value());
    result.matrix = quatToMatrix(result.quat);
    result.byMatrix = result.matrix * result.vector;
    result.sandwich = sandwichProduct(result.quat, result.vector);
    const glm::dvec3 difference =
        glm::abs(result.byMatrix - glm::dvec3(result.sandwich.x, result.sandwich.y, result.sandwich.z));
    result.largestDifference = std::max({difference.x, difference.y, difference.z});
    return R::success(result);
}

Result<Interpolation> interpolateRotations(const InterpRequest& request) {
    using R = Result<Interpolation>;
    const auto a = operandQuat(request.a, "interp.a");
    if (!a) return R::failure(a.error());
    const auto b = operandQuat(request.b, "interp.b");
    if (!b) return R::failure(b.error());
    if (!(request.t >= 0.0 && request.t <= 1.0))
        return R::failure("interp.t: " + formatNumber(request.t) + " is outside [0, 1]");
    Interpolation result;
    result.a = a.value();
    result.b = b.value();
    result.t = request.t;
    result.shortest = request.shortest;
    result.dot = glm::dot(result.a, result.b);
    const Arc arc = request.shortest ? Arc::Shorter : Arc::AsGiven;
    if (arc == Arc::AsGiven && norm(result.a + result.b) < kOppositeKeyframeChord)
        return R::failure(
            "interp.b: −qA, the same rotation as a at the opposite end of the 4-sphere; with shortest off "
            "(--no-shortest, \"shortest\": false) the way from q to −q is a full turn about any axis at all, so "
            "there is no one path");
    result.target = arc == Arc::Shorter ? shorterArcTarget(result.a, result.b) : result.b;
    result.negated = result.target != result.b;
    result.shorterArcRad = angleBetween(result.a, result.b);
    result.longerArcRad = 2.0 * kPi - result.shorterArcRad;
    result.pathArcRad = glm::dot(result.a, result.target) < 0.0 ? result.longerArcRad : result.shorterArcRad;
    result.lerp = quatLerp(result.a, result.target, request.t);
    result.lerpNorm = norm(result.lerp);
    result.nlerp.quat = nlerp(result.a, result.b, request.t, arc);
    result.slerp.quat = slerp(result.a, result.b, request.t, arc);
    for (InterpolationStep* step : {&result.nlerp, &result.slerp})
        step->turnedRad = 2.0 * arcAngle(result.a, step->quat);
    return R::success(result);
}

}  // namespace gimbal
