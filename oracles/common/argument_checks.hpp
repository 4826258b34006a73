// Argument validation shared by the oracle functions: one line naming the argument, its
// value and the allowed range, thrown as std::invalid_argument.
#pragma once
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

namespace demefg::oracle::detail {

/// The shortest decimal text that reads back as `value` ("1.2", not "1.19999...").
inline std::string format_number(double value) {
    char buffer[32];
    const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
    return error == std::errc{} ? std::string(buffer, end) : std::string("?");
}

/// Throws "name = value is outside range" unless `ok`. Callers write the condition so that
/// NaN fails it (comparisons with NaN are false).
inline void require(bool ok, const char* name, double value, const char* range) {
    if (!ok) {
        throw std::invalid_argument(std::string(name) + " = " + format_number(value) +
                                    " is outside " + range);
    }
}

/// value in (0, inf), finite.
inline void require_positive(const char* name, double value) {
    require(std::isfinite(value) && value > 0.0, name, value, "(0, inf)");
}

/// value in [0, inf), finite.
inline void require_non_negative(const char* name, double value) {
    require(std::isfinite(value) && value >= 0.0, name, value, "[0, inf)");
}

} // namespace demefg::oracle::detail
