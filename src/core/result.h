// result.h — a value or a one-line error message, for runtime failures.
//
// Core functions that can fail on user input (a zero quaternion, a matrix that
// is not a rotation) return Result<T> instead of a silent fallback value.
#pragma once

#include <cassert>
#include <optional>
#include <string>
#include <utility>

namespace gimbal {

template <class T>
class Result {
public:
    static Result success(T value) {
        Result r;
        r.value_ = std::move(value);
        return r;
    }
    static Result failure(std::string message) {
        Result r;
        r.error_ = std::move(message);
        return r;
    }

    bool ok() const { return value_.has_value(); }
    explicit operator bool() const { return ok(); }

    const T& value() const {
        assert(ok());
        return *value_;
    }
    // Moves the value out, for move-only types such as GL object owners.
    T take() {
        assert(ok());
        return std::move(*value_);
    }
    const std::string& error() const { return error_; }

private:
    Result() = default;
    std::optional<T> value_;
    std::string error_;
};

}  // namespace gimbal
