// Selecting by name with a POSIX extended regular expression, as `ctest -R` does (for
// `demefg bench --filter` and `demefg report --filter`). POSIX regcomp rather than
// std::regex: the latter draws -Wmaybe-uninitialized from GCC 12 in the sanitizer build.
#pragma once

#include <string>

#include <regex.h>

namespace demefg::cases {

class NameFilter {
  public:
    /// Throws UsageError "<option> = '<pattern>' is not a valid ... regular expression".
    NameFilter(const std::string& pattern, const std::string& option);
    ~NameFilter();
    NameFilter(const NameFilter&) = delete;
    NameFilter& operator=(const NameFilter&) = delete;

    bool matches(const std::string& name) const;

  private:
    regex_t compiled_;
};

} // namespace demefg::cases
