// EFG static studies (label verification): cantilever h-convergence, patch test, penalty
// sweep, model vs discretisation error, point loads, moment-matrix conditioning. Each test
// runs one study of cases/cantilever_efg_studies and asserts every check it states; the
// acceptance bands and their justification live with the study, where the report prints them.
#define BOOST_TEST_MODULE efg_static_studies
#include <boost/test/unit_test.hpp>

#include "verification/support/study_checks.hpp"

#include "cases/cantilever_efg/studies.hpp"

using namespace demefg::cases;

using demefg::verification::require_all_checks;

// Requirement: L2 and energy-norm errors converge at orders ~2 and ~1 on the T&G beam.
BOOST_AUTO_TEST_CASE(cantilever_errors_converge_at_orders_two_and_one) {
    require_all_checks(cantilever_h_convergence_study());
}

// Requirement: a linear field is reproduced to 1e-3, and a larger penalty does not hurt.
BOOST_AUTO_TEST_CASE(linear_patch_is_reproduced_up_to_penalty_and_quadrature_error) {
    require_all_checks(efg_patch_test_study());
}

// Requirement: the penalty U-curve: weak alpha fails, the thesis's 1e5 E is near the best.
BOOST_AUTO_TEST_CASE(penalty_factor_of_the_thesis_sits_near_the_best_error) {
    require_all_checks(cantilever_penalty_study());
}

// Requirement: EFG converges to the 2D solution; the Euler-Bernoulli gap is the shear term.
BOOST_AUTO_TEST_CASE(refinement_removes_discretisation_error_but_not_model_error) {
    require_all_checks(cantilever_model_error_study());
}

// Requirement: Phi(x0)^T F sums to F and reproduces its moment, on and off the nodes.
BOOST_AUTO_TEST_CASE(point_load_vector_preserves_force_and_moment) {
    require_all_checks(efg_point_load_study());
}

// Requirement: shifted-scaled bases are offset-independent; the raw moment matrix is not.
BOOST_AUTO_TEST_CASE(shifted_scaled_basis_removes_the_offset_ill_conditioning) {
    require_all_checks(efg_conditioning_study());
}
