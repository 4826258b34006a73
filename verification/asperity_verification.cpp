// Asperity studies (thesis §5.2-5.4.3, Fig. 5-7 to 5-10): each test runs one study — the
// kernel against the hard-disc references — and asserts every check the study states. The
// report renders the same studies.
#define BOOST_TEST_MODULE asperity_verification
#include <boost/test/unit_test.hpp>

#include "verification/support/study_checks.hpp"

#include "cases/asperity/studies.hpp"

using namespace demefg::cases;

using demefg::verification::require_all_checks;

// Requirement: the DEM's saw-tooth matches the hard disc over the first base discs and never
// rests beyond it, for v0 = 0.3, 0.5, 1.0 m/s.
BOOST_AUTO_TEST_CASE(dem_velocity_against_distance_follows_the_hard_disc) {
    require_all_checks(asperity_fig_5_7({}));
}

// Requirement: the Hertz-dashpot restitution makes the hard disc agree better with the DEM.
BOOST_AUTO_TEST_CASE(hertz_restitution_mapping_matches_the_dem_better_than_kawaguchi) {
    require_all_checks(asperity_restitution_mapping({}));
}

// Requirement: the energy ledger of the travel balances and its error falls with dt.
BOOST_AUTO_TEST_CASE(energy_ledger_of_the_travel_balances) {
    require_all_checks(asperity_energy({}));
}

// Requirement: collisions and losses per base disc behave with beta_n as the thesis says.
BOOST_AUTO_TEST_CASE(damping_ratio_changes_collisions_per_base_disc) {
    require_all_checks(asperity_damping({}));
}

// Requirement: the oracle converges in rtol and chatter threshold, the stepped algorithm in dt.
BOOST_AUTO_TEST_CASE(references_converge_at_their_stated_orders) {
    require_all_checks(asperity_reference_numerics({}));
}

// Requirement: the DEM converges to the hard disc as G^(-2/5) and at first order in dt.
BOOST_AUTO_TEST_CASE(dem_converges_to_the_hard_disc_as_the_stiffness_grows) {
    require_all_checks(asperity_overlap_convergence({}));
}

// Requirement: the thesis comparison is computed with both engines at rest on the surface.
BOOST_AUTO_TEST_CASE(thesis_comparison_is_computed) {
    require_all_checks(asperity_thesis_comparison({}));
}
