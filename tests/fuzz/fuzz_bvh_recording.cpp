// fuzz_bvh_recording.cpp — libFuzzer target for the BVH recording reader
// (recording.h). Any bytes are read following the root, then following the
// last joint of the hierarchy read; what must hold is
// fuzz_recording_check.h's.
#include "fuzz_recording_check.h"

#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const auto root = gimbal::parseBvhRecording(text, "fuzz.bvh", {});
    checkRecordingRead(root, "fuzz.bvh");
    if (root.ok()) {
        gimbal::RecordingOptions options;
        options.joint = root.value().joints.back();
        checkRecordingRead(gimbal::parseBvhRecording(text, "fuzz.bvh", options), "fuzz.bvh");
    }
    return 0;
}
