// `demefg bench [--filter REGEX]`: runs the benchmark programs (the CTest label `bench`,
// never part of the test command) whose names match REGEX (POSIX extended, as ctest -R), one after
// the other, passing their output through. The list and the programs' paths are written by CMake
// into generated/benchmarks.hpp (build tree), so the runner needs no search.
#pragma once

#include <string>
#include <vector>

namespace demefg::cases {

/// Runs the matching benchmarks; returns 0 if all ran and passed, 1 otherwise. Throws
/// UsageError for an unknown option, an invalid REGEX or a REGEX that matches nothing.
int run_benchmarks(const std::vector<std::string>& args);

} // namespace demefg::cases
