// fuzz_batch.cpp — libFuzzer target for gimbal-convert's --batch line reader
// (batch.h, batch_scan.h).
//
// The input is split into lines as runBatch splits them, and each line goes
// through convertBatchLine, the fast scanner and the full parser. What must
// hold: no crash, leak, hang or undefined behaviour; every line gives exactly
// one output line; whatever the fast scanner accepts, the full parser accepts
// with the same request, bit for bit (batch_scan.h's contract).
#include "cli/batch.h"
#include "cli/batch_scan.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

namespace {

[[noreturn]] void failOn(std::string_view line, const char* what) {
    std::fprintf(stderr, "%s: %.*s\n", what, static_cast<int>(line.size()), line.data());
    std::abort();
}

void checkLine(std::string_view line, std::uint64_t number) {
    std::string out;
    gimbal::convertBatchLine(line, number, out);
    if (out.empty() || out.back() != '\n' || out.find('\n') != out.size() - 1)
        failOn(line, "not exactly one output line");

    gimbal::ConversionRequest scanned;
    if (!gimbal::scanBatchRequest(line, scanned)) return;
    const auto full = gimbal::parseBatchRequestJson(line);
    if (!full.ok()) failOn(line, "the scanner accepted a line the full parser refuses");
    const auto* conversion = std::get_if<gimbal::ConversionRequest>(&full.value());
    if (!conversion) failOn(line, "the scanner accepted an operation");
    if (!gimbal::sameRequestBits(scanned, *conversion))
        failOn(line, "the scanner and the full parser read different requests");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view input(reinterpret_cast<const char*>(data), size);
    std::uint64_t number = 1;
    std::size_t start = 0;
    while (start < input.size()) {
        std::size_t end = input.find('\n', start);
        if (end == std::string_view::npos) end = input.size();
        checkLine(input.substr(start, end - start), number++);
        start = end + 1;
    }
    return 0;
}
