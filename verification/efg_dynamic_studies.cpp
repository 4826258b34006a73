// EFG dynamic studies (label verification): natural frequencies against beam theory and
// Newmark free vibration against the amplification-matrix oracle. Each test runs one study
// of cases/cantilever_efg_studies and asserts every check it states; the acceptance bands and their
// justification live with the study, where the report prints them.
#define BOOST_TEST_MODULE efg_dynamic_studies
#include <boost/test/unit_test.hpp>

#include "verification/support/study_checks.hpp"

#include "cases/cantilever_efg/studies.hpp"

using namespace demefg::cases;

using demefg::verification::require_all_checks;

// Requirement: the first three bending frequencies converge and lie near Timoshenko theory.
BOOST_AUTO_TEST_CASE(bending_frequencies_converge_towards_timoshenko_beam_theory) {
    require_all_checks(cantilever_modal_study());
}

// Requirement: Newmark matches its amplification matrix; orders 2 and 1; energy conserved.
BOOST_AUTO_TEST_CASE(newmark_response_follows_the_amplification_matrix) {
    require_all_checks(cantilever_newmark_study());
}
