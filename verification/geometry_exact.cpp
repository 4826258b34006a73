// Contact detection against CGAL's exact geometry (issue 4): each test runs one study and
// asserts every check it states; the report renders the same studies.
#define BOOST_TEST_MODULE geometry_exact
#include <boost/test/unit_test.hpp>

#include "verification/support/study_checks.hpp"

#include "cases/kernel/geometry/studies.hpp"

using namespace demefg::cases;

using demefg::verification::require_all_checks;

// Requirement: no exactly touching pair is missed at any N in 2D and 3D, no fixed-fixed pair
// is listed, decisions match the exact ones outside the round-off band, errors within 8u.
BOOST_AUTO_TEST_CASE(detection_agrees_with_exact_predicates_on_random_scenes) {
    require_all_checks(geometry_detection_exact({}));
}

// Requirement: every degenerate narrow-phase case is right against exact geometry.
BOOST_AUTO_TEST_CASE(narrow_phase_is_right_in_degenerate_cases) {
    require_all_checks(geometry_narrow_phase({}));
}

// Requirement: the grid's work per particle is bounded and the fixed-fixed skip saves the
// base discs' tests (deterministic counts; the quick sweep).
BOOST_AUTO_TEST_CASE(detection_work_is_linear_and_fixed_pairs_are_skipped) {
    StudyOptions quick;
    quick.quick = true;
    require_all_checks(geometry_detection_cost(quick));
}
