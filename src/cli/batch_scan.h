// batch_scan.h — the fast path of the --batch line parser.
//
// nlohmann's parser costs about 4 µs a line here, more than the conversion and
// the output together, and the speed requirement (docs/gimbal-convert.md) is
// per line. This scanner reads the plain, common form of a batch line
// directly into a ConversionRequest: the keys of the format, each once, ASCII
// strings without escapes, JSON numbers, JSON whitespace. It never reports an
// error: anything else (an escape, a non-ASCII byte, a bad key or count, a
// number that overflows or underflows, malformed JSON) makes it give up, and
// the full parser (parseBatchRequestJson) reads the line and names the problem.
//
// So the scanner must accept only lines the full parser accepts, with the same
// request; the tests compare the two on valid and mutated lines.
#pragma once

#include "cli/convert.h"

#include <string_view>

namespace gimbal {

// True, with request filled, if the line is a valid batch line in the plain
// form; false means "ask the full parser", not "invalid".
bool scanBatchRequest(std::string_view line, ConversionRequest& request);

// True if the two requests are the same: the same input form, every number
// bit for bit (so -0 differs from 0), the same sequences. The check of the
// rule above, for the tests and the fuzzer.
bool sameRequestBits(const ConversionRequest& a, const ConversionRequest& b);

}  // namespace gimbal
