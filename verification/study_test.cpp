// The test of every registered study (cases/registry.cmake): CTest runs this program once per
// study, as `study_test -- ID [quick]`, under the test name study.ID with the labels and time
// limit of its registration. The test runs the study exactly as the report does
// (run_study) and asserts every check the study states, each with its requirement and
// measured value; the acceptance bands and their justification live with the study, where
// the report prints them. A study with no checks fails: a study must assert something.
#define BOOST_TEST_NO_MAIN
#define BOOST_TEST_ALTERNATIVE_INIT_API
#include <boost/test/unit_test.hpp>

#include "verification/support/study_checks.hpp"

#include "cases/framework/study_registry.hpp"

#include <iostream>
#include <string>

namespace {

using namespace demefg::cases;
namespace utf = boost::unit_test;

bool register_the_study() {
    const auto& master = utf::framework::master_test_suite();
    if (master.argc < 2 || master.argc > 3 ||
        (master.argc == 3 && std::string(master.argv[2]) != "quick")) {
        std::cerr << "usage: study_test [Boost.Test options] -- STUDY_ID [quick]\n";
        return false;
    }
    const StudyInfo* info = nullptr;
    try {
        info = &find_study(master.argv[1]);
    } catch (const std::exception& e) {
        std::cerr << "study_test: " << e.what() << "\n";
        return false;
    }
    StudyOptions options;
    options.quick = master.argc == 3;
    utf::test_case* tc = utf::make_test_case(
        [info, options] { demefg::verification::require_all_checks(run_study(*info, options)); },
        info->id, __FILE__, __LINE__);
    tc->p_description.value = info->summary;
    utf::framework::master_test_suite().add(tc);
    return true;
}

} // namespace

int main(int argc, char* argv[]) {
    return utf::unit_test_main(&register_the_study, argc, argv);
}
