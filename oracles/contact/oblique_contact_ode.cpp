// One oblique frictional contact integrated by CVODE, one run per stick or slip phase, with
// root functions for the end of contact and the switch out of the current regime (SI units).
#include "oracles/contact/oblique_contact_ode.hpp"

#include "oracles/common/argument_checks.hpp"
#include "oracles/common/cvode_session.hpp"
#include "oracles/contact/contact_ode_law.hpp"
#include "oracles/granular/inertia_factor.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace demefg::oracle {

double mindlin_stiffness_coefficient(double effective_shear_modulus, double effective_radius) {
    detail::require_positive("effective_shear_modulus", effective_shear_modulus);
    detail::require_positive("effective_radius", effective_radius);
    return 8.0 * effective_shear_modulus * std::sqrt(effective_radius); // Mindlin 1949
}

namespace {

using namespace detail; // the normal law, its scales and settings, the argument checks

// The initial regime is decided by the stick trial at eps = probe * t_0 (header comment).
constexpr double initial_regime_probe = 1e-9;
// A contact that switches this often is chattering at the resolution of the root finder.
constexpr std::size_t max_regime_switches = 10'000;

/// State: the normal motion, the tangential spring force, the body's tangential motion, and
/// four quadratures for the energy and impulse bookkeeping.
enum StateIndex : std::size_t {
    overlap,            ///< delta [m]
    overlap_rate,       ///< delta_dot [m/s]
    spring_force,       ///< S [N] (stick; held constant and unused in slip, where S is the cap)
    centre_velocity,    ///< v_t [m/s]
    spin_rate,          ///< omega [rad/s]
    normal_dissipation, ///< D_n [J]
    normal_impulse,     ///< int N dt [N s]
    slip_work,          ///< W_slip [J]
    stiffness_work,     ///< W_k [J]
    dashpot_free_size,  ///< the state without a tangential dashpot ends here
    tangential_dashpot = dashpot_free_size, ///< D_t [J]
    slip_dashpot,                           ///< D_t,slip [J]
    state_size
};

enum ObliqueRoot : std::size_t {
    contact_end_root,   ///< delta falls through 0
    regime_switch_root, ///< g_stick or g_slip falls through 0
    cap_vanishes_root,  ///< F_n falls through 0: the cap mu N vanishes (acted on in slip)
    oblique_root_count
};

/// The tangential spring k_t(delta) and the energy it stores.
struct TangentialLaw {
    TangentialSpring spring = TangentialSpring::linear_history;
    double stiffness = 0.0; ///< k_t [N/m] or k_M [N/m^1.5]

    bool is_mindlin() const { return spring == TangentialSpring::mindlin; }
    /// k_t [N/m]; mindlin k_M sqrt(delta), 0 for delta <= 0 (continued past the end).
    double tangent_stiffness(double delta) const {
        return is_mindlin() ? stiffness * std::sqrt(std::max(delta, 0.0)) : stiffness;
    }
    /// d(1/k_t)/dt [m/(N s)]: 0 for linear_history; -delta_dot / (2 k_M delta^{3/2}) for mindlin.
    double inverse_stiffness_rate(double delta, double delta_dot) const {
        if (!is_mindlin() || delta <= 0.0) return 0.0;
        return -0.5 * delta_dot / (stiffness * delta * std::sqrt(delta));
    }
    /// E_t = S^2 / (2 k_t) [J]; 0 where S = 0 or k_t = 0 (|S| <= mu N -> 0 faster than k_t).
    double energy(double force, double delta) const {
        const double k = tangent_stiffness(delta);
        return force == 0.0 || k <= 0.0 ? 0.0 : 0.5 * force * force / k;
    }
    /// int_0^eps k_t(V tau) dtau [N s/m]: the stick trial |S(eps)| per unit slip.
    double trial_integral(double speed, double eps) const {
        return is_mindlin() ? stiffness * std::sqrt(speed) * (2.0 / 3.0) * eps * std::sqrt(eps)
                            : stiffness * eps;
    }
};

/// The oblique contact in one regime: the right-hand side and the switch function read this.
struct ObliqueModel {
    ContactLaw normal;
    TangentialLaw tangential;
    double friction = 0.0;
    double radius = 0.0;
    double inertia_factor = 0.0;
    LeverArm lever_arm = LeverArm::fixed;
    double dashpot_ratio = 0.0; ///< xgammat
    ContactRegime regime = ContactRegime::stick;
    double slip_direction = 1.0; ///< s = +-1 in slip

