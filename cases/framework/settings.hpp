// Parameter settings as studies write them: typed, so a number reaches the case exactly as
// the study computed it (no printf round trip that would round 0.123456 to "0.123"), and
// validated by the case's own parameter declarations as if typed on the command line.
//   Settings s = {{"model", "hertz"}, {"damping_ratio", zeta}, {"dt_fraction", 0.01}};
//   Parameters p = with(restitution_parameters(), s);
#pragma once

#include "cases/framework/parameters.hpp"

#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace demefg::cases {

/// One NAME = VALUE: a number for a number parameter, text for a choice.
struct Setting {
    std::string name;
    std::variant<double, std::string> value;

    template <class T, std::enable_if_t<std::is_arithmetic_v<T>, int> = 0>
    Setting(std::string n, T number) : name(std::move(n)), value(double(number)) {}
    Setting(std::string n, std::string choice) : name(std::move(n)), value(std::move(choice)) {}
    Setting(std::string n, const char* choice) : name(std::move(n)), value(std::string(choice)) {}
};

using Settings = std::vector<Setting>;

/// `a` followed by `b` (a later setting of the same name wins, as on the command line).
inline Settings join(Settings a, const Settings& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

/// `base` with the settings applied in order; throws UsageError as the command line would.
inline Parameters with(Parameters base, const Settings& settings) {
    for (const Setting& s : settings) {
        if (const double* x = std::get_if<double>(&s.value))
            base.set(s.name, *x);
        else
            base.set(s.name, std::get<std::string>(s.value));
    }
    base.check_applicability();
    return base;
}

} // namespace demefg::cases
