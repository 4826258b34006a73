// One normal contact integrated by CVODE with root functions for its events (SI units).
#include "oracles/contact/contact_ode.hpp"

#include "oracles/common/argument_checks.hpp"
#include "oracles/common/cvode_session.hpp"
#include "oracles/contact/restitution_closed_form.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace demefg::oracle {
namespace {

using detail::format_number;
using detail::require;
using detail::require_non_negative;
using detail::require_positive;

// Integration settings.
constexpr double min_relative_tolerance = 1e-14; // below this, round-off dominates
constexpr double max_relative_tolerance = 1e-3;
constexpr double absolute_tolerance_fraction = 1e-2; // atol = fraction * rtol * scale
constexpr double give_up_contact_times = 1e3;        // "never leaves": no end by 1e3 t_0
constexpr double steps_per_contact_time = 20.0;      // max step t_0/20: no root is stepped over
constexpr long max_internal_steps = 10'000'000;      // the give-up time bounds the work first
constexpr double rebound_resolution_factor = 1e2;    // |delta_dot| below 100 atol is noise

// Hertz law exponents: spring k_H delta^{3/2}; its slope k_H delta^{1/2} enters the
// dashpots as the tangent (3/2 k_H delta^{1/2}) or secant (k_H delta^{1/2}) stiffness.
constexpr double hertz_exponent = 1.5;
constexpr double hertz_tangent_factor = 1.5;
constexpr double hertz_secant_factor = 1.0;
constexpr double viscous_hertz_exponent = 0.25;     // 2 zeta sqrt(m k_d) ~ delta^{1/4}
constexpr double proportional_hertz_exponent = 0.5; // beta k_d ~ delta^{1/2}

enum RootIndex : std::size_t { contact_end, peak_overlap, peak_force, energy_exhausted, roots };

/// The force law on the state (delta [m], delta_dot [m/s]):
///   F = S(delta) + c0 delta^q delta_dot,  S = k delta (linear) or k_H delta^{3/2} (Hertz),
///   m delta_ddot = m g - F.
/// The integration stops at the first zero of delta (`full`) or of F (`no_tension`), so the
/// clip F >= 0 of `no_tension` is never active before the end and is not applied here; the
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
    /// in factored form (linear viscous: k (1 - 2 zeta)(1 + 2 zeta)), so at zeta = 1/2,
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
        if (spring == OdeSpring::hertz) {
            return hertz_exponent * stiffness * std::sqrt(overlap); // c0 = 0 here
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

int contact_rhs(double /*t*/, N_Vector y, N_Vector ydot, void* user_data) {
    const auto& law = *static_cast<const ContactLaw*>(user_data);
    const double* state = N_VGetArrayPointer(y);
    double* derivative = N_VGetArrayPointer(ydot);
    derivative[0] = state[1];
    derivative[1] = law.acceleration(state[0], state[1]);
    return 0;
}

int contact_roots(double /*t*/, N_Vector y, double* g, void* user_data) {
    const auto& law = *static_cast<const ContactLaw*>(user_data);
    const double overlap = N_VGetArrayPointer(y)[0];
    const double rate = N_VGetArrayPointer(y)[1];
    // (a) end of contact: the overlap (full) or the total force (no_tension) reaches zero
    g[contact_end] = law.tension == OdeTension::full ? overlap : law.force(overlap, rate);
    g[peak_overlap] = rate;                             // (b) delta_dot = 0
    g[peak_force] = law.force_rate_sign(overlap, rate); // (c) dF/dt = 0
    // (d) `full` only: the energy relative to the touch point is exhausted (rest)
    g[energy_exhausted] = law.tension == OdeTension::full ? law.energy(overlap, rate) : 1.0;
    return 0;
}

ContactLaw make_contact_law(const ContactOdeInput& input) {
    ContactLaw law;
    law.spring = input.spring;
    law.tension = input.tension;
    law.stiffness = input.stiffness;
    law.mass = input.mass;
    law.gravity = input.gravity;
    const bool hertz = input.spring == OdeSpring::hertz;
    const double hertz_factor = input.dashpot_stiffness == OdeDashpotStiffness::tangent
                                    ? hertz_tangent_factor
                                    : hertz_secant_factor;
    switch (input.dashpot) {
    case OdeDashpot::none:
        require(input.damping == 0.0, "damping", input.damping,
                "[0, 0] (dashpot none takes no damping)");
        law.linear_rate_coefficient = input.stiffness;
        break;
    case OdeDashpot::viscous:
        require_non_negative("damping", input.damping);
        // c = 2 zeta sqrt(m k_d): k_d = k, or (3/2 or 1) k_H delta^{1/2} (Tsuji et al. 1992
        // form alpha sqrt(m k_H) delta^{1/4}, alpha = 2 zeta sqrt(3/2) or 2 zeta)
        law.dashpot_coefficient =
            2.0 * input.damping *
            std::sqrt(input.mass * input.stiffness * (hertz ? hertz_factor : 1.0));
        law.dashpot_exponent = hertz ? viscous_hertz_exponent : 0.0;
        // k - c^2/m = k (1 - 4 zeta^2)
        law.linear_rate_coefficient =
            input.stiffness * (1.0 - 2.0 * input.damping) * (1.0 + 2.0 * input.damping);
        break;
    case OdeDashpot::stiffness_proportional: {
        require_non_negative("damping", input.damping);
        // c = beta k_d (Cundall & Strack 1979), beta [s]
        law.dashpot_coefficient = input.damping * input.stiffness * (hertz ? hertz_factor : 1.0);
        law.dashpot_exponent = hertz ? proportional_hertz_exponent : 0.0;
        // k - c^2/m = k (1 - beta omega0)(1 + beta omega0), omega0 = sqrt(k/m)
        const double beta_omega = input.damping * std::sqrt(input.stiffness / input.mass);
        law.linear_rate_coefficient = input.stiffness * (1.0 - beta_omega) * (1.0 + beta_omega);
        break;
    }
    default:
        throw std::invalid_argument("dashpot = " + std::to_string(static_cast<int>(input.dashpot)) +
                                    " is not an OdeDashpot");
    }
    return law;
}

void validate(const ContactOdeInput& input) {
    require(input.spring == OdeSpring::linear || input.spring == OdeSpring::hertz, "spring",
            static_cast<double>(input.spring), "{linear, hertz}");
    require(input.tension == OdeTension::full || input.tension == OdeTension::no_tension, "tension",
            static_cast<double>(input.tension), "{full, no_tension}");
    require(input.dashpot_stiffness == OdeDashpotStiffness::tangent ||
                input.dashpot_stiffness == OdeDashpotStiffness::secant,
            "dashpot_stiffness", static_cast<double>(input.dashpot_stiffness), "{tangent, secant}");
    require_positive("stiffness", input.stiffness);
    require_positive("mass", input.mass);
    require_positive("impact_speed", input.impact_speed);
    require_non_negative("gravity", input.gravity);
    std::string tolerance_range = "[";
    tolerance_range += format_number(min_relative_tolerance);
    tolerance_range += ", ";
    tolerance_range += format_number(max_relative_tolerance);
    tolerance_range += "]";
    require(input.relative_tolerance >= min_relative_tolerance &&
                input.relative_tolerance <= max_relative_tolerance,
            "relative_tolerance", input.relative_tolerance, tolerance_range.c_str());
}

/// The undamped, gravity-free contact: its peak overlap [m] and duration [s] set the scales
/// of the absolute tolerances, the largest step and the give-up time.
struct ContactScales {
    double overlap;
    double duration;
};

ContactScales undamped_scales(const ContactOdeInput& input) {
    if (input.spring == OdeSpring::linear) {
        const double inverse_frequency = std::sqrt(input.mass / input.stiffness); // 1/omega0
        return {input.impact_speed * inverse_frequency, std::numbers::pi * inverse_frequency};
    }
    // Hertz impact with k_H = (4/3) E* sqrt(R*): only the product E* sqrt(R*) matters, so
    // R* = 1 m and E* = (3/4) k_H (Johnson 1985 §11.4).
    constexpr double unit_radius = 1.0;
    const HertzImpact impact =
        hertz_impact(0.75 * input.stiffness, unit_radius, input.mass, input.impact_speed);
    return {impact.max_overlap, impact.contact_duration};
}

} // namespace

ContactOdeResult solve_contact_ode(const ContactOdeInput& input) {
    validate(input);
    ContactLaw law = make_contact_law(input); // read by the CVODE callbacks
    const ContactScales scales = undamped_scales(input);
    const double speed = input.impact_speed;

    const std::array<double, 2> initial_state{0.0, speed}; // touch: delta = 0, delta_dot = V
    const double atol_scale = absolute_tolerance_fraction * input.relative_tolerance;
    const std::array<double, 2> absolute_tolerance{atol_scale * scales.overlap, atol_scale * speed};
    CvodeSession session(&contact_rhs, &law, 0.0, initial_state, input.relative_tolerance,
                         absolute_tolerance);
    // All roots are wanted on decreasing crossings: (a) delta or F falls to zero; (b)
    // delta_dot falls through zero (the peak overlap); (c) dF/dt falls through zero (the
    // peak force); (d) W falls through zero. At t = 0, delta = 0 (and, for Hertz, F = 0
    // and for Hertz without dashpot dF/dt = 0) exactly; CVODE switches such roots off at t0
    // and back on once they leave zero, so no start offset is needed.
    const std::array<int, roots> directions{-1, -1, -1, -1};
    session.set_root_functions(&contact_roots, directions);
    const double give_up_time = give_up_contact_times * scales.duration;
    session.set_stop_time(give_up_time);
    session.set_max_step(scales.duration / steps_per_contact_time);
    session.set_max_num_steps(max_internal_steps);

    ContactOdeResult result{};
    result.max_normal_force = std::max(law.force(0.0, speed), 0.0); // dashpot force at touch
    bool peak_overlap_found = false;
    while (true) {
        if (!session.advance(give_up_time)) {
            throw BodyAtRest(
                "solve_contact_ode: the body comes to rest in contact (no end of contact "
                "within " +
                format_number(give_up_contact_times) +
                " undamped contact times, t = " + format_number(session.time()) + " s)");
        }
        const std::vector<int> found = session.roots_found();
        const double overlap = session.state(0);
        const double rate = session.state(1);
        if (found[peak_overlap] != 0) {
            result.max_overlap = std::max(result.max_overlap, overlap);
            peak_overlap_found = true;
        }
        if (found[peak_force] != 0) {
            result.max_normal_force = std::max(result.max_normal_force, law.force(overlap, rate));
        }
        if (found[energy_exhausted] != 0) {
            throw BodyAtRest(
                "solve_contact_ode: the body comes to rest in contact (gravity holds it: its "
                "energy relative to the touch point reached zero at t = " +
                format_number(session.time()) + " s)");
        }
        if (found[contact_end] != 0) {
            result.contact_duration = session.time();
            result.end_overlap = input.tension == OdeTension::full ? 0.0 : overlap;
            result.end_speed = std::abs(rate);
            break;
        }
    }
    // An end speed at the level of the velocity tolerance is integration noise around a
    // body creeping to rest at delta = 0 (full, overdamped): no restitution is resolved.
    const double rebound_resolution = rebound_resolution_factor * absolute_tolerance[1];
    if (result.end_speed <= rebound_resolution) {
        throw BodyAtRest("solve_contact_ode: the body comes to rest in contact (rebound speed " +
                         format_number(result.end_speed) + " m/s is below the resolution " +
                         format_number(rebound_resolution) + " m/s of the integration)");
    }
    if (!peak_overlap_found) { // the end needs delta_dot < 0, so the peak comes first
        throw std::runtime_error("solve_contact_ode: the contact ended before its peak overlap");
    }
    result.restitution_coefficient = result.end_speed / speed;
    result.steps = session.num_steps();
    return result;
}

} // namespace demefg::oracle
