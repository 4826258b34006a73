// The thesis's own fixed-step algorithm for the hard disc on an asperity surface (§5.2.3,
// eq. 5.4-5.38, flow chart Fig. 5-6), with its misprints corrected, kept as a second
// reference that converges to the event-driven solution as dt -> 0.
//
// Each step of length dt: a trial free flight (eq. 5.7-5.10, exact parabola). If it ends
// clear of every base disc and the substrate, it is taken (a disc that was sliding lifts off).
// If it ends inside a support the disc is not sliding on, the chord from the start to the
// trial point is intersected with that support (eq. 5.11-5.13, nearest root), the contact
// time is dt0 = |x0 - x^t|/|v_x| (5.14, here the chord parameter, which is the same when
// v_x != 0 and stays defined when v_x = 0), v_y at contact from energy (5.16), the collision
// map v_n -> -e v_n with the tangential kept (5.17-5.24), and a flight for the rest of the
// step (5.25-5.28). If that flight ends inside the support again, the remaining bounces are
// "micro bounces": the normal velocity is dissipated and the disc slides (thesis §5.2.3.2).
// Sliding on disc j (5.29-5.38): angular speed w = v_s/R_j, angular acceleration g cos(g)/R_j
// frozen over the step, rotation theta = w dt + dw dt^2/2, the speed from energy (5.35).
//
// Corrections (see also oracles/asperity/model.hpp): gravity is -g in y throughout (5.8 and 5.26
// add +g, 5.35 subtracts it); v_n, v_s as in oracles/asperity/model.hpp (5.18-5.19, 5.23-5.24 mix
// sin and cos); Kawaguchi's e carries a minus sign in the exponent (5.21-5.22); 5.28 moves y
// with the contact velocity only (first order) where 5.10 averages — the exact parabola is
// used; 5.35 takes the energy change from y^t instead of y^{t+dt0}; 5.37-5.38 give the
// sliding velocity along the radius (v_s cos g, v_s sin g) instead of the tangent
// w R (sin g, -cos g); the base-disc switch "x > x_j + r_j" becomes the nearest base discs
// by reach in both directions (the disc also rolls back). The thesis ends when v_x = 0,
// which happens at every reversal on an up-slope; here the disc rests when its mechanical
// energy above the valley floor falls below m v^2 / 2 with v = max(chatter_speed, g dt)
// (a step cannot resolve rocking slower than g dt).
#pragma once

#include "oracles/asperity/model.hpp"

namespace demefg::oracle {

/// Steps with dt [s] > 0 until rest. Throws std::invalid_argument for bad input and
/// AsperityPastEnd if the disc leaves the surface.
AsperityResult solve_asperity_stepped(const AsperityInput& input, double dt);

} // namespace demefg::oracle
