#include "cases/framework/case_registry.hpp"

namespace demefg::cases {

const CaseInfo& find_case(const std::string& name) {
    std::string known;
    for (const auto& c : all_cases()) {
        if (c.name == name) return c;
        known += (known.empty() ? "" : ", ") + c.name;
    }
    throw UsageError("unknown case '" + name + "' (known: " + known + ")");
}

} // namespace demefg::cases
