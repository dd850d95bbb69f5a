// numbers.h — the one parser for numbers on every command line and in
// scripts (gimbal-render, gimbal-lab, gimbal-convert).
//
// Strict: the whole text is the number, with no spaces, no trailing
// characters, no "nan", "inf" or hexadecimal forms, and a value that does
// not fit is an error rather than a wrapped or clamped one
// (`--size 4294967312x16` is refused, not read as 16x16).
#pragma once

#include <string_view>

namespace gimbal {

enum class NumberError {
    None,
    NotANumber,  // not the form asked for
    OutOfRange,  // the form is right, the value does not fit (or is outside [min, max])
};

// A whole number in [min, max]: an optional '-' or '+' and decimal digits.
NumberError parseWholeNumber(std::string_view text, long long min, long long max, long long& out);
NumberError parseWholeNumber(std::string_view text, int min, int max, int& out);

// A plain decimal number (digits, sign, '.', exponent) that is finite as a
// double; underflow to 0 is accepted, overflow is OutOfRange.
NumberError parseDecimalNumber(std::string_view text, double& out);

// "WxH" with both sides whole numbers in [minSide, maxSide].
NumberError parseSize(std::string_view text, int minSide, int maxSide, int& width, int& height);

}  // namespace gimbal
