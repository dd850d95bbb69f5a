// make_recordings.cpp — make-recordings: writes the sample recordings of
// assets/recordings (docs/recordings.md), each chosen by its file name.
//
//   make-recordings OUT/aircraft_loop.csv   an aircraft flying a loop (CSV, quaternions)
//   make-recordings OUT/spinning_top.csv    a precessing, nutating top (CSV, ZXZ degrees)
//   make-recordings OUT/arm.bvh             a three-joint arm (BVH, three channel orders)
//
// The committed files are this program's output; a test regenerates each and
// compares the bytes (tests/validator). Everything is computed from closed
// forms of the sample number, printed with a fixed number of decimals.
#include "core/euler.h"
#include "io/files.h"
#include "io/messages.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

namespace gimbal {
namespace {

// Our axes: x forward, y left, z up. The aircraft climbs (nose up: about −y)
// through a whole loop in 12 s at 50 samples a second, heading 30°, rocking
// its wings by 3°: R = Rz(30°)·Ry(−30°/s·t)·Rx(3°·sin(2πt/4 s)), intrinsic
// ZYX (30°, −30°/s·t, roll). The nose is straight up at t = 3 s and straight
// down at t = 9 s: ZYX's lock, twice. The quaternion columns are in the order
// x, y, z, w, named.
std::string aircraftLoop() {
    std::string out =
        "# Gimbal Lab sample recording, made by make-recordings (tools/make_recordings.cpp).\n"
        "# An aircraft loop: heading 30 deg, pitching up through 360 deg in 12 s (30 deg/s),\n"
        "# rolling 3 deg sin(2 pi t / 4 s); intrinsic ZYX (30, -30 t, roll) in x forward, y left, z up.\n"
        "# The nose points straight up at t = 3 s and straight down at t = 9 s.\n"
        "time,qx,qy,qz,qw\n";
    const EulerSeq zyx(Axis::Z, Axis::Y, Axis::X, EulerFrame::Intrinsic);
    for (int n = 0; n <= 600; ++n) {
        const double t = n / 50.0;
        const double rollDeg = 3.0 * std::sin(2.0 * kPi * t / 4.0);
        const Quat q = canonical(eulerToQuat(zyx, degToRad(glm::dvec3(30.0, -30.0 * t, rollDeg))));
        out += formatted("%.2f,%.9f,%.9f,%.9f,%.9f\n", t, q.x + 0.0, q.y + 0.0, q.z + 0.0, q.w + 0.0);
    }
    return out;
}

// A heavy symmetric top in the classical Euler angles, ZXZ (precession φ,
// nutation θ, spin ψ): φ = 36°/s·t, θ = 20° + 5°·sin(2πt/1.5 s), ψ = 720°/s·t,
// 10 s at 100 samples a second. The angles are written as they grow (ψ
// reaches 7200°), not wrapped.
std::string spinningTop() {
    std::string out =
        "# Gimbal Lab sample recording, made by make-recordings (tools/make_recordings.cpp).\n"
        "# A spinning top: intrinsic ZXZ (precession 36 deg/s t, nutation 20 + 5 sin(2 pi t / 1.5 s),\n"
        "# spin 720 deg/s t) in degrees, z up.\n"
        "t,ZXZ_deg_1,ZXZ_deg_2,ZXZ_deg_3\n";
    for (int n = 0; n <= 1000; ++n) {
        const double t = n / 100.0;
        out += formatted("%.2f,%.4f,%.4f,%.4f\n", t, 36.0 * t, 20.0 + 5.0 * std::sin(2.0 * kPi * t / 1.5) + 0.0,
                         720.0 * t);
    }
    return out;
}

// An arm of three joints, each with its own channel order: the shoulder
// (positions, then Z, X, Y) lifts the arm sideways by 100° and swings it
// forward and back, the elbow (X, Z, Y) bends by up to 90°, the wrist (Y, X,
// Z) turns ±60°. 4 s at 30 frames a second. BVH's axes: y up.
std::string arm() {
    std::string out =
        "HIERARCHY\n"
        "ROOT Shoulder\n"
        "{\n"
        "  OFFSET 0.0 150.0 0.0\n"
        "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
        "  JOINT Elbow\n"
        "  {\n"
        "    OFFSET 30.0 0.0 0.0\n"
        "    CHANNELS 3 Xrotation Zrotation Yrotation\n"
        "    JOINT Wrist\n"
        "    {\n"
        "      OFFSET 25.0 0.0 0.0\n"
        "      CHANNELS 3 Yrotation Xrotation Zrotation\n"
        "      End Site\n"
        "      {\n"
        "        OFFSET 8.0 0.0 0.0\n"
        "      }\n"
        "    }\n"
        "  }\n"
        "}\n"
        "MOTION\n"
        "Frames: 120\n"
        "Frame Time: 0.033333\n";
    for (int n = 0; n < 120; ++n) {
        const double phase = 2.0 * kPi * n / 120.0;  // one cycle in 4 s
        const double lift = 50.0 - 50.0 * std::cos(phase);  // 0° .. 100°
        const double swing = 40.0 * std::sin(phase);
        const double bend = 45.0 - 45.0 * std::cos(2.0 * phase);
        const double twist = 60.0 * std::sin(3.0 * phase);
        out += formatted("0.0000 150.0000 0.0000 %.4f 0.0000 %.4f %.4f 0.0000 0.0000 %.4f 0.0000 0.0000\n", lift + 0.0,
                         swing + 0.0, bend + 0.0, twist + 0.0);
    }
    return out;
}

int run(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: make-recordings OUT/aircraft_loop.csv | OUT/spinning_top.csv | OUT/arm.bvh\n");
        return 2;
    }
    const std::string path = argv[1];
    const std::string name = std::filesystem::path(path).filename().string();
    const std::string text = name == "aircraft_loop.csv"  ? aircraftLoop()
                             : name == "spinning_top.csv" ? spinningTop()
                             : name == "arm.bvh"          ? arm()
                                                          : std::string();
    if (text.empty()) {
        std::fprintf(stderr,
                     "make-recordings: %s: not a recording it makes (aircraft_loop.csv, spinning_top.csv, arm.bvh)\n",
                     oneLine(name).c_str());
        return 2;
    }
    const auto written = writeFileAtomic(path, text);
    if (!written) {
        std::fprintf(stderr, "make-recordings: %s\n", oneLine(path + ": " + written.error()).c_str());
        return 1;
    }
    return 0;
}

}  // namespace
}  // namespace gimbal

int main(int argc, char** argv) { return gimbal::run(argc, argv); }
