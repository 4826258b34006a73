// The LAMMPS driver (cases/crosscode/lammps_driver.hpp) keeps a peer's failure a failure: a
// deck LAMMPS refuses is recorded with its ERROR line and never yields a number, and the decks
// after it in the batch still run. Needs LAMMPS; skipped when it is not installed.
#define BOOST_TEST_MODULE crosscode_driver
#include <boost/test/unit_test.hpp>

#include "verification/support/scratch.hpp"

#include "cases/crosscode/lammps_driver.hpp"

#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace {

using namespace demefg::cases::crosscode;
namespace utf = boost::unit_test;

const std::optional<PeerProgram>& lammps() {
    static const std::optional<PeerProgram> installed = find_lammps();
    return installed;
}

struct AnnounceAbsentPeer {
    AnnounceAbsentPeer() {
        if (!lammps())
            std::cerr << "crosscode_driver: LAMMPS is not installed (neither lmp nor lmp_serial "
                         "on PATH): skipped; `apt-get install lammps` enables it.\n";
    }
};
BOOST_TEST_GLOBAL_FIXTURE(AnnounceAbsentPeer);

utf::assertion_result peer_installed(utf::test_unit_id) {
    return utf::assertion_result(lammps().has_value());
}

/// A deck that runs nothing and prints x = 2 (an equal-style expression evaluated by LAMMPS).
LammpsDeck printing_deck(const std::string& label) {
    return {label, print_result_command({{"x", "1+1"}})};
}

} // namespace

BOOST_AUTO_TEST_CASE(a_refused_deck_is_recorded_with_its_error_line_and_the_next_deck_still_runs,
                     *utf::description("a deck LAMMPS refuses gives its ERROR line and no "
                                       "number; the batch goes on with the next deck") *
                         utf::precondition(peer_installed)) {
    const std::vector<LammpsDeck> decks = {printing_deck("first"),
                                           {"refused", "no_such_lammps_command 1 2 3\n"},
                                           printing_deck("third")};
    const auto scratch = demefg::verification::scratch_folder("refused");
    const auto results = run_lammps_decks(*lammps(), decks, scratch);
    std::filesystem::remove_all(scratch);
    BOOST_REQUIRE_EQUAL(results.size(), 3u);
    BOOST_TEST(results[0].ok());
    BOOST_TEST(results[0].values.at("x") == 2.0);
    BOOST_TEST(!results[1].ok());
    BOOST_TEST(results[1].values.empty());
    BOOST_TEST(results[1].failure.find("ERROR") != std::string::npos, results[1].failure);
    BOOST_TEST(results[2].ok());
    BOOST_TEST(results[2].values.at("x") == 2.0);
}

BOOST_AUTO_TEST_CASE(a_deck_that_prints_no_result_is_a_failure_not_a_number,
                     *utf::description("a deck that ends without its result line is a failure") *
                         utf::precondition(peer_installed)) {
    const auto scratch = demefg::verification::scratch_folder("silent");
    const auto results = run_lammps_decks(*lammps(), {{"silent", "variable a equal 1\n"}}, scratch);
    std::filesystem::remove_all(scratch);
    BOOST_REQUIRE_EQUAL(results.size(), 1u);
    BOOST_TEST(!results[0].ok());
    BOOST_TEST(results[0].values.empty());
}
