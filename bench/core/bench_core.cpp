// bench_core.cpp — the rotation core against GLM, operation by operation.
//
// Each pair times our function and GLM's nearest equivalent on the same
// precomputed random inputs (inputs.h), in double on both sides, plus GLM in
// float where GLM is commonly used in float (ours is double only). Pairs, with
// the conventions that make them the same rotation (checked numerically by
// equivalence.cpp before anything is timed):
//   Euler → quaternion  eulerToQuat("xyz")     glm::dquat(dvec3)          extrinsic xyz = Rz·Ry·Rx
//   Euler → matrix      eulerToMatrix("XYZ")   glm::eulerAngleXYZ (mat4)  intrinsic XYZ = Rx·Ry·Rz
//   quaternion → Euler  quatToEuler("xyz")     glm::eulerAngles(quat)     extrinsic xyz
//   matrix → Euler      matrixToEuler("XYZ")   glm::extractEulerAngleXYZ  intrinsic XYZ
//   quaternion → matrix quatToMatrix           glm::mat3_cast
//   matrix → quaternion matrixToQuat           glm::quat_cast
//   SLERP               slerp                  glm::slerp                 both take the shorter arc
// plus our quatToEuler in four conventions (Tait–Bryan/proper × intrinsic/
// extrinsic), the two repairs of the lecture's drift (our gramSchmidt of a
// 3×3 against glm::normalize of a quaternion, float as the drift lesson
// composes and double), and the libm calls these are made of.
//
// Names are operation/side/precision; run-core.sh turns them into the table of
// docs/performance.md. Times are per operation on independent inputs, so they
// measure throughput (out-of-order overlap of successive calls), the way a
// caller converting many rotations sees them.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/euler_angles.hpp>

#include "core/angles.h"
#include "core/euler.h"
#include "core/interpolation.h"
#include "core/matrix.h"
#include "core/quaternion.h"
#include "equivalence.h"
#include "inputs.h"

