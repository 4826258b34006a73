// The kernel run of the case `restitution` (see cases/restitution/case.cpp for the case
// card), in four pieces, one idea each:
//   1. drop_scene: the bead placed above the base so that it touches at a chosen phase of a
//      step with the impact speed V;
//   2. the step loop (step_until_the_contact_ends): step the solver, watch the one contact,
//      stop when it ends;
//   3. the events (touch, end of contact), interpolated inside the step where they fall;
//   4. measure: e, duration, peaks, the rebound height and the ledger's error from them.
//
// Between two levels t_{n-1} and t_n the leapfrog moves the bead in free flight (the forces
// act at the levels only), v(t) = v^{n-1/2} - g (t - t_{n-1/2}); the touch and the end of
// contact are interpolated inside such a step, so the measured speeds are those of the
// discrete trajectory at the events and the error of e is the integrator's, not the
// sampling of the events.
#include "cases/restitution/case.hpp"

#include "cases/framework/progress.hpp"

#include "dem/contact_model/dispatch.hpp"
#include "dem/solver.hpp"
#include "dem/vtk_writer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

namespace demefg::cases {

/// Start so that the touch falls at t_touch = (3 + touch_phase) dt (3.5 dt by default, half-way
/// between two levels): the phase of the touch inside a step is then the same for every dt,
/// and convergence sweeps see the integrator's error rather than a phase that jumps with dt
/// (the spread over phases is measured in the dt-convergence study). Speed at the touch is V.
DropStart drop_start(const RestitutionSetup& s, double touch_phase) {
    const double V = s.impact_speed, g = s.gravity, dt = s.dt;
    const double t_touch = (3.0 + touch_phase) * dt;
    DropStart start;
    start.gap = V * t_touch - 0.5 * g * t_touch * t_touch;
    start.speed = V - g * t_touch;
    if (!(start.gap > 0.0 && start.speed >= 0.0))
        throw UsageError("impact_velocity = " + format_number(V) +
                         " m/s is too small for the time step (it must exceed 3.5 g dt = " +
                         format_number(3.5 * g * dt) + " m/s)");
    return start;
}

namespace {

// --- 1. The scene ------------------------------------------------------------------------

// The bead at its drop_start above the base.
template <int D> dem::Scene<D> drop_scene(const RestitutionSetup& s, double touch_phase) {
    using demefg::Vec;
    const DropStart start = drop_start(s, touch_phase);
    const double gap = start.gap, start_speed = start.speed, g = s.gravity;
    dem::Scene<D> scene;
    scene.thickness = s.thickness;
    const Vec<D> up = Vec<D>::Unit(D - 1);
    scene.gravity = -g * up;
    // Material 0, the bead: its spring (the base is rigid, so the bead's k or its G and nu
    // make the contact's) and the dashpot. Material 1, the rigid base, with the same dashpot
    // parameters: a pair takes their mean, so the contact's are the set-up's.
    dem::Material bead;
    if (s.spring == SpringModel::linear) {
        bead.normal_stiffness = s.stiffness;
    } else {
        bead.shear_modulus = s.shear_modulus;
        bead.poisson_ratio = s.poisson_ratio;
    }
    bead.damping_ratio = s.damping_ratio;
    bead.stiffness_damping = s.stiffness_damping;
    dem::Material base; // rigid: normal_stiffness and shear_modulus infinite
    base.damping_ratio = s.damping_ratio;
    base.stiffness_damping = s.stiffness_damping;
    scene.materials = {bead, base};
    scene.particles.add((s.radius + gap) * up, -start_speed * up, s.radius, s.mass, false, 0);
    if constexpr (D == 2)
        scene.add_wall(dem::SegmentWall(Vec<2>(-1.0, 0.0), Vec<2>(1.0, 0.0))).material = 1;
    else
        scene.add_plane(Vec<D>::Zero(), up, Vec<D>::Zero(), 1);
    return scene;
}

// --- 3. The events -----------------------------------------------------------------------

/// Where, as a fraction of the step (t_{n-1}, t_n), a quantity that is `before` at t_{n-1}
/// and `after` at t_n crosses zero on the straight line between them.
double zero_crossing_fraction(double before, double after) {
    return before / (before - after);
}

/// Upward velocity [m/s] at time t in the free flight of the step whose half-step velocity
/// v^{n-1/2} = v_half holds at t_half = t_n - dt/2.
double flight_velocity(double v_half, double gravity, double t, double t_half) {
    return v_half - gravity * (t - t_half);
}

/// The touch or the end of contact, inside the step that ends at t_n.
struct ContactEvent {
    double time = 0;    ///< [s]
    double speed = 0;   ///< upward normal velocity [m/s] (negative at the touch)
    double overlap = 0; ///< [m] (non-zero only for a `no_tension` contact ending at F = 0)
};

ContactEvent interpolate_event(double fraction, double t_n, double dt, double v_half,
                               double gravity) {
    ContactEvent e;
    e.time = t_n - dt + fraction * dt;
    e.speed = flight_velocity(v_half, gravity, e.time, t_n - 0.5 * dt);
    return e;
}

// --- 2. The step loop --------------------------------------------------------------------

/// What the loop records of one contact: its two events, peaks, the ledger's worst drift.
struct ContactRecord {
    ContactEvent touch, end;
    double max_overlap = 0, max_normal_force = 0;
    double worst_energy_drift = 0; ///< max |E_total(t) - E_total(0)| [J]
    long steps = 0;
};

template <int D, class Law>
ContactRecord step_until_the_contact_ends(const RestitutionSetup& s, dem::Scene<D>& scene,
                                          const Law& law, const DemControls& ctl, Table* history) {
    using demefg::Vec;
    const double g = s.gravity, dt = s.dt, r = s.radius;
    dem::SolverOptions options;
    options.dt = dt;
    options.stability_guard = ctl.stability_guard;
    dem::Solver<D, Law> solver(scene, law, options);
    const Vec<D> up = Vec<D>::Unit(D - 1);
    const auto& position = scene.particles.position[0];
    const auto& velocity = scene.particles.velocity[0];
    auto write_snapshot = [&](long n) {
        if (ctl.vtk_every > 0 && n % ctl.vtk_every == 0)
            dem::write_vtp<D>(
                (std::filesystem::path(ctl.vtk_dir) / ("restitution_" + std::to_string(n) + ".vtp"))
                    .string(),
                scene.particles);
    };
    ContactRecord rec;
    bool touched = false;
    double previous_overlap = 0, previous_push = 0, energy_0 = 0;
    const long max_steps = s.step_limit;
    Progress progress("restitution kernel run", double(max_steps));
    for (;;) {
        progress.tick(double(solver.step_count()));
        if (solver.step_count() > max_steps)
            throw BeadAtRest("the contact did not end within 100 contact durations: the bead "
                             "came to rest on the base");
        const double overlap = r - position.dot(up);   // level n
        const double v_half_before = velocity.dot(up); // v^{n-1/2}
        write_snapshot(solver.step_count());
        solver.step(); // forces and ledger at level n; velocity v^{n+1/2}; position x^{n+1}
        const long n = solver.step_count() - 1;
        const double t_n = solver.force_time();
        const auto& contacts = solver.contacts();
        const bool in_contact = !contacts.empty();
        // The force spring + dashpot would give without the clamp: its zero crossing ends a
        // `no_tension` contact.
        const double push = in_contact
                                ? contacts[0].force.spring + contacts[0].force.damping_coefficient *
                                                                 contacts[0].overlap_rate
                                : 0.0;
        if (n == 0) energy_0 = solver.energy().total();
        // Energy relative to the touch point: kinetic + strain - m g delta. Below zero the
        // bead cannot get back to zero overlap: gravity holds it on the base.
        const auto& ledger = solver.energy();
        if (touched && ledger.kinetic + ledger.strain - s.mass * g * overlap < 0.0)
            throw BeadAtRest("the bead comes to rest on the base at t = " + format_number(t_n) +
                             " s (its energy relative to the touch point is used up)");
        rec.worst_energy_drift =
            std::max(rec.worst_energy_drift, std::abs(solver.energy().total() - energy_0));
        if (history && (touched || in_contact))
            history->add_row({t_n, overlap, in_contact ? contacts[0].force.total : 0.0,
                              0.5 * (v_half_before + velocity.dot(up))});
        if (!touched) {
            if (in_contact) { // overlap crossed zero upwards between t_{n-1} and t_n
                touched = true;
                rec.touch = interpolate_event(zero_crossing_fraction(previous_overlap, overlap),
                                              t_n, dt, v_half_before, g);
            }
        } else if (!in_contact) { // overlap back to zero between t_{n-1} and t_n
            rec.end = interpolate_event(zero_crossing_fraction(previous_overlap, overlap), t_n, dt,
                                        v_half_before, g);
            break;
        } else if (s.no_tension && push <= 0.0) { // the force reached zero
            const double frac = zero_crossing_fraction(previous_push, push);
            rec.end = interpolate_event(frac, t_n, dt, v_half_before, g);
            rec.end.overlap = previous_overlap + frac * (overlap - previous_overlap);
            break;
        }
        if (in_contact) {
            rec.max_overlap = std::max(rec.max_overlap, overlap);
            rec.max_normal_force = std::max(rec.max_normal_force, contacts[0].force.total);
        }
        previous_overlap = overlap;
        previous_push = push;
    }
    rec.steps = solver.step_count();
    return rec;
}

// --- 4. The measurement ------------------------------------------------------------------

RestitutionMeasurement measure(const RestitutionSetup& s, const ContactRecord& rec) {
    RestitutionMeasurement m;
    m.steps = rec.steps;
    m.restitution_coefficient = rec.end.speed / -rec.touch.speed;
    m.contact_duration = rec.end.time - rec.touch.time;
    m.max_overlap = rec.max_overlap;
    m.max_normal_force = rec.max_normal_force;
    // The rebound height from the speed at the end of contact: (v^2 / 2g - delta_end) / (H - r).
    m.rebound_height_ratio =
        s.gravity > 0
            ? (rec.end.speed * rec.end.speed / (2.0 * s.gravity) - rec.end.overlap) / s.fall_height
            : m.restitution_coefficient * m.restitution_coefficient;
    m.energy_balance_error =
        rec.worst_energy_drift / (0.5 * s.mass * s.impact_speed * s.impact_speed);
    return m;
}

template <int D, class Law>
RestitutionMeasurement drop(const RestitutionSetup& s, const Law& law, const DemControls& ctl,
                            Table* history) {
    const auto clock_start = std::chrono::steady_clock::now();
    dem::Scene<D> scene = drop_scene<D>(s, ctl.touch_phase);
    const ContactRecord rec = step_until_the_contact_ends<D, Law>(s, scene, law, ctl, history);
    RestitutionMeasurement m = measure(s, rec);
    m.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
    return m;
}

// The contact models this case is compiled for: the two springs with no dashpot, the viscous
// and the stiffness-proportional one (frictionless: a normal impact needs no more).
using RestitutionModels =
    dem::ModelList<dem::ContactModel<dem::normal::Hooke, dem::damping::None>,
                   dem::ContactModel<dem::normal::Hooke, dem::damping::Viscous>,
                   dem::ContactModel<dem::normal::Hooke, dem::damping::StiffnessProportional>,
                   dem::ContactModel<dem::normal::Hertz, dem::damping::None>,
                   dem::ContactModel<dem::normal::Hertz, dem::damping::Viscous>,
                   dem::ContactModel<dem::normal::Hertz, dem::damping::StiffnessProportional>>;

/// The set-up's contact model by name.
dem::ContactModelSpec contact_model_spec(const RestitutionSetup& s) {
    dem::ContactModelSpec spec;
    spec.normal = s.spring == SpringModel::linear ? "hooke" : "hertz";
    if (s.dashpot == DashpotModel::stiffness_proportional)
        spec.damping = "stiffness_proportional";
    else // elastic: no dashpot is evaluated at all
        spec.damping = s.damping_ratio == 0.0 ? "none" : "viscous";
    spec.tension = s.no_tension ? dem::TensionPolicy::no_tension : dem::TensionPolicy::full;
    spec.dashpot_stiffness = s.secant_dashpot ? dem::damping::DashpotStiffness::secant
                                              : dem::damping::DashpotStiffness::tangent;
    return spec;
}

// Call f with the contact model of the set-up, so the step loop is compiled for it.
template <class F> RestitutionMeasurement with_normal_law(const RestitutionSetup& s, F&& f) {
    return dem::with_contact_model<RestitutionModels>(contact_model_spec(s), f);
}

} // namespace

RestitutionMeasurement run_restitution_dem(const RestitutionSetup& setup,
                                           const DemControls& controls, Table* history) {
    if (history) {
        history->name = "contact_history";
        history->columns = {"time [s]", "overlap [m]", "normal_force [N]", "normal_velocity [m/s]"};
    }
    return with_normal_law(setup, [&](const auto& law) {
        using Law = std::decay_t<decltype(law)>;
        return setup.dimension == 3 ? drop<3, Law>(setup, law, controls, history)
                                    : drop<2, Law>(setup, law, controls, history);
    });
}

} // namespace demefg::cases
