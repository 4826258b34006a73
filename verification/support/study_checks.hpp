// The one way a test asserts a study: every check the study states must pass, each reported
// with its requirement and measured detail. Include after <boost/test/unit_test.hpp>.
#pragma once

#include "cases/framework/study.hpp"

namespace demefg::verification {

inline void require_all_checks(const cases::Study& study) {
    BOOST_TEST_MESSAGE(study.id << ": " << study.title);
    BOOST_REQUIRE(!study.checks.empty());
    for (const auto& c : study.checks) {
        BOOST_TEST_CONTEXT(study.id << ": " << c.requirement << ": " << c.detail) {
            BOOST_TEST(c.passed);
        }
    }
}

} // namespace demefg::verification
