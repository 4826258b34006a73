#include "cases/framework/number_text.hpp"

#include <cfloat>
#include <cmath>
#include <cstdlib>

namespace demefg::cases {

namespace {

bool is_digit(char c) {
    return c >= '0' && c <= '9';
}

// True when `text` is a whole decimal number of the grammar in number_text.hpp.
bool matches_grammar(const std::string& text, bool integer_only) {
    std::size_t i = 0;
    const std::size_t n = text.size();
    if (i < n && (text[i] == '+' || text[i] == '-')) ++i;
    std::size_t mantissa_digits = 0;
    while (i < n && is_digit(text[i]))
        ++i, ++mantissa_digits;
    if (!integer_only && i < n && text[i] == '.') {
        ++i;
        while (i < n && is_digit(text[i]))
            ++i, ++mantissa_digits;
    }
    if (mantissa_digits == 0) return false;
    if (!integer_only && i < n && (text[i] == 'e' || text[i] == 'E')) {
        ++i;
        if (i < n && (text[i] == '+' || text[i] == '-')) ++i;
        std::size_t exponent_digits = 0;
        while (i < n && is_digit(text[i]))
            ++i, ++exponent_digits;
        if (exponent_digits == 0) return false;
    }
    return i == n;
}

// Any non-zero digit in the mantissa (before an exponent).
bool has_nonzero_mantissa(const std::string& text) {
    for (char c : text) {
        if (c == 'e' || c == 'E') break;
        if (c >= '1' && c <= '9') return true;
    }
    return false;
}

} // namespace

ParsedNumber parse_decimal(const std::string& text) {
    ParsedNumber r;
    if (!matches_grammar(text, false)) {
        r.problem = "is not a decimal number";
        return r;
    }
    const double x = std::strtod(text.c_str(), nullptr); // grammar checked: strtod reads it all
    if (std::isinf(x)) {
        r.problem = "overflows a double (largest 1.8e308)";
        return r;
    }
    if (has_nonzero_mantissa(text) && (x == 0.0 || std::abs(x) < DBL_MIN)) {
        r.problem = "underflows (below the smallest normal double, 2.2e-308)";
        return r;
    }
    r.ok = true;
    r.value = x;
    return r;
}

ParsedNumber parse_positive_integer(const std::string& text, double max) {
    ParsedNumber r;
    if (!matches_grammar(text, true) || text[0] == '-' || text[0] == '+') {
        r.problem = "is not a whole number written in decimal digits";
        return r;
    }
    r = parse_decimal(text);
    if (r.ok && !(r.value >= 1.0 && r.value <= max)) {
        r.ok = false;
        r.problem = "is outside [1, " + std::to_string((long long)max) + "]";
    }
    return r;
}

} // namespace demefg::cases
