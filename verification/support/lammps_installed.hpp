// LAMMPS for the tests that run an exported deck in it (label crosscode): found once, a
// precondition that skips a test case when it is absent, and a global fixture that says so on
// the line CTest's SKIP_REGULAR_EXPRESSION ("is not installed (") matches.
//   BOOST_TEST_GLOBAL_FIXTURE(demefg::verification::AnnounceAbsentLammps);
//   BOOST_AUTO_TEST_CASE(x, *utf::precondition(demefg::verification::lammps_installed)) {...}
#pragma once

#include "cases/crosscode/lammps_driver.hpp"
#include "cases/crosscode/peer_program.hpp"

#include <boost/test/unit_test.hpp>

#include <iostream>
#include <optional>

namespace demefg::verification {

inline const std::optional<cases::crosscode::PeerProgram>& lammps() {
    static const std::optional<cases::crosscode::PeerProgram> installed =
        cases::crosscode::find_lammps();
    return installed;
}

inline boost::unit_test::assertion_result lammps_installed(boost::unit_test::test_unit_id) {
    return boost::unit_test::assertion_result(lammps().has_value());
}

struct AnnounceAbsentLammps {
    AnnounceAbsentLammps() {
        if (!lammps())
            std::cerr << boost::unit_test::framework::master_test_suite().p_name.get()
                      << ": LAMMPS is not installed (neither lmp nor lmp_serial on PATH): "
                         "skipped; `apt-get install lammps` enables it.\n";
    }
};

} // namespace demefg::verification