    /// A tangential dashpot acts (xgammat > 0 on a normal dashpot); without one the state and
    /// every formula are those of the dashpot-free law.
    bool has_dashpot() const { return dashpot_ratio > 0.0 && normal.dashpot_coefficient > 0.0; }
    std::size_t state_length() const { return has_dashpot() ? state_size : dashpot_free_size; }
    /// eta_t = xgammat c(delta) [N s/m].
    double dashpot(double delta) const { return dashpot_ratio * normal.dashpot_rate(delta); }

    double mass() const { return normal.mass; }
    double inertia() const { return inertia_factor * normal.mass * radius * radius; }
    /// N = max(F_n, 0) [N]: the force that carries friction.
    double compressive_force(double delta, double rate) const {
        return std::max(normal.force(delta, rate), 0.0);
    }
    /// The distance from the centre to where F_t acts [m] (LeverArm).
    double arm(double delta) const {
        return lever_arm == LeverArm::mid_overlap ? radius - 0.5 * delta : radius;
    }
    /// u = v_t - arm omega [m/s].
    double slip(const double* y) const {
        return y[centre_velocity] - arm(y[overlap]) * y[spin_rate];
    }
    /// The spring force S: the state in stick; in slip the cap -mu N s, plus eta_t u with the
    /// dashpot [N].
    double spring(const double* y) const {
        if (regime == ContactRegime::stick) return y[spring_force];
        const double cap =
            -friction * compressive_force(y[overlap], y[overlap_rate]) * slip_direction;
        return has_dashpot() ? cap + dashpot(y[overlap]) * slip(y) : cap;
    }
    /// The tangential force F_t: S - eta_t u in stick, the cap -mu N s in slip [N].
    double force(const double* y) const {
        if (regime == ContactRegime::stick)
            return has_dashpot() ? y[spring_force] - dashpot(y[overlap]) * slip(y)
                                 : y[spring_force];
        return -friction * compressive_force(y[overlap], y[overlap_rate]) * slip_direction;
    }
    /// du/dt [m/s^2] under the force F_t.
    double slip_acceleration(const double* y, double tangential_force) const {
        const double a = arm(y[overlap]);
        const double rate = tangential_force * (1.0 / mass() + a * a / inertia());
        return lever_arm == LeverArm::mid_overlap ? rate + 0.5 * y[overlap_rate] * y[spin_rate]
                                                  : rate;
    }
    /// The switch function of the current regime (header comment): g_stick = mu N - |S|;
    /// g_slip = w (s k_t u - mu dN/dt) with w = delta^{1-q} for q > 0 dashpots, 1 otherwise.
    double switch_function(const double* y) const {
        const double delta = y[overlap];
        const double rate = y[overlap_rate];
        if (regime == ContactRegime::stick) {
            return friction * compressive_force(delta, rate) - std::abs(force(y));
        }
        // force_rate_sign is dF/dt (q = 0) or dF/dt delta^{1-q} (q > 0); dN/dt = 0 for F <= 0
        const double cap_rate =
            normal.force(delta, rate) > 0.0 ? friction * normal.force_rate_sign(delta, rate) : 0.0;
        const double weight = normal.dashpot_exponent > 0.0
                                  ? std::pow(std::max(delta, 0.0), 1.0 - normal.dashpot_exponent)
                                  : 1.0;
        const double u = slip(y);
        if (!has_dashpot())
            return weight * slip_direction * tangential.tangent_stiffness(delta) * u - cap_rate;
        if (normal.force(delta, rate) <= 0.0) return 1.0; // no force sticks on a zero cap
        // d(eta_t u)/dt = eta_t' delta_dot u + eta_t du/dt; eta_t = xgammat c0 delta^q, so
        // weight eta_t' delta_dot = xgammat c0 q delta_dot (0 for q = 0)
        const double weighted_dashpot_rate =
            dashpot_ratio * normal.dashpot_coefficient * normal.dashpot_exponent * rate;
        const double trial_rate = weight * (tangential.tangent_stiffness(delta) * u +
                                            dashpot(delta) * slip_acceleration(y, force(y))) +
                                  weighted_dashpot_rate * u;
        return slip_direction * trial_rate - cap_rate;
    }
};

int oblique_rhs(double /*t*/, N_Vector y_vector, N_Vector ydot_vector, void* user_data) {
    const auto& model = *static_cast<const ObliqueModel*>(user_data);
    const double* y = N_VGetArrayPointer(y_vector);
    double* ydot = N_VGetArrayPointer(ydot_vector);
    const double delta = y[overlap];
    const double rate = y[overlap_rate];
    const double u = model.slip(y);
    const double tangential_force = model.force(y);
    const double spring = model.spring(y);
    const bool stick = model.regime == ContactRegime::stick;
    ydot[overlap] = rate;
    ydot[overlap_rate] = model.normal.acceleration(delta, rate);
    ydot[spring_force] = stick ? -model.tangential.tangent_stiffness(delta) * u : 0.0;
    ydot[centre_velocity] = tangential_force / model.mass();
    ydot[spin_rate] = -model.arm(delta) * tangential_force / model.inertia();
    ydot[normal_dissipation] = model.normal.dashpot_rate(delta) * rate * rate;
    ydot[normal_impulse] = model.compressive_force(delta, rate);
    // friction work on the body, -F_t u = mu N s u (slip); the stiffness change of the
    // incremental spring, -(S^2/2) d(1/k_t)/dt (stick; in slip it is part of the cap's C)
    ydot[slip_work] = stick ? 0.0 : -tangential_force * u;
    ydot[stiffness_work] =
        stick ? -0.5 * spring * spring * model.tangential.inverse_stiffness_rate(delta, rate) : 0.0;
    if (model.has_dashpot()) { // the tangential dashpot's eta_t u^2, in all and in slip
        const double power = model.dashpot(delta) * u * u;
        ydot[tangential_dashpot] = power;
        ydot[slip_dashpot] = stick ? 0.0 : power;
    }
    return 0;
}

int oblique_roots(double /*t*/, N_Vector y_vector, double* g, void* user_data) {
    const auto& model = *static_cast<const ObliqueModel*>(user_data);
    const double* y = N_VGetArrayPointer(y_vector);
    g[contact_end_root] = y[overlap];
    g[regime_switch_root] = model.switch_function(y);
    g[cap_vanishes_root] = model.normal.force(y[overlap], y[overlap_rate]);
    return 0;
}

std::string tolerance_range() {
    std::string range = "["; // appended piecewise: GCC 12's -Wrestrict misfires on "[" + s
    range += format_number(min_relative_tolerance);
    range += ", ";
    range += format_number(max_relative_tolerance);
    range += "]";
    return range;
}

void validate_normal(const ContactOdeInput& normal) {
    require(normal.spring == OdeSpring::linear || normal.spring == OdeSpring::hertz,
            "normal.spring", static_cast<double>(normal.spring), "{linear, hertz}");
    require(normal.dashpot == OdeDashpot::none || normal.dashpot == OdeDashpot::viscous ||
                normal.dashpot == OdeDashpot::stiffness_proportional,
            "normal.dashpot", static_cast<double>(normal.dashpot),
            "{none, viscous, stiffness_proportional}");
    if (normal.dashpot == OdeDashpot::none) {
        require(normal.damping == 0.0, "normal.damping", normal.damping,
                "[0, 0] (dashpot none takes no damping)");
    } else {
        require_non_negative("normal.damping", normal.damping);
    }
    require(normal.dashpot_stiffness == OdeDashpotStiffness::tangent ||
                normal.dashpot_stiffness == OdeDashpotStiffness::secant,
            "normal.dashpot_stiffness", static_cast<double>(normal.dashpot_stiffness),
            "{tangent, secant}");
    require(normal.tension == OdeTension::full, "normal.tension",
            static_cast<double>(normal.tension), "{full} (the oblique contact ends at delta = 0)");
    require_positive("normal.stiffness", normal.stiffness);
    require_positive("normal.mass", normal.mass);
    require_positive("normal.impact_speed", normal.impact_speed);
    require_non_negative("normal.gravity", normal.gravity);
    require(normal.relative_tolerance >= min_relative_tolerance &&
                normal.relative_tolerance <= max_relative_tolerance,
            "normal.relative_tolerance", normal.relative_tolerance, tolerance_range().c_str());
}

void validate(const ObliqueContactInput& input) {
    validate_normal(input.normal);
    require(input.tangential == TangentialSpring::linear_history ||
                input.tangential == TangentialSpring::mindlin,
            "tangential", static_cast<double>(input.tangential), "{linear_history, mindlin}");
    require(input.tangential != TangentialSpring::mindlin ||
                input.normal.spring == OdeSpring::hertz,
            "tangential", static_cast<double>(input.tangential),
            "{linear_history} for a linear normal spring (mindlin needs hertz)");
    require_positive("tangential_stiffness", input.tangential_stiffness);
    require_non_negative("friction", input.friction);
    require_positive("radius", input.radius);
    require_inertia_factor("inertia_factor", input.inertia_factor);
    require(std::isfinite(input.tangential_velocity), "tangential_velocity",
            input.tangential_velocity, "(-inf, inf)");
    require(std::isfinite(input.spin), "spin", input.spin, "(-inf, inf)");
    require(input.lever_arm == LeverArm::fixed || input.lever_arm == LeverArm::mid_overlap,
            "lever_arm", static_cast<double>(input.lever_arm), "{fixed, mid_overlap}");
    require_non_negative("tangential_damping", input.tangential_damping);
}

ObliqueModel make_model(const ObliqueContactInput& input) {
    ObliqueModel model;
    model.normal = make_contact_law(input.normal);
    model.tangential = {input.tangential, input.tangential_stiffness};
    model.friction = input.friction;
    model.radius = input.radius;
    model.inertia_factor = input.inertia_factor;
    model.lever_arm = input.lever_arm;
    model.dashpot_ratio = input.tangential_damping;
    return model;
}

double sign_of(double value) {
    return value < 0.0 ? -1.0 : 1.0;
}

/// Sets model.regime (and s) at touch, S = 0: slip if the stick trial outruns the cap.
void set_initial_regime(ObliqueModel& model, double incident_slip, double speed,
                        double contact_time) {
    model.slip_direction = sign_of(incident_slip);
    if (incident_slip == 0.0) {
        model.regime = ContactRegime::stick;
        return;
    }
    const double eps = initial_regime_probe * contact_time;
    double trial = std::abs(incident_slip) * model.tangential.trial_integral(speed, eps);
    if (model.has_dashpot()) trial += model.dashpot(speed * eps) * std::abs(incident_slip);
    const double cap = model.friction * model.compressive_force(speed * eps, speed);
    model.regime = trial >= cap ? ContactRegime::slip : ContactRegime::stick;
}

using State = std::array<double, state_size>;

/// atol = fraction rtol x the scale of each component: the undamped peak overlap, the largest
/// speed, its force m speed / t_0, its spin speed / R, its energy and its impulse.
State absolute_tolerances(const ObliqueContactInput& input, const ContactScales& scales) {
    const double speed =
        std::max({input.normal.impact_speed, std::abs(input.tangential_velocity),
                  std::abs(input.radius * input.spin),
                  std::abs(input.tangential_velocity - input.radius * input.spin)});
    const double mass = input.normal.mass;
    const double a = absolute_tolerance_fraction * input.normal.relative_tolerance;
    const double energy = mass * speed * speed;
    State atol{};
    atol[overlap] = a * scales.overlap;
    atol[overlap_rate] = a * input.normal.impact_speed;
    atol[spring_force] = a * mass * speed / scales.duration;
    atol[centre_velocity] = a * speed;
    atol[spin_rate] = a * speed / input.radius;
    atol[normal_dissipation] = a * energy;
    atol[normal_impulse] = a * mass * speed;
    atol[slip_work] = a * energy;
    atol[stiffness_work] = a * energy;
    atol[tangential_dashpot] = a * energy;
    atol[slip_dashpot] = a * energy;
    return atol;
}

/// What ended one CVODE run.
enum class PhaseEnd { contact_end, regime_switch, cap_vanishes };

/// One CVODE run in the current regime from (t, y) to its first root that asks for an action:
/// the end of contact, a regime switch, or (in slip) the cap vanishing. Updates t, y, steps.
PhaseEnd integrate_phase(ObliqueModel& model, double& time, State& y, long& steps,
                         const ObliqueContactInput& input, const State& atol,
                         const ContactScales& scales) {
    // without a tangential dashpot its two quadratures are left out: the dashpot-free law is
    // integrated exactly as it was before the dashpot existed
    const std::size_t length = model.state_length();
    CvodeSession session(&oblique_rhs, &model, time, std::span<const double>(y.data(), length),
                         input.normal.relative_tolerance,
                         std::span<const double>(atol.data(), length));
    // all roots on decreasing crossings: delta falls to 0; the regime's g falls through 0;
    // F_n falls through 0 (a tensile dashpot force near the end of contact)
    const std::array<int, oblique_root_count> directions{-1, -1, -1};
    session.set_root_functions(&oblique_roots, directions);
    const double give_up_time = give_up_contact_times * scales.duration;
    session.set_stop_time(give_up_time);
    session.set_max_step(scales.duration / steps_per_contact_time);
    session.set_max_num_steps(max_internal_steps);
    while (true) {
        if (!session.advance(give_up_time)) {
            throw BodyAtRest("solve_oblique_contact_ode: the body comes to rest in contact (no "
                             "end of contact within " +
                             format_number(give_up_contact_times) +
                             " undamped contact times, t = " + format_number(session.time()) +
                             " s)");
        }
        const std::vector<int> found = session.roots_found();
        const bool cap_vanishes =
            found[cap_vanishes_root] != 0 && model.regime == ContactRegime::slip;
        if (found[contact_end_root] == 0 && found[regime_switch_root] == 0 && !cap_vanishes) {
            continue; // in stick, g_stick = -|S| already reports the vanishing cap
        }
        time = session.time();
        for (std::size_t i = 0; i < length; ++i)
            y[i] = session.state(i);
        steps += session.num_steps();
        // the cap vanishing comes first: g_slip jumps where dN/dt drops to 0 with N, so a
        // regime root found with it is that jump, not a return to stick
        if (found[contact_end_root] != 0) return PhaseEnd::contact_end;
        return cap_vanishes ? PhaseEnd::cap_vanishes : PhaseEnd::regime_switch;
    }
}

/// The tangential strain energy at y in the current regime [J].
double tangential_energy(const ObliqueModel& model, const State& y) {
    return model.tangential.energy(model.spring(y.data()), y[overlap]);
}

/// At a switch: the regime changes and the spring is put on the cap (slip) or taken off it at
/// its cap value (stick); the cap-held energy change C is accumulated over the slip phase.
/// Slip is entered in the direction the force resists, s = -sign(F_t); with no cap (N = 0,
/// F_t = 0) in the direction of the slip itself, s = sign(u), so that g_slip = k_t |u| >= 0.
void switch_regime(ObliqueModel& model, State& y, double& cap_energy_change) {
    if (model.regime == ContactRegime::stick) {
        const bool capped = model.compressive_force(y[overlap], y[overlap_rate]) > 0.0;
        model.slip_direction =
            capped ? -sign_of(model.force(y.data())) : sign_of(model.slip(y.data()));
        model.regime = ContactRegime::slip;
        cap_energy_change -= tangential_energy(model, y);
    } else {
        cap_energy_change += tangential_energy(model, y);
        y[spring_force] = model.spring(y.data());
        model.regime = ContactRegime::stick;
    }
}

ObliqueContactResult collect_result(const ObliqueModel& model, const State& y,
                                    const ObliqueContactInput& input, double cap_energy_change) {
    ObliqueContactResult r;
    const double speed = input.normal.impact_speed;
    const double mass = model.mass();
    r.restitution_coefficient = std::abs(y[overlap_rate]) / speed;
    r.tangential_velocity = y[centre_velocity];
    r.spin = y[spin_rate];
    r.incident_slip = input.tangential_velocity - input.radius * input.spin;
    r.rebound_slip = model.slip(y.data());
    if (r.incident_slip != 0.0)
        r.contact_tangential_restitution = -r.rebound_slip / r.incident_slip;
    if (input.tangential_velocity != 0.0) {
        r.centre_tangential_restitution = r.tangential_velocity / input.tangential_velocity;
    }
    r.rebound_angle = std::atan2(r.tangential_velocity, -y[overlap_rate]);
    r.normal_impulse = y[normal_impulse];
    r.tangential_impulse = mass * (r.tangential_velocity - input.tangential_velocity);

    EnergyBudget& e = r.energy;
    const double inertia = model.inertia();
    e.initial_kinetic =
        0.5 * mass * (speed * speed + input.tangential_velocity * input.tangential_velocity) +
        0.5 * inertia * input.spin * input.spin;
    e.final_kinetic =
        0.5 * mass * (y[overlap_rate] * y[overlap_rate] + y[centre_velocity] * y[centre_velocity]) +
        0.5 * inertia * y[spin_rate] * y[spin_rate];
    e.tangential_strain = tangential_energy(model, y);
    e.normal_dissipation = y[normal_dissipation];
    e.tangential_dashpot_dissipation = y[tangential_dashpot];
    e.slip_work = y[slip_work];
    e.slip_dissipation = y[slip_work] - cap_energy_change - y[slip_dashpot];
    e.stiffness_change_work = y[stiffness_work];
    // the normal spring and gravity terms, U_n(delta) - m g delta, at the end overlap (~0)
    const double normal_potential = model.normal.energy(y[overlap], 0.0);
    e.imbalance = e.initial_kinetic -
                  (e.final_kinetic + normal_potential + e.tangential_strain + e.normal_dissipation +
                   e.tangential_dashpot_dissipation + e.slip_dissipation + e.stiffness_change_work);
    return r;
}

} // namespace

