// ============================================================================================
// Case `incline` — friction and rolling resistance of one body on a rigid plane
// (issue 11; thesis §2.2 eq. 2.3-2.4, the Coulomb slider; §4.2.3, rolling resistance)
// --------------------------------------------------------------------------------------------
// Experiment, motion=release: a sphere (3D) or disc (2D) of radius r starts at rest on a rigid
//   plane inclined at theta, on its static overlap delta_s (the normal contact in equilibrium).
//   It rolls without slip when tan(theta) <= mu (1 + kappa)/kappa ((7/2) mu sphere, 3 mu disc)
//   and slides otherwise. motion=roll_to_rest: the plane is horizontal and the body starts
//   rolling at v0 (omega0 = v0/r); the rolling-resistance torque of Ai et al. (2011, model C,
//   `epsd`) stops it.
//
//        o   -> x down the slope                    theta: the plane's angle; gravity is
//      ----------______                             tilted by theta in the plane's frame
//                      ------______
//
// Contact law: normal hooke (k_n) or hertz (G, nu; PFC form), viscous dashpot zeta; tangential
//   linear_history (k_t, mu: the incremental shear spring and Coulomb slider of Cundall &
//   Strack 1979, thesis eq. 2.3-2.4); rolling epsd (mu_r, eta_r) for roll_to_rest.
// Oracle: the rigid-body closed forms, oracles/granular/incline_release.hpp (a = g sin/(1 +
//   kappa) rolling, g (sin - mu cos) sliding) and rolling_resistance.hpp (deceleration mu_r g
//   /(1 + kappa), stop time v0/|a| and distance v0^2/(2|a|)).
// Compared (both engines, same names): outcome (rolls | slides | rolls to rest | still
//   rolling), distance at t = N dt, velocity and spin at t - dt/2 (the leapfrog's half step:
//   the oracle is evaluated there too), slip = v - r omega, the mean accelerations v/t and
//   omega/t, friction_ratio |F_t|/F_n; roll_to_rest: stop_time (where omega reaches zero) and
//   stop_distance.
// Error model (incline_error_bounds; the kernel's differences to the rigid body, from the
//   parameters, each with a margin of 1.25 for the estimates' second-order terms):
//   - rolling: the shear spring is loaded at release from 0 towards the rolling friction force
//     F_r = kappa/(1 + kappa) m g sin(theta) and oscillates undamped about it (linear_history
//     has no tangential dashpot) at slip-rate amplitude u_a = F_r/sqrt(k_t m_t), m_t = m
//     kappa/(1 + kappa); friction splits the slip between v and r omega as kappa : 1, so
//     |dv| <= u_a kappa/(1 + kappa), r |d omega| <= u_a/(1 + kappa), |dx| <= F_r/k_t. The
//     oscillation reaches 2 F_r: where 2 F_r > mu N (tan(theta) above half the rolling limit)
//     the spring slips at its first peak although the rigid body rolls, and the bound does
//     not hold (the outcome still does: the contact sticks again).
//   - sliding: the spring loads to mu N over t_s = sqrt(2 mu N/(k_t g sin(theta))) (the slip
//     accelerating at about g sin(theta)), while friction falls short of mu N by at most mu N:
//     |dv| <= mu g cos(theta) t_s, r |d omega| <= that/kappa, |dx| <= that times the run time.
//   - roll_to_rest: the rolling spring builds up to the limit over theta_m = N/(2.25 k_n mu_r
//     r) (k_n the tangent normal stiffness at delta_s), a delay theta_m r/v0; the shear spring
//     carries F = mu_r m g/(1 + kappa) and oscillates about it, moving the spin's zero
//     crossing by up to u_a/((1 + kappa)|a|), and the stop is read to within a step. The
//     rolling dashpot (eta_r > 0) acts during the elastic phase at the full rate omega0, not
//     capped by the limit: an angular impulse C_r theta_m about the contact point that costs
//     r C_r theta_m/(I + m r^2) of speed at once. Where that jolt's slip rate exceeds what the
//     shear spring holds (it grows as k_n^(-1/2): soft contacts), the contact slips, and the
//     bound does not apply: the default eta_r is 0.
// The kernel run's dt is dt_fraction times the shorter of sqrt(m/k_n) and sqrt(m_t/k_t).
// Labels: verification (study incline.regimes).
// Sample runs:
//   demefg run incline --set incline_angle=30 --set friction=0.1
//   demefg oracle incline --set dimension=2 --set incline_angle=45 --set friction=0.3
//   demefg run incline --set motion=roll_to_rest --set rolling_friction=0.1
// ============================================================================================
#include "cases/incline/case.hpp"

