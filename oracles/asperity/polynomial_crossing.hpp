// The earliest sign change of a polynomial of degree at most 4 after t = 0: the event times of
// a free flight under gravity, whose gaps are polynomials in time (linear to a vertical line,
// quadratic to the substrate, quartic to a circle of reach). Used by the event-driven
// asperity oracle (oracles/asperity/event_driven.cpp) in place of an integrator for flights.
#pragma once

#include <array>
#include <optional>

namespace demefg::oracle::asperity_detail {

/// p(t) = c[0] + c[1] t + c[2] t^2 + c[3] t^3 + c[4] t^4.
using Quartic = std::array<double, 5>;

/// p(t) by Horner's rule.
double evaluate(const Quartic& p, double t);

/// The earliest t in (0, horizon] at which p changes sign in `direction`: -1 from positive to
/// non-positive, +1 from negative to non-negative, 0 either. As CVODE's root finding does, a p
/// that is exactly zero at t = 0 gives no root there (only a later crossing counts). The
/// interval is cut at the real roots of p' (GSL gsl_poly_solve_cubic and _quadratic), so p is
/// monotonic on every piece and a crossing pair between two pieces' ends cannot be missed;
/// within the piece the root is located by Brent's method to 1e-14 relative.
/// horizon > 0; throws std::invalid_argument otherwise.
std::optional<double> first_crossing(const Quartic& p, int direction, double horizon);

} // namespace demefg::oracle::asperity_detail
