// fuzz_csv_recording.cpp — libFuzzer target for the CSV recording reader
// (recording.h). Any bytes are read twice, with the default options and with
// q0..q3 as x, y, z, w and a1..a3 as ZYX degrees; what must hold is
// fuzz_recording_check.h's.
#include "fuzz_recording_check.h"

#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    checkRecordingRead(gimbal::parseCsvRecording(text, "fuzz.csv", {}), "fuzz.csv");
    gimbal::RecordingOptions options;
    options.quatOrder = gimbal::QuatOrder::Xyzw;
    options.eulerSeq = gimbal::EulerSeq::parse("ZYX");
    options.eulerUnit = gimbal::AngleUnit::Deg;
    checkRecordingRead(gimbal::parseCsvRecording(text, "fuzz.csv", options), "fuzz.csv");
    return 0;
}
