// Internal to the contact ODE oracle (contact_ode.cpp, contact_ode_smooth.cpp): the force law
// on (delta, delta_dot), the scales of one contact, the integration settings, and the
// bookkeeping of the contact's events, shared by the two variables of integration.
#pragma once

#include "oracles/contact/contact_ode.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>

namespace demefg::oracle::detail {

// Integration settings.
constexpr double min_relative_tolerance = 1e-14; // below this, round-off dominates
constexpr double max_relative_tolerance = 1e-3;
constexpr double absolute_tolerance_fraction = 1e-2; // atol = fraction * rtol * scale
constexpr double give_up_contact_times = 1e3;        // "never leaves": no end by 1e3 t_0
constexpr long max_internal_steps = 10'000'000;      // the give-up time bounds the work first
constexpr double rebound_resolution_factor = 1e2;    // |delta_dot| below 100 atol is noise
constexpr double steps_per_contact_time = 20.0;      // max step t_0/20: no root is stepped over

// Hertz law exponents: spring k_H delta^{3/2}; its slope k_H delta^{1/2} enters the
// dashpots as the tangent (3/2 k_H delta^{1/2}) or secant (k_H delta^{1/2}) stiffness.
constexpr double hertz_exponent = 1.5;
constexpr double hertz_tangent_factor = 1.5;
constexpr double hertz_secant_factor = 1.0;
constexpr double viscous_hertz_exponent = 0.25;     // 2 zeta sqrt(m k_d) ~ delta^{1/4}
constexpr double proportional_hertz_exponent = 0.5; // beta k_d ~ delta^{1/2}

/// The root functions of the time formulation, in this order; the time phase of the smooth
/// formulation adds (e), the overlap below its peak at which the rebound goes back to s.
enum RootIndex : std::size_t {
    contact_end,
    peak_overlap,
    peak_force,
    energy_exhausted,
    end_series
};
constexpr std::size_t time_root_count = 4;
constexpr std::size_t smooth_root_count = 5;

/// The force law on the state (delta [m], delta_dot [m/s]):
///   F = S(delta) + c0 delta^q delta_dot,  S = k delta (linear) or k_H delta^{3/2} (Hertz),
///   m delta_ddot = m g - F.
/// The integration stops at the first zero of delta (`full`, or no dashpot force) or of F
/// (`no_tension`), so the clip F >= 0 of `no_tension` is never active before the end and is
/// not applied here; the
/// law is continued past the end smoothly (linear: the same formula for delta < 0; Hertz:
/// delta clamped at 0, which keeps F continuous), so the step that straddles the end, from
/// which CVODE interpolates the root, sees no jump.
struct ContactLaw {
    OdeSpring spring = OdeSpring::linear;
    OdeTension tension = OdeTension::full;
    double stiffness = 0.0;               ///< k [N/m] or k_H [N/m^1.5]
    double dashpot_coefficient = 0.0;     ///< c0 [N s m^-(1+q)]
    double dashpot_exponent = 0.0;        ///< q: 0 (linear law), 1/4 or 1/2 (Hertz)
    double mass = 0.0;                    ///< m [kg]
    double gravity = 0.0;                 ///< g [m/s^2]
    double linear_rate_coefficient = 0.0; ///< k - c0^2/m in factored form [N/m] (linear)

