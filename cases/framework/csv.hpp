// A study table or a run's series as CSV (RFC 4180 quoting), numbers in shortest round-trip
// form, so a CSV read back gives the same doubles.
#pragma once

#include "cases/framework/study.hpp"

#include <string>

namespace demefg::cases {

/// A table as CSV: header line of column names, then rows.
std::string to_csv(const Table& table);

} // namespace demefg::cases