namespace gimbal::bench {

namespace {

// Runs op(n) on input n, cycling through the arrays. DoNotOptimize's memory
// clobber keeps the result alive and stops the compiler from hoisting or
// merging iterations; the index arithmetic is the same for every benchmark.
template <class Op>
void cycled(benchmark::State& state, Op op) {
    std::size_t n = 0;
    for ([[maybe_unused]] auto iteration : state) {
        auto result = op(n & kInputMask);
        benchmark::DoNotOptimize(result);
        ++n;
    }
    state.SetItemsProcessed(state.iterations());
}

// The fastest repetition. On a shared machine other jobs only ever add time,
// so with many short, randomly interleaved repetitions the minimum is the
// estimate least disturbed by them; run-core.sh reports it beside the median.
double fastest(const std::vector<double>& values) { return *std::min_element(values.begin(), values.end()); }

template <class Op>
void add(const std::string& name, Op op) {
    benchmark::RegisterBenchmark(name.c_str(), [op](benchmark::State& state) {
        cycled(state, op);
    })->ComputeStatistics("min", fastest);
}

void registerAll() {
    const CoreInputs& in = coreInputs();
    const EulerSeq xyzExtrinsic = *EulerSeq::parse("xyz");
    const EulerSeq xyzIntrinsic = *EulerSeq::parse("XYZ");

    // The cost of the harness itself: load one input, keep it alive.
    add("Harness/copy-quat/double", [&in](std::size_t n) { return in.quats[n]; });

    add("EulerToQuat/ours/double",
        [&in, xyzExtrinsic](std::size_t n) { return eulerToQuat(xyzExtrinsic, in.anglesRad[n]); });
    add("EulerToQuat/glm/double", [&in](std::size_t n) { return glm::dquat(in.anglesRad[n]); });
    add("EulerToQuat/glm/float", [&in](std::size_t n) { return glm::quat(in.anglesRadF[n]); });

    add("EulerToMatrix/ours/double",
        [&in, xyzIntrinsic](std::size_t n) { return eulerToMatrix(xyzIntrinsic, in.anglesRad[n]); });
    add("EulerToMatrix/glm/double", [&in](std::size_t n) {
        const glm::dvec3& a = in.anglesRad[n];
        return glm::eulerAngleXYZ(a.x, a.y, a.z);
    });
    add("EulerToMatrix/glm/float", [&in](std::size_t n) {
        const glm::vec3& a = in.anglesRadF[n];
        return glm::eulerAngleXYZ(a.x, a.y, a.z);
    });

    add("QuatToEuler/ours/double",
        [&in, xyzExtrinsic](std::size_t n) { return quatToEuler(xyzExtrinsic, in.quats[n]); });
    add("QuatToEuler/glm/double", [&in](std::size_t n) { return glm::eulerAngles(in.quats[n]); });
    add("QuatToEuler/glm/float", [&in](std::size_t n) { return glm::eulerAngles(in.quatsF[n]); });

    add("MatrixToEuler/ours/double",
        [&in, xyzIntrinsic](std::size_t n) { return matrixToEuler(xyzIntrinsic, in.matrices[n]); });
    add("MatrixToEuler/glm/double", [&in](std::size_t n) {
        glm::dvec3 a;
        glm::extractEulerAngleXYZ(in.matrices4[n], a.x, a.y, a.z);
        return a;
    });
    add("MatrixToEuler/glm/float", [&in](std::size_t n) {
        glm::vec3 a;
        glm::extractEulerAngleXYZ(in.matrices4F[n], a.x, a.y, a.z);
        return a;
    });

    add("QuatToMatrix/ours/double", [&in](std::size_t n) { return quatToMatrix(in.quats[n]); });
    add("QuatToMatrix/glm/double", [&in](std::size_t n) { return glm::mat3_cast(in.quats[n]); });
    add("QuatToMatrix/glm/float", [&in](std::size_t n) { return glm::mat3_cast(in.quatsF[n]); });

    add("MatrixToQuat/ours/double", [&in](std::size_t n) { return matrixToQuat(in.matrices[n]); });
    add("MatrixToQuat/glm/double", [&in](std::size_t n) { return glm::quat_cast(in.matrices[n]); });
    add("MatrixToQuat/glm/float", [&in](std::size_t n) { return glm::quat_cast(in.matricesF[n]); });

    add("Slerp/ours/double", [&in](std::size_t n) { return slerp(in.quats[n], in.quatsB[n], in.t[n]); });
    add("Slerp/glm/double", [&in](std::size_t n) { return glm::slerp(in.quats[n], in.quatsB[n], in.t[n]); });
    add("Slerp/glm/float", [&in](std::size_t n) { return glm::slerp(in.quatsF[n], in.quatsBF[n], in.tF[n]); });

    // Our extraction by kind of sequence: the Tait–Bryan path rotates the
    // quaternion first, the proper path does not; intrinsic reverses the
    // sequence and the angles.
    for (const char* name : {"XYZ", "xyz", "ZXZ", "zxz"}) {
        const EulerSeq seq = *EulerSeq::parse(name);
        add(std::string("QuatToEulerSeq/ours/") + name,
            [&in, seq](std::size_t n) { return quatToEuler(seq, in.quats[n]); });
    }

    // The lecture's "Gram–Schmidt is computationally expensive": the repair a
    // drifting 3×3 needs after each product against the one a quaternion needs.
    add("Renormalise/gram-schmidt/float", [&in](std::size_t n) { return gramSchmidt(in.matricesF[n]); });
    add("Renormalise/quat-normalize/float", [&in](std::size_t n) { return glm::normalize(in.quatsF[n]); });
    add("Renormalise/gram-schmidt/double", [&in](std::size_t n) { return gramSchmidt(in.matrices[n]); });
    add("Renormalise/quat-normalize/double", [&in](std::size_t n) { return glm::normalize(in.quats[n]); });

    // The libm calls the functions above are made of, one call per operation
    // on the same kind of arguments, to account for where the time goes.
    add("Libm/sin", [&in](std::size_t n) { return std::sin(in.anglesRad[n].x); });
    add("Libm/sin+cos(fused-to-sincos)", [&in](std::size_t n) {
        const double a = in.anglesRad[n].x;
        return glm::dvec2(std::sin(a), std::cos(a));
    });
    add("Libm/atan2", [&in](std::size_t n) { return std::atan2(in.quats[n].x, in.quats[n].w); });
    add("Libm/atan", [&in](std::size_t n) { return std::atan(in.quats[n].x); });
    add("Libm/asin", [&in](std::size_t n) { return std::asin(in.quats[n].x); });
    add("Libm/acos", [&in](std::size_t n) { return std::acos(in.quats[n].x); });
    add("Libm/sqrt", [&in](std::size_t n) { return std::sqrt(in.t[n]); });
    add("Libm/remainder(x,2pi)", [&in](std::size_t n) { return std::remainder(3.0 * in.anglesRad[n].x, 2.0 * kPi); });
    add("Libm/divide", [&in](std::size_t n) { return in.quats[n].x / in.t[n]; });
}

}  // namespace

}  // namespace gimbal::bench

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    // Timings of two functions that compute different rotations would compare
    // different work: refuse to time anything unless every pair agrees.
    if (!gimbal::bench::checkEquivalence()) {
        std::fprintf(stderr, "gimbal_bench_core: equivalence check failed, no timings taken\n");
        return 1;
    }
    gimbal::bench::registerAll();
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
