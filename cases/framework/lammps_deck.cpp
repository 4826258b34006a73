#include "cases/framework/lammps_deck.hpp"

#include <sstream>

namespace demefg::cases {

std::string lammps_deck_header(const Parameters& p, const std::string& what) {
    std::ostringstream o;
    o << "# demefg export lammps " << p.case_name() << ": " << what << " for LAMMPS\n"
      << "# (GRANULAR package; written for and run with the Debian build, 29 Sep 2021).\n"
      << "# Parameters (demefg run " << p.case_name() << " --set ... runs the same scene):\n";
    for (const auto& spec : p.specs())
        o << "#   " << spec.name << " = " << p.text(spec.name) << "\n";
    return o.str();
}

} // namespace demefg::cases
