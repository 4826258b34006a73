// Writing a run's outputs: DIR/result.json and one CSV per series, each written to a
// temporary name and renamed, so a crash never leaves half a file.
#pragma once

#include "cases/framework/case_registry.hpp"

#include <string>

namespace demefg::cases {

/// Write `text` to `path` atomically (temporary file in the same directory, then rename).
void write_file_atomically(const std::string& path, const std::string& text);

/// A table as CSV: header line of column names, then rows (numbers in round-trip form).
std::string to_csv(const Table& table);

/// DIR/result.json per the command-line contract, and DIR/<series>.csv.
void write_result(const std::string& dir, const std::string& case_name, const Parameters& params,
                  const CaseResult& result);

/// The one-screen summary printed after a run.
std::string summary_text(const std::string& case_name, const Parameters& params,
                         const CaseResult& result);

} // namespace demefg::cases
