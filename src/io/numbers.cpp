// numbers.cpp — strict number parsing (see numbers.h).
#include "io/numbers.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>

namespace gimbal {

NumberError parseWholeNumber(std::string_view text, long long min, long long max, long long& out) {
    if (!text.empty() && text[0] == '+') text.remove_prefix(1);
    if (text.empty() || text[0] == '+' || (text[0] == '-' && text.size() == 1)) return NumberError::NotANumber;
    long long value = 0;
    const char* end = text.data() + text.size();
    const auto [stop, error] = std::from_chars(text.data(), end, value, 10);
    if (error == std::errc::invalid_argument || stop != end) return NumberError::NotANumber;
    if (error == std::errc::result_out_of_range || value < min || value > max) return NumberError::OutOfRange;
    out = value;
    return NumberError::None;
}

NumberError parseWholeNumber(std::string_view text, int min, int max, int& out) {
    long long value = 0;
    const NumberError error = parseWholeNumber(text, static_cast<long long>(min), static_cast<long long>(max), value);
    if (error == NumberError::None) out = static_cast<int>(value);
    return error;
}

NumberError parseDecimalNumber(std::string_view text, double& out) {
    // std::strtod alone would also read "nan", "inf", "infinity", hexadecimal
    // floats and leading spaces, none of which anyone types as an angle.
    bool hasDigit = false;
    for (const char c : text) {
        if (c >= '0' && c <= '9') {
            hasDigit = true;
        } else if (c != '+' && c != '-' && c != '.' && c != 'e' && c != 'E') {
            return NumberError::NotANumber;
        }
    }
    if (!hasDigit) return NumberError::NotANumber;
    const std::string copy(text);  // strtod needs the terminating NUL
    errno = 0;
    char* end = nullptr;
    const double value = std::strtod(copy.c_str(), &end);
    if (end != copy.c_str() + copy.size()) return NumberError::NotANumber;
    // ERANGE also flags underflow (1e-400), a harmless 0; only overflow
    // loses the number.
    if (errno == ERANGE && std::isinf(value)) return NumberError::OutOfRange;
    out = value;
    return NumberError::None;
}

NumberError parseSize(std::string_view text, int minSide, int maxSide, int& width, int& height) {
    const std::size_t x = text.find('x');
    if (x == std::string_view::npos) return NumberError::NotANumber;
    int w = 0;
    int h = 0;
    const std::string_view wText = text.substr(0, x);
    const std::string_view hText = text.substr(x + 1);
    // Signs are no part of a size.
    for (const std::string_view side : {wText, hText}) {
        if (side.empty() || side.find_first_not_of("0123456789") != std::string_view::npos)
            return NumberError::NotANumber;
    }
    const NumberError wError = parseWholeNumber(wText, minSide, maxSide, w);
    const NumberError hError = parseWholeNumber(hText, minSide, maxSide, h);
    if (wError != NumberError::None) return wError;
    if (hError != NumberError::None) return hError;
    width = w;
    height = h;
    return NumberError::None;
}

}  // namespace gimbal