    double effective_overlap(double overlap) const {
        return spring == OdeSpring::hertz ? std::max(overlap, 0.0) : overlap;
    }
    double spring_force(double overlap) const {
        const double d = effective_overlap(overlap);
        return spring == OdeSpring::hertz ? stiffness * std::pow(d, hertz_exponent) : stiffness * d;
    }
    /// c0 delta^q [N s/m]
    double dashpot_rate(double overlap) const {
        if (dashpot_exponent == 0.0) return dashpot_coefficient;
        return dashpot_coefficient * std::pow(effective_overlap(overlap), dashpot_exponent);
    }
    /// Total contact force, spring + dashpot, unclipped [N].
    double force(double overlap, double rate) const {
        return spring_force(overlap) + dashpot_rate(overlap) * rate;
    }
    double acceleration(double overlap, double rate) const {
        return gravity - force(overlap, rate) / mass;
    }
    /// A function with the sign of dF/dt = S'(delta) delta_dot + c0 q delta^{q-1}
    /// delta_dot^2 + c0 delta^q delta_ddot, for the peak-force root.
    /// q > 0 (Hertz dashpots): dF/dt * delta^{1-q}, which removes the delta^{q-1}
    /// (delta^{-3/4}, delta^{-1/2}) singularity at delta = 0 and is positive there, so the
    /// start and end of contact are not mistaken for a peak.
    /// q = 0: dF/dt = (S' - c0^2/m) delta_dot + c0 (g - S/m) with S' - c0^2/m precomputed
    /// in factored form for the linear law (viscous: k (1 - 2 zeta)(1 + 2 zeta)), so at zeta = 1/2,
    /// where the peak force is at touch, dF/dt(0) is exactly 0 rather than round-off that
    /// CVODE would report as a root at t = 0.
    double force_rate_sign(double overlap, double rate) const {
        const double d = effective_overlap(overlap);
        if (dashpot_exponent == 0.0) {
            return rate_coefficient(d) * rate +
                   dashpot_coefficient * (gravity - spring_force(d) / mass);
        }
        const double delta_ddot = acceleration(overlap, rate);
        // Hertz: S' delta^{1-q} = (3/2) k_H delta^{3/2 - q}
        return hertz_exponent * stiffness * std::pow(d, hertz_exponent - dashpot_exponent) * rate +
               dashpot_coefficient * dashpot_exponent * rate * rate +
               dashpot_coefficient * d * delta_ddot;
    }
    /// S'(delta) - c0^2/m for q = 0 [N/m].
    double rate_coefficient(double overlap) const {
        if (spring == OdeSpring::hertz) { // c0 > 0 only for OdeDashpot::constant
            return hertz_exponent * stiffness * std::sqrt(overlap) -
                   dashpot_coefficient * dashpot_coefficient / mass;
        }
        return linear_rate_coefficient;
    }
    /// Spring energy U(delta) = int_0^delta S [J].
    double spring_energy(double overlap) const {
        const double d = effective_overlap(overlap);
        return spring == OdeSpring::hertz
                   ? stiffness * std::pow(d, hertz_exponent + 1.0) / (hertz_exponent + 1.0)
                   : 0.5 * stiffness * d * d;
    }
    /// Energy relative to the touch point, W = m delta_dot^2/2 + U(delta) - m g delta.
    /// For `full`, dW/dt = -c delta_dot^2 <= 0 and W = m delta_dot^2/2 >= 0 at delta = 0, so
    /// once W < 0 the body can never get back to delta = 0: it rests in contact.
    double energy(double overlap, double rate) const {
        return 0.5 * mass * rate * rate + spring_energy(overlap) - mass * gravity * overlap;
    }
};

/// The law of a validated input (c0, q and the factored linear rate coefficient).
ContactLaw make_contact_law(const ContactOdeInput& input);

/// The undamped, gravity-free contact: its peak overlap [m] and duration [s] set the scales
/// of the absolute tolerances, the largest step and the give-up time.
struct ContactScales {
    double overlap;
    double duration;
};

ContactScales undamped_scales(const ContactOdeInput& input);

/// What the root returns of one contact add up to, whichever variable CVODE integrates in:
/// the peaks, the end, and the verdict that the body rests in contact.
class ContactEvents {
  public:
    /// rate_tolerance: CVODE's absolute tolerance on delta_dot [m/s], the floor below which a
    /// rebound speed is integration noise.
    ContactEvents(const ContactLaw& law, const ContactOdeInput& input, double rate_tolerance);

    /// One root return at time [s], overlap [m], rate [m/s]; `found` holds CVODE's root
    /// information in RootIndex order. Records the peaks; returns true at the end of contact;
    /// throws BodyAtRest when gravity holds the body (its energy is exhausted).
    bool record(std::span<const int> found, double time, double overlap, double rate);

    /// No end of contact within the give-up time: throws BodyAtRest.
    [[noreturn]] void give_up(double time) const;

    /// The result once the contact has ended; throws BodyAtRest when the rebound speed is
    /// below the resolution of the integration.
    ContactOdeResult result(long steps) const;

  private:
    const ContactLaw& law_;
    OdeTension tension_;
    double impact_speed_;
    double rate_tolerance_;
    ContactOdeResult result_{};
    bool peak_overlap_found_ = false;
};

/// The Hertz contact integrated in s = (delta/delta_0)^{1/4} near its ends and in t around
/// its peak (contact_ode_smooth.cpp).
ContactOdeResult integrate_in_smooth_variable(const ContactLaw& law, const ContactScales& scales,
                                              const ContactOdeInput& input);

} // namespace demefg::oracle::detail
