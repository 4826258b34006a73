// Restitution studies (thesis §4.2.2, Fig. 4-5): each test runs one study — the kernel
// against the independent oracles — and asserts every check the study states. The report
// renders the same studies, so a number in the report is a number asserted here.
#define BOOST_TEST_MODULE restitution_verification
#include <boost/test/unit_test.hpp>

#include "verification/support/study_checks.hpp"

#include "cases/restitution/studies.hpp"

using namespace demefg::cases;

using demefg::verification::require_all_checks;

// Requirement: the kernel's e(zeta) matches the one-contact ODE for all four normal laws and
// the thesis materials within the dt error bound; dependence on materials as the oracle says.
BOOST_AUTO_TEST_CASE(kernel_restitution_matches_the_contact_ode_for_every_law) {
    require_all_checks(restitution_e_of_zeta({}));
}

// Requirement: e converges at first order (damped) and second order (elastic) in dt.
BOOST_AUTO_TEST_CASE(restitution_converges_at_the_order_of_the_lagged_dashpot_scheme) {
    require_all_checks(restitution_dt_convergence({}));
}

// Requirement: the energy ledger balances to second order in dt.
BOOST_AUTO_TEST_CASE(energy_ledger_balances_to_second_order) {
    require_all_checks(restitution_energy_balance({}));
}

// Requirement: instability appears exactly at the central-difference limit and the kernel
// refuses or detects every unstable run.
BOOST_AUTO_TEST_CASE(single_contact_goes_unstable_at_the_central_difference_limit) {
    require_all_checks(restitution_stability({}));
}

// Requirement: contact duration, peak overlap and peak force match the ODE within their dt
// bounds; the elastic Hertz impact matches Hertz theory.
BOOST_AUTO_TEST_CASE(contact_duration_and_peaks_match_the_ode_and_hertz_theory) {
    require_all_checks(restitution_impact_quantities({}));
}

// Requirement: the thesis's calibration is reproduced and its height/velocity confusion shown.
BOOST_AUTO_TEST_CASE(thesis_calibration_is_reproduced_and_its_reading_corrected) {
    require_all_checks(restitution_calibration({}));
}
