// Writing a run's outputs: DIR/result.json and one CSV per series, each written to a
// temporary name and renamed, so a crash never leaves half a file.
#pragma once

#include "cases/framework/case_registry.hpp"

#include <string>

namespace demefg::cases {

/// DIR/result.json per the command-line contract, and DIR/<series>.csv.
void write_result(const std::string& dir, const std::string& case_name, const Parameters& params,
                  const CaseResult& result);

/// The one-screen summary printed after a run.
std::string summary_text(const std::string& case_name, const Parameters& params,
                         const CaseResult& result);

} // namespace demefg::cases
