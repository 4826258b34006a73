// What every exported LAMMPS deck opens with (`demefg export lammps CASE`): the command that
// wrote it, what it holds, the LAMMPS build it was written for, and the case's parameters as
// given, so `demefg run CASE --set ...` with them runs the same scene.
#pragma once

#include "cases/framework/parameters.hpp"

#include <string>

namespace demefg::cases {

/// "# demefg export lammps CASE: WHAT for LAMMPS\n# (GRANULAR package; ...)\n# Parameters
/// ...:\n#   name = value\n..." for the parameters p of the case.
std::string lammps_deck_header(const Parameters& p, const std::string& what);

} // namespace demefg::cases