#include "cases/framework/progress.hpp"
#include "cases/framework/study.hpp"

#include "oracles/granular/incline_release.hpp"
#include "oracles/granular/rolling_resistance.hpp"

#include "dem/contact_model/dispatch.hpp"
#include "dem/particles.hpp"
#include "dem/solver.hpp"
#include "dem/stability.hpp"
#include "dem/vtk_writer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

namespace demefg::cases {

Parameters incline_parameters() {
    return Parameters(
        "incline",
        {
            choice("dimension", {"3", "2"}, "3", "3: sphere on a plane; 2: disc on a line"),
            choice("motion", {"release", "roll_to_rest"}, "release",
                   "release: from rest on the incline; roll_to_rest: rolling at "
                   "initial_speed on a horizontal plane against rolling resistance"),
            number("incline_angle", "deg", 20.0, half_open(0.0, 90.0),
                   "release: angle theta of the plane")
                .when("motion", {"release"}),
            number("initial_speed", "m/s", 0.1, positive(), "roll_to_rest: v0 (omega0 = v0/r)")
                .when("motion", {"roll_to_rest"}),
            number("rolling_friction", "-", 0.1, positive(),
                   "roll_to_rest: mu_r of Ai et al. (2011) model C (limit torque mu_r r F_n)")
                .when("motion", {"roll_to_rest"}),
            number("rolling_damping", "-", 0.0, non_negative(),
                   "roll_to_rest: eta_r, the rolling dashpot's ratio to critical")
                .when("motion", {"roll_to_rest"}),
            number("radius", "m", 0.005, positive(), "body radius r"),
            number("density", "kg/m^3", 2650.0, positive(), "body density"),
            number("thickness", "m", 1.0, positive(), "2D: disc thickness (mass per thickness)")
                .when("dimension", {"2"}),
            number("gravity", "m/s^2", 9.81, positive(), "gravitational acceleration g"),
            number("friction", "-", 0.5, non_negative(), "Coulomb coefficient mu"),
            choice("normal", {"hooke", "hertz"}, "hooke", "normal spring"),
            number("normal_stiffness", "N/m", 1e6, positive(), "hooke: contact stiffness k_n")
                .when("normal", {"hooke"}),
            number("shear_modulus", "Pa", 1e9, positive(), "hertz: shear modulus G")
                .when("normal", {"hertz"}),
            number("poisson_ratio", "-", 0.3, Range{-1.0, 0.5, false, true},
                   "hertz: Poisson's ratio nu")
                .when("normal", {"hertz"}),
            number("shear_stiffness", "N/m", std::nullopt, positive(),
                   "linear_history: k_t (default: the normal tangent stiffness at rest)"),
            number("damping_ratio", "-", 0.3, half_open(0.0, 1.0),
                   "critical damping ratio zeta of the normal dashpot"),
            number("duration", "s", 0.02, positive(),
                   "release: run time; roll_to_rest: the longest run (stops at rest)"),
            number("dt_fraction", "-", 0.05, Range{0.0, 1.0, false, true},
                   "time step as a fraction of min(sqrt(m/k_n), sqrt(m_t/k_t))"),
            number("max_steps", "-", 1e8, Range{1.0, 1e15, true, true}, "cap on the steps"),
        });
}

InclineSetup incline_setup(const Parameters& p) {
    InclineSetup s;
    s.dimension = p.choice("dimension") == "2" ? 2 : 3;
    s.motion = p.choice("motion") == "roll_to_rest" ? InclineMotionKind::roll_to_rest
                                                    : InclineMotionKind::release;
    s.radius = p.number("radius");
    s.density = p.number("density");
    s.thickness = p.number("thickness");
    s.gravity = p.number("gravity");
    s.friction = p.number("friction");
    s.inertia_factor = s.dimension == 3 ? 0.4 : 0.5;
    s.mass = s.dimension == 3 ? dem::particle_mass<3>(s.density, s.radius)
                              : dem::particle_mass<2>(s.density, s.radius, s.thickness);
    require_on_scale(p, "the body mass", s.mass, "kg", {"radius", "density"});
    if (s.motion == InclineMotionKind::release) {
        s.incline_angle = p.number("incline_angle") * M_PI / 180.0;
    } else {
        s.initial_speed = p.number("initial_speed");
        s.rolling_friction = p.number("rolling_friction");
        s.rolling_damping = p.number("rolling_damping");
        // Rolling holds only while the friction it demands is within mu N (the oracle's
        // precondition, rolling_resistance.hpp): mu_r <= mu (1 + kappa).
        const double limit = s.friction * (1.0 + s.inertia_factor);
        if (!(s.rolling_friction <= limit))
            p.reject("rolling_friction", "(0, mu (1 + kappa) = " + format_number(limit) + "]",
                     "beyond it the contact slips while the torque stops the body");
    }
    const double normal_force = s.mass * s.gravity * std::cos(s.incline_angle);
    s.normal = p.choice("normal");
    if (s.normal == "hooke") {
        s.normal_stiffness = p.number("normal_stiffness");
        s.static_overlap = normal_force / s.normal_stiffness;
        s.static_normal_stiffness = s.normal_stiffness;
    } else {
        s.shear_modulus = p.number("shear_modulus");
        s.poisson_ratio = p.number("poisson_ratio");
        s.normal_stiffness = dem::hertz_stiffness_pfc(s.shear_modulus, s.poisson_ratio,
                                                      dem::hertz_radius_pfc(s.radius, dem::rigid));
        s.static_overlap = std::pow(normal_force / s.normal_stiffness, 2.0 / 3.0);
        s.static_normal_stiffness = 1.5 * s.normal_stiffness * std::sqrt(s.static_overlap);
    }
    const std::string stiffness = s.normal == "hooke" ? "normal_stiffness" : "shear_modulus";
    require_on_scale(p, "the static overlap m g cos(theta)/k", s.static_overlap, "m",
                     {stiffness, "radius", "density", "gravity"});
    if (!(s.static_overlap <= 0.01 * s.radius))
        p.reject(stiffness, "values giving a static overlap <= 0.01 r",
                 "the static overlap " + format_number(s.static_overlap) +
                     " m is beyond 1 % of the radius: the rigid-body oracle does not apply");
    s.shear_stiffness = p.optional_number("shear_stiffness").value_or(s.static_normal_stiffness);
    require_on_scale(p, "the normal tangent stiffness at rest", s.static_normal_stiffness, "N/m",
                     {stiffness, "radius", "density", "gravity"});
    require_on_scale(p, "the shear stiffness k_t", s.shear_stiffness, "N/m",
                     p.given("shear_stiffness") ? std::vector<std::string>{"shear_stiffness"}
                                                : std::vector<std::string>{stiffness});
    s.damping_ratio = p.number("damping_ratio");
    s.duration = p.number("duration");

    const double tangential_mass =
        (s.dimension == 3 ? dem::tangential_mass_factor<3>() : dem::tangential_mass_factor<2>()) *
        s.mass;
    const double scale = std::min(std::sqrt(s.mass / s.static_normal_stiffness),
                                  std::sqrt(tangential_mass / s.shear_stiffness));
    s.dt = p.number("dt_fraction") * scale;
    require_positive(p, "the time step", s.dt, "s", {"dt_fraction", stiffness, "shear_stiffness"});
    // The limits at rest (the kernel checks every step): the normal spring with its dashpot
    // (hertz stiffens with the overlap: a margin of 2 on its tangent stiffness), the shear
    // spring on its effective mass.
    const double k_n = (s.normal == "hertz" ? 2.0 : 1.0) * s.static_normal_stiffness;
    const double c = 2.0 * s.damping_ratio * std::sqrt(s.mass * k_n);
    s.stable_dt = std::min(dem::critical_time_step(k_n, c, s.mass),
                           dem::critical_time_step(s.shear_stiffness, 0.0, tangential_mass));
    if (!(s.dt < s.stable_dt))
        p.reject("dt_fraction", "(0, " + format_number(s.stable_dt / scale) + ")",
                 "dt = " + format_number(s.dt) + " s is above the stable limit " +
                     format_number(s.stable_dt) + " s");
    // A body rolling so fast that it moves more than 1 % of its radius in a step is not
    // resolved (the contact point sweeps the surface between evaluations).
    if (s.motion == InclineMotionKind::roll_to_rest && !(s.initial_speed * s.dt <= 0.01 * s.radius))
        p.reject("initial_speed", "(0, " + format_number(0.01 * s.radius / s.dt) + "] m/s",
                 "the body would move more than 1 % of its radius per step (dt = " +
                     format_number(s.dt) + " s)");
    const double steps = std::ceil(s.duration / s.dt);
    if (!(steps <= p.number("max_steps")))
        throw UsageError("parameters duration = " + p.text("duration") +
                         " and dt_fraction = " + p.text("dt_fraction") + " make " + fmt(steps) +
                         " steps, above max_steps = " + p.text("max_steps") +
                         ": raise max_steps to run it");
    s.step_limit = long(steps);
    return s;
}

InclineErrorBounds incline_error_bounds(const InclineSetup& s) {
    const double margin = 1.25, kappa = s.inertia_factor, m = s.mass, g = s.gravity;
    const double m_t = m * kappa / (1.0 + kappa);
    InclineErrorBounds b;
    if (s.motion == InclineMotionKind::release) {
        const double sin_t = std::sin(s.incline_angle), cos_t = std::cos(s.incline_angle);
        const bool rolls = std::tan(s.incline_angle) <= s.friction * (1.0 + kappa) / kappa;
        const double t = double(s.step_limit) * s.dt;
        if (rolls) {
            const double rolling_force = kappa / (1.0 + kappa) * m * g * sin_t;
            const double slip_rate = rolling_force / std::sqrt(s.shear_stiffness * m_t);
            b.velocity = margin * slip_rate * kappa / (1.0 + kappa);
            b.spin = margin * slip_rate / ((1.0 + kappa) * s.radius);
            b.distance = margin * rolling_force / s.shear_stiffness;
        } else {
            const double cap = s.friction * m * g * cos_t;
            const double loading_time = std::sqrt(2.0 * cap / (s.shear_stiffness * g * sin_t));
            const double deficit = s.friction * g * cos_t * loading_time;
            b.velocity = margin * deficit;
            b.spin = margin * deficit / (kappa * s.radius);
            b.distance = margin * deficit * t;
        }
    } else {
        const double normal_force = m * g;
        const double theta_m =
            normal_force / (2.25 * s.static_normal_stiffness * s.rolling_friction * s.radius);
        const double deceleration = s.rolling_friction * g / (1.0 + kappa);
        const double friction_force = m * deceleration;
        const double slip_rate = friction_force / std::sqrt(s.shear_stiffness * m_t);
        // The rolling dashpot acts while the spring is below the limit, at the full rolling
        // rate omega0: an angular impulse C_r omega0 (theta_m/omega0) = C_r theta_m about the
        // contact point, a loss of r C_r theta_m/(I + m r^2) in v.
        const double inertia_contact = (kappa + 1.0) * m * s.radius * s.radius;
        const double rolling_stiffness = 2.25 * s.static_normal_stiffness * s.rolling_friction *
                                         s.rolling_friction * s.radius * s.radius;
        const double dashpot =
            s.rolling_damping * 2.0 * std::sqrt(inertia_contact * rolling_stiffness);
        // (none when the first step's rotation omega0 dt already mobilises the spring).
        const double speed_loss = s.initial_speed / s.radius * s.dt >= theta_m
                                      ? 0.0
                                      : s.radius * dashpot * theta_m / inertia_contact;
        b.stop_time = margin * (theta_m * s.radius / s.initial_speed + speed_loss / deceleration +
                                slip_rate / ((1.0 + kappa) * deceleration) + s.dt);
        b.distance = margin * (s.radius * theta_m + s.initial_speed * speed_loss / deceleration +
                               slip_rate * b.stop_time + s.initial_speed * s.dt);
    }
    return b;
}

namespace {

template <class Normal, class Rolling>
using InclineModel =
    dem::ContactModel<Normal, dem::damping::Viscous, dem::tangential::LinearHistory, Rolling>;
using InclineModels = dem::ModelList<InclineModel<dem::normal::Hooke, dem::rolling::None>,
                                     InclineModel<dem::normal::Hooke, dem::rolling::Epsd>,
                                     InclineModel<dem::normal::Hertz, dem::rolling::None>,
                                     InclineModel<dem::normal::Hertz, dem::rolling::Epsd>>;

template <int D, class Model>
InclineMeasurement run(const InclineSetup& s, const Model& model, Table* history, long vtk_every,
                       const std::string& vtk_dir) {
    const auto t0 = std::chrono::steady_clock::now();
    const double r = s.radius;
    dem::Scene<D> scene;
    scene.thickness = s.thickness;
    const Vec<D> up = Vec<D>::Unit(D - 1), along = Vec<D>::Unit(0);
    scene.gravity =
        s.gravity * (std::sin(s.incline_angle) * along - std::cos(s.incline_angle) * up);
    dem::Material body, plane; // the plane rigid: the contact takes the body's constants
    body.normal_stiffness = s.normal_stiffness;
    if (s.normal == "hertz") {
        body.shear_modulus = s.shear_modulus;
        body.poisson_ratio = s.poisson_ratio;
    }
    body.shear_stiffness = s.shear_stiffness;
    body.friction = plane.friction = s.friction;
    body.rolling_friction = plane.rolling_friction = s.rolling_friction;
    body.rolling_damping = plane.rolling_damping = s.rolling_damping;
    body.damping_ratio = plane.damping_ratio = s.damping_ratio;
    scene.materials = {body, plane};
    scene.particles.add((r - s.static_overlap) * up, s.initial_speed * along, r, s.mass);
    // Spin that rolls the body along +x: omega_y > 0 (3D), omega_z < 0 (2D).
    auto spin = [&]() -> double {
        if constexpr (D == 3)
            return scene.particles.angular_velocity[0].y();
        else
            return -scene.particles.angular_velocity[0];
    };
    if constexpr (D == 3)
        scene.particles.angular_velocity[0] = Vec<3>(0, s.initial_speed / r, 0);
    else
        scene.particles.angular_velocity[0] = -s.initial_speed / r;
    scene.add_plane(Vec<D>::Zero(), up, Vec<D>::Zero(), 1);
    dem::SolverOptions o;
    o.dt = s.dt;
    dem::Solver<D, Model> solver(scene, model, o);
    if (history) {
        history->name = "incline_history";
        history->columns = {"t", "x", "v", "omega", "slip", "friction_ratio"};
    }
    const long every = std::max(1L, s.step_limit / 2000);
    InclineMeasurement m;
    const bool to_rest = s.motion == InclineMotionKind::roll_to_rest;
    double energy_0 = 0;
    auto friction_ratio = [&] {
        if (solver.contacts().empty()) return 0.0;
        const auto& c = solver.contacts()[0];
        return c.force.total > 0 ? c.tangential.force.norm() / c.force.total : 0.0;
    };
    Progress progress("incline kernel run", double(s.step_limit));
    for (long n = 0; n < s.step_limit; ++n) {
        progress.tick(double(n));
        solver.step();
        if (n == 0) energy_0 = solver.energy().total();
        const double v = scene.particles.velocity[0].x(), w = spin();
        if (history && (n % every == 0))
            history->add_row({solver.time() - 0.5 * s.dt, scene.particles.position[0].x(), v, w,
                              v - r * w, friction_ratio()});
        if (vtk_every > 0 && n % vtk_every == 0)
            dem::write_vtp<D>(
                (std::filesystem::path(vtk_dir) / ("incline_" + std::to_string(n) + ".vtp"))
                    .string(),
                scene.particles);
        if (to_rest && w <= 0.0) { // omega^{n+1/2} reached zero: the stop, at t_n + dt/2
            m.stop_time = solver.time() - 0.5 * s.dt;
            m.stop_distance = scene.particles.position[0].x();
            break;
        }
    }
    m.time = solver.time();
    m.distance = scene.particles.position[0].x();
    m.velocity = scene.particles.velocity[0].x();
    m.spin = spin();
    m.slip = m.velocity - r * m.spin;
    const double t_half = m.time - 0.5 * s.dt;
    m.acceleration = m.velocity / t_half;
    m.angular_acceleration = m.spin / t_half;
    m.friction_ratio = friction_ratio();
    const bool sliding = !solver.contacts().empty() && solver.contacts()[0].tangential.sliding;
    if (to_rest)
        m.outcome = m.stop_time ? "rolls to rest" : (sliding ? "slides" : "still rolling");
    else
        m.outcome = sliding ? "slides" : "rolls";
    // The ledger against the energy scale of the run: the initial kinetic energy, the
    // potential energy released, or (a body that barely moves) m g r.
    const double released = s.mass * s.gravity * std::sin(s.incline_angle) * m.distance;
    const double scale =
        std::max({0.5 * (1.0 + s.inertia_factor) * s.mass * s.initial_speed * s.initial_speed,
                  released, s.mass * s.gravity * r});
    m.energy_balance_error = std::abs(solver.energy().total() - energy_0) / scale;
    m.steps = solver.step_count();
    m.wall_seconds = seconds_since(t0);
    return m;
}

} // namespace

InclineMeasurement run_incline_dem(const InclineSetup& s, Table* history, long vtk_every,
                                   const std::string& vtk_dir) {
    dem::ContactModelSpec spec;
    spec.normal = s.normal;
    spec.damping = "viscous";
    spec.tangential = "linear_history";
    spec.rolling = s.motion == InclineMotionKind::roll_to_rest ? "epsd" : "none";
    return dem::with_contact_model<InclineModels>(spec, [&](const auto& model) {
        using Model = std::decay_t<decltype(model)>;
        return s.dimension == 3 ? run<3, Model>(s, model, history, vtk_every, vtk_dir)
                                : run<2, Model>(s, model, history, vtk_every, vtk_dir);
    });
}

InclineMeasurement run_incline_oracle(const InclineSetup& s) {
    const auto t0 = std::chrono::steady_clock::now();
    InclineMeasurement m;
    const double dt = s.dt;
    if (s.motion == InclineMotionKind::release) {
        oracle::InclineRelease in;
        in.inertia_factor = s.inertia_factor;
        in.radius = s.radius;
        in.incline_angle = s.incline_angle;
        in.friction = s.friction;
        in.gravity = s.gravity;
        const auto motion = oracle::incline_motion(in);
        m.time = double(s.step_limit) * dt;
        const auto at_x = oracle::incline_state(in, m.time);
        const auto at_v = oracle::incline_state(in, m.time - 0.5 * dt);
        m.outcome = motion.regime == oracle::InclineRegime::rolling ? "rolls" : "slides";
        m.distance = at_x.distance;
        m.velocity = at_v.velocity;
        m.spin = at_v.spin;
        m.slip = at_v.slip;
        m.acceleration = motion.acceleration;
        m.angular_acceleration = motion.angular_acceleration;
        m.friction_ratio = motion.friction_ratio;
    } else {
        oracle::RollingResistanceRun run;
        run.inertia_factor = s.inertia_factor;
        run.radius = s.radius;
        run.rolling_radius = s.radius;
        run.rolling_friction = s.rolling_friction;
        run.friction = s.friction;
        run.initial_speed = s.initial_speed;
        run.gravity = s.gravity;
        const auto stop = oracle::rolling_resistance_stop(run);
        m.time = std::min(stop.stop_time, double(s.step_limit) * dt);
        const auto at = oracle::rolling_resistance_state(run, m.time);
        m.outcome = stop.stop_time <= double(s.step_limit) * dt ? "rolls to rest" : "still rolling";
        if (m.outcome == "rolls to rest") {
            m.stop_time = stop.stop_time;
            m.stop_distance = stop.stop_distance;
        }
        m.distance = at.distance;
        m.velocity = at.velocity;
        m.spin = at.spin;
        m.acceleration = -stop.deceleration;
        m.angular_acceleration = -stop.angular_deceleration;
        m.friction_ratio = stop.friction_ratio;
    }
    m.wall_seconds = seconds_since(t0);
    return m;
}

namespace {

CaseResult to_case_result(const std::string& engine, const InclineMeasurement& m) {
    CaseResult r;
    r.engine = engine;
    r.outcome = m.outcome;
    r.output("time", m.time);
    r.output("distance", m.distance);
    r.output("velocity", m.velocity);
    r.output("spin", m.spin);
    r.output("slip", m.slip);
    r.output("acceleration", m.acceleration);
    r.output("angular_acceleration", m.angular_acceleration);
    r.output("friction_ratio", m.friction_ratio);
    r.output("stop_time", m.stop_time);
    r.output("stop_distance", m.stop_distance);
    r.output("energy_balance_error", m.energy_balance_error);
    r.wall_seconds = m.wall_seconds;
    return r;
}

} // namespace

CaseInfo incline_case_info() {
    CaseInfo info;
    info.writes_snapshots = true;
    info.parameters = incline_parameters;
    info.run = [](const Parameters& p, const RunOptions& o) {
        const InclineSetup s = incline_setup(p);
        Table history;
        const InclineMeasurement m = run_incline_dem(s, &history, o.vtk_every, o.out_dir);
        CaseResult r = to_case_result("dem", m);
        const InclineErrorBounds b = incline_error_bounds(s);
        r.output("distance_error_bound", b.distance);
        if (s.motion == InclineMotionKind::release) {
            r.output("velocity_error_bound", b.velocity);
            r.output("spin_error_bound", b.spin);
        } else {
            r.output("stop_time_error_bound", b.stop_time);
        }
        r.output("time_step", s.dt);
        r.output("stable_time_step", s.stable_dt);
        r.output("steps", double(m.steps));
        r.series.push_back(std::move(history));
        r.notes.push_back("velocity and spin are at t - dt/2 (the leapfrog's half step); the "
                          "error bounds are the case card's error model against the rigid body");
        return r;
    };
    info.oracle = [](const Parameters& p) {
        const InclineSetup s = incline_setup(p);
        CaseResult r = to_case_result("oracle", run_incline_oracle(s));
        r.notes.push_back("rigid-body closed forms (oracles/granular/incline_release.hpp, "
                          "rolling_resistance.hpp) at the kernel run's times");
        return r;
    };
    return info;
}

} // namespace demefg::cases
