// The one grammar for numbers typed by a user (--set NAME=VALUE, --vtk N): decimal floating
// point, the whole text, nothing else.
//   number   := sign? (digits ('.' digits?)? | '.' digits) (('e' | 'E') sign? digits)?
//   sign     := '+' | '-'          digits := [0-9]+
// No white space anywhere, no hexadecimal (0x10), no "inf" or "nan", no thousands separator
// or decimal comma ("1,5"). A value beyond the largest double (1e400) overflows; a non-zero
// value below the smallest normal double (1e-400, 1e-310) underflows: both are refused, with
// the reason, rather than silently read as inf, 0 or a denormal.
#pragma once

#include <string>

namespace demefg::cases {

struct ParsedNumber {
    bool ok = false;
    double value = 0.0;
    std::string problem; ///< why not, when !ok: "is not a decimal number", "overflows ..."
};

ParsedNumber parse_decimal(const std::string& text);

/// A whole number in [1, max] (for counts such as --vtk N), by the same grammar with no
/// fraction or exponent.
ParsedNumber parse_positive_integer(const std::string& text, double max);

} // namespace demefg::cases
