// The event-driven reference for a hard disc on an asperity surface (thesis §5.2.3, with the
// corrected kinematics of oracles/asperity/model.hpp): a hybrid system of continuous pieces and
// events, its pieces in closed form. A flight is a parabola: its gaps to the substrate and to
// the circles of reach are polynomials in time and an event is the earliest crossing
// (oracles/asperity/polynomial_crossing.hpp). A slide on a base disc keeps g'^2 = a - k sin g
// (energy), so every event there is an angle given by an acos or asin, and its time a
// quadrature of 1/|g'| (SlidePath in the .cpp). Only a slide along the substrate (uniform) is
// integrated, by SUNDIALS CVODE. `relative_tolerance` sets the touch tolerance 100 rtol R
// within which a support counts as touched (and CVODE's rtol on the substrate).
//
// Modes and their equations (per unit mass, R_j = r + r_j):
//   flight            x'' = 0, y'' = -g;
//   sliding on disc j  centre X_j + R_j (cos g, sin g),  R_j g'' = -g cos g, normal force
//                     N/m = g sin g - R_j g'^2 >= 0 (frictionless, no spin);
//   substrate          sliding on y = r at constant v_x.
// Events (roots): contact with any base disc within reach or with the substrate (decreasing
// gap); lift-off N = 0 (decreasing); reversal g' = 0 (counted, the mode goes on); the centre
// passing the top of the last (or first) base disc (AsperityPastEnd: no rest on this
// surface); for flights, leaving a window of nearby discs (the candidates are rebuilt).
// At a contact every support touching within the root tolerance takes part (a valley
// touches two): collisions v <- v - (1 + e) v_n n are applied to the most approaching one
// until none approaches. Then: two or more supports with normal speed below chatter_speed
// -> rest (detected, never timed out); one -> its normal speed is set to zero (the end of a
// chattering sequence, thesis §5.2.3.2) and the disc slides on it, or flies off at once if
// N < 0 there; none -> flight.
#pragma once

#include "oracles/asperity/model.hpp"

namespace demefg::oracle {

/// Integrates from the start to rest. Throws std::invalid_argument for bad input,
/// AsperityPastEnd if the disc leaves the surface, std::runtime_error naming the CVODE call
/// that failed.
AsperityResult solve_asperity_event_driven(const AsperityInput& input);

} // namespace demefg::oracle