ObliqueContactResult solve_oblique_contact_ode(const ObliqueContactInput& input) {
    validate(input);
    ObliqueModel model = make_model(input);
    const ContactScales scales = undamped_scales(input.normal);
    const State atol = absolute_tolerances(input, scales);
    const double speed = input.normal.impact_speed;
    State y{};
    y[overlap_rate] = speed; // touch: delta = 0, delta_dot = V, S = 0
    y[centre_velocity] = input.tangential_velocity;
    y[spin_rate] = input.spin;
    set_initial_regime(model, model.slip(y.data()), speed, scales.duration);
    const ContactRegime initial_regime = model.regime;

    std::vector<RegimeSwitch> switches;
    double time = 0.0;
    long steps = 0;
    double cap_energy_change = 0.0; // C
    std::size_t rejected_switches = 0;
    while (true) {
        const PhaseEnd end = integrate_phase(model, time, y, steps, input, atol, scales);
        if (end == PhaseEnd::contact_end) break;
        if (switches.size() + rejected_switches >= max_regime_switches) {
            throw std::runtime_error(
                "solve_oblique_contact_ode: more than " + std::to_string(max_regime_switches) +
                " stick/slip switches (chattering) by t = " + format_number(time) + " s");
        }
        if (end == PhaseEnd::cap_vanishes) {
            // N = 0 from here: the contact slides freely, F_t = 0, in the direction of u (the
            // spring is on the cap, S = 0, and E_t = 0 on both sides)
            const double direction = sign_of(model.slip(y.data()));
            if (direction == model.slip_direction) continue;
            model.slip_direction = direction;
        } else {
            const double energy_before = cap_energy_change;
            const ContactRegime regime_before = model.regime;
            switch_regime(model, y, cap_energy_change);
            // A genuine stick -> slip switch has g_slip = -d g_stick/dt > 0. Where g_stick
            // starts at 0 -- at touch (N = S = 0) and just after a slip -> stick switch (S on
            // the cap) -- round-off can report a root at the run's first point although the
            // stick law keeps the force inside the cap; slip would then start with g_slip < 0
            // and never end. Such a root is rejected: the contact stays in stick.
            if (regime_before == ContactRegime::stick && model.switch_function(y.data()) <= 0.0) {
                model.regime = ContactRegime::stick;
                cap_energy_change = energy_before;
                ++rejected_switches;
                continue;
            }
        }
        const bool slip = model.regime == ContactRegime::slip;
        switches.push_back({time, model.regime, slip ? model.slip_direction : 0.0});
    }
    if (model.regime == ContactRegime::slip) cap_energy_change += tangential_energy(model, y);

    ObliqueContactResult result = collect_result(model, y, input, cap_energy_change);
    result.contact_duration = time;
    result.initial_regime = initial_regime;
    result.switches = std::move(switches);
    result.steps = steps;
    return result;
}

} // namespace demefg::oracle
