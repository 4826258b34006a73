#include "cases/framework/name_filter.hpp"

#include "cases/framework/parameters.hpp" // UsageError

namespace demefg::cases {

NameFilter::NameFilter(const std::string& pattern, const std::string& option) {
    if (regcomp(&compiled_, pattern.c_str(), REG_EXTENDED | REG_NOSUB) != 0)
        throw UsageError("option " + option + " = '" + pattern +
                         "' is not a valid (POSIX extended) regular expression");
}

NameFilter::~NameFilter() {
    regfree(&compiled_);
}

bool NameFilter::matches(const std::string& name) const {
    return regexec(&compiled_, name.c_str(), 0, nullptr, 0) == 0;
}

} // namespace demefg::cases
