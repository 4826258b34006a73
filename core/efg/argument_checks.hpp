// Argument checks shared by the EFG assembly routines: one line naming the routine, the
// parameter, its value and the allowed range.
#pragma once

#include <sstream>
#include <stdexcept>

namespace demefg::efg::detail {

/// Throws std::invalid_argument unless value > 0 (NaN is refused too).
inline void require_positive(const char* routine, const char* name, double value,
                             const char* unit) {
    if (value > 0.0) return;
    std::ostringstream m;
    m << routine << ": " << name << " = " << value << " is outside the allowed range (0, inf) "
      << unit;
    throw std::invalid_argument(m.str());
}

} // namespace demefg::efg::detail
