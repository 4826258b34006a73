// The Yade driver (cases/crosscode/yade_driver.hpp) keeps a peer's failure a failure: a script
// that raises is recorded with its exception and never yields a number, a script that ends the
// process is recorded with Yade's exit, and the scripts after either still run. Needs Yade;
// skipped when it is not installed.
#define BOOST_TEST_MODULE crosscode_yade_driver
#include <boost/test/unit_test.hpp>

#include "verification/support/scratch.hpp"

#include "cases/crosscode/yade_driver.hpp"

#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace {

using namespace demefg::cases::crosscode;
namespace utf = boost::unit_test;

const std::optional<PeerProgram>& yade() {
    static const std::optional<PeerProgram> installed = find_yade();
    return installed;
}

struct AnnounceAbsentPeer {
    AnnounceAbsentPeer() {
        if (!yade())
            std::cerr << "crosscode_yade_driver: Yade is not installed (yade: not found on "
                         "PATH): skipped; `apt-get install yade` enables it.\n";
    }
};
BOOST_TEST_GLOBAL_FIXTURE(AnnounceAbsentPeer);

utf::assertion_result peer_installed(utf::test_unit_id) {
    return utf::assertion_result(yade().has_value());
}

/// A script that returns x = 2, computed by Yade's Python (and a scene it can see: O exists).
YadeScript returning_script(const std::string& label) {
    return {label, "result['x'] = 1 + 1 + len(O.bodies)\n"};
}

} // namespace

BOOST_AUTO_TEST_CASE(a_raising_script_is_recorded_with_its_exception_and_the_next_still_runs,
                     *utf::description("a script that raises gives its exception and no number; "
                                       "the batch goes on with the next script") *
                         utf::precondition(peer_installed)) {
    const std::vector<YadeScript> scripts = {
        returning_script("first"),
        {"raises", "result['x'] = 1.0\nresult['y'] = 1.0 / 0.0\n"},
        {"not finite", "result['x'] = float('nan')\n"},
        returning_script("fourth")};
    const auto scratch = demefg::verification::scratch_folder("yade_raises");
    const auto results = run_yade_scripts(*yade(), scripts, scratch);
    std::filesystem::remove_all(scratch);
    BOOST_REQUIRE_EQUAL(results.size(), 4u);
    BOOST_TEST(results[0].ok(), results[0].failure);
    BOOST_TEST(results[0].values.at("x") == 2.0);
    BOOST_TEST(!results[1].ok());
    BOOST_TEST(results[1].values.empty());
    BOOST_TEST(results[1].failure.find("ZeroDivisionError") != std::string::npos,
               results[1].failure);
    BOOST_TEST(!results[2].ok());
    BOOST_TEST(results[2].values.empty());
    BOOST_TEST(results[3].ok(), results[3].failure);
    BOOST_TEST(results[3].values.at("x") == 2.0);
}

BOOST_AUTO_TEST_CASE(a_script_that_ends_the_process_is_a_failure_and_the_next_runs_in_a_new_one,
                     *utf::description("a script that ends Yade is recorded with the exit; the "
                                       "next script runs in a new process") *
                         utf::precondition(peer_installed)) {
    const std::vector<YadeScript> scripts = {{"exits", "import os\nos._exit(3)\n"},
                                             returning_script("second")};
    const auto scratch = demefg::verification::scratch_folder("yade_exits");
    const auto results = run_yade_scripts(*yade(), scripts, scratch);
    std::filesystem::remove_all(scratch);
    BOOST_REQUIRE_EQUAL(results.size(), 2u);
    BOOST_TEST(!results[0].ok());
    BOOST_TEST(results[0].values.empty());
    BOOST_TEST(results[0].failure.find("status 3") != std::string::npos, results[0].failure);
    BOOST_TEST(results[1].ok(), results[1].failure);
    BOOST_TEST(results[1].values.at("x") == 2.0);
}
