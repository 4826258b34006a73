// One normal contact integrated by CVODE with root functions for its events (SI units).
#include "oracles/contact/contact_ode.hpp"

#include "oracles/common/argument_checks.hpp"
#include "oracles/common/cvode_session.hpp"
#include "oracles/contact/contact_ode_law.hpp"
#include "oracles/contact/restitution_closed_form.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <span>
#include <stdexcept>
#include <string>

namespace demefg::oracle {
namespace detail {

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
    case OdeDashpot::constant: {
        require_non_negative("damping", input.damping);
        law.dashpot_coefficient = input.damping; // c [N s/m] at every overlap
        law.dashpot_exponent = 0.0;
        // k - c^2/m = k (1 - c/sqrt(m k))(1 + c/sqrt(m k)) (used by the linear law)
        const double ratio = input.damping / std::sqrt(input.mass * input.stiffness);
        law.linear_rate_coefficient = input.stiffness * (1.0 - ratio) * (1.0 + ratio);
        break;
    }
    default:
        throw std::invalid_argument("dashpot = " + std::to_string(static_cast<int>(input.dashpot)) +
                                    " is not an OdeDashpot");
    }
    return law;
}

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

ContactEvents::ContactEvents(const ContactLaw& law, const ContactOdeInput& input,
                             double rate_tolerance)
    : law_(law), tension_(input.tension), impact_speed_(input.impact_speed),
      rate_tolerance_(rate_tolerance) {
    result_.max_normal_force = std::max(law.force(0.0, impact_speed_), 0.0); // dashpot at touch
}

bool ContactEvents::record(std::span<const int> found, double time, double overlap, double rate) {
    if (found[peak_overlap] != 0) {
        result_.max_overlap = std::max(result_.max_overlap, overlap);
        peak_overlap_found_ = true;
    }
    if (found[peak_force] != 0) {
        result_.max_normal_force = std::max(result_.max_normal_force, law_.force(overlap, rate));
    }
    if (found[energy_exhausted] != 0) {
        throw BodyAtRest(
            "solve_contact_ode: the body comes to rest in contact (gravity holds it: its "
            "energy relative to the touch point reached zero at t = " +
            format_number(time) + " s)");
    }
    if (found[contact_end] != 0) {
        result_.contact_duration = time;
        result_.end_overlap = tension_ == OdeTension::full ? 0.0 : overlap;
        result_.end_speed = std::abs(rate);
        return true;
    }
    return false;
}

void ContactEvents::give_up(double time) const {
    throw BodyAtRest("solve_contact_ode: the body comes to rest in contact (no end of contact "
                     "within " +
                     format_number(give_up_contact_times) +
                     " undamped contact times, t = " + format_number(time) + " s)");
}

ContactOdeResult ContactEvents::result(long steps) const {
    // An end speed at the level of the velocity tolerance is integration noise around a
    // body creeping to rest at delta = 0 (full, overdamped): no restitution is resolved.
    const double rebound_resolution = rebound_resolution_factor * rate_tolerance_;
    if (result_.end_speed <= rebound_resolution) {
        throw BodyAtRest("solve_contact_ode: the body comes to rest in contact (rebound speed " +
                         format_number(result_.end_speed) + " m/s is below the resolution " +
                         format_number(rebound_resolution) + " m/s of the integration)");
    }
    if (!peak_overlap_found_) { // the end needs delta_dot < 0, so the peak comes first
        throw std::runtime_error("solve_contact_ode: the contact ended before its peak overlap");
    }
    ContactOdeResult result = result_;
    result.restitution_coefficient = result.end_speed / impact_speed_;
    result.steps = steps;
    return result;
}

} // namespace detail

namespace {

using namespace detail; // the law, its constants and events, the argument checks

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
    // (a) end of contact: the overlap (full) or the total force (no_tension) reaches zero;
    // without a dashpot force F = S(delta) vanishes only at delta = 0 (and, Hertz, stays 0
    // past it, where the clamp leaves no sign change to locate), so there the overlap ends it
    g[contact_end] = law.tension == OdeTension::full || law.dashpot_coefficient == 0.0
                         ? overlap
                         : law.force(overlap, rate);
    g[peak_overlap] = rate;                             // (b) delta_dot = 0
    g[peak_force] = law.force_rate_sign(overlap, rate); // (c) dF/dt = 0
    // (d) `full` only: the energy relative to the touch point is exhausted (rest)
    g[energy_exhausted] = law.tension == OdeTension::full ? law.energy(overlap, rate) : 1.0;
    return 0;
}

void validate(const ContactOdeInput& input) {
    require(input.spring == OdeSpring::linear || input.spring == OdeSpring::hertz, "spring",
            static_cast<double>(input.spring), "{linear, hertz}");
    require(input.tension == OdeTension::full || input.tension == OdeTension::no_tension, "tension",
            static_cast<double>(input.tension), "{full, no_tension}");
    require(input.dashpot_stiffness == OdeDashpotStiffness::tangent ||
                input.dashpot_stiffness == OdeDashpotStiffness::secant,
            "dashpot_stiffness", static_cast<double>(input.dashpot_stiffness), "{tangent, secant}");
    require(input.end_variable == OdeEndVariable::time ||
                input.end_variable == OdeEndVariable::smooth,
            "end_variable", static_cast<double>(input.end_variable), "{time, smooth}");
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

/// The contact integrated in t (the linear law; the Hertz law with OdeEndVariable::time).
ContactOdeResult integrate_in_time(ContactLaw law, const ContactScales& scales,
                                   const ContactOdeInput& input) {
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
    const std::array<int, time_root_count> directions{-1, -1, -1, -1};
    session.set_root_functions(&contact_roots, directions);
    const double give_up_time = give_up_contact_times * scales.duration;
    session.set_stop_time(give_up_time);
    session.set_max_step(scales.duration / steps_per_contact_time);
    session.set_max_num_steps(max_internal_steps);

    ContactEvents events(law, input, absolute_tolerance[1]);
    while (true) {
        if (!session.advance(give_up_time)) events.give_up(session.time());
        if (events.record(session.roots_found(), session.time(), session.state(0),
                          session.state(1))) {
            return events.result(session.num_steps());
        }
    }
}

} // namespace

ContactOdeResult solve_contact_ode(const ContactOdeInput& input) {
    validate(input);
    const ContactLaw law = make_contact_law(input);
    const ContactScales scales = undamped_scales(input);
    if (input.spring == OdeSpring::hertz && input.end_variable == OdeEndVariable::smooth &&
        input.dashpot != OdeDashpot::constant) {
        return detail::integrate_in_smooth_variable(law, scales, input);
    }
    return integrate_in_time(law, scales, input);
}

} // namespace demefg::oracle
