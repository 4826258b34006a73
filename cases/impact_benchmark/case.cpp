// ============================================================================================
// Case `impact-benchmark` — Chung & Ooi's benchmark tests for DEM codes (issue 11, item 4)
// (Y. C. Chung and J. Y. Ooi, "Benchmark tests for verifying discrete element modelling
// codes at particle impact level", Granular Matter 13:643-656, 2011; tests 1-8)
// --------------------------------------------------------------------------------------------
// Experiment: one elastic impact of a sphere on a rigid plane (tests 2-6) or on a second
//   sphere (tests 1, 7, 8), Hertz normal law, Mindlin tangential law, Coulomb friction:
//   1 two identical spheres, head on (V = 10 m/s each), elastic: contact duration, peak force;
//   2 sphere on a plane, V = 0.2 m/s, elastic: contact duration, peak force;
//   3 sphere on a plane, V = 3.9 m/s, restitution e swept: the rebound e against the input;
//   4 oblique impact on a plane at |v| = 3.9 m/s, incident angle theta swept (v_t = |v| sin,
//     v_n = |v| cos): e_t = v_t'/v_t, the local rebound angle atan(u'/v_n'), the spin omega';
//   5 v_n = 5 m/s, v_t = v_n tan(theta) swept: Psi_1 = u0/(mu V), u'/(mu v_n'), -R omega'/(mu V);
//   6 sphere with incident spin (omega = -u0/R, u0 = v_n tan(theta)) dropped at v_n = 0.2 m/s:
//     beta = -u'/u0 against (7/2) mu (1 + e) v_n/u0, tan of the recoil angle u'/v_n';
//   7 two identical spheres head on at 0.2 m/s each, spins omega1 = (v/R) tan(theta) and
//     omega2 = -omega1 about the same axis: v1_t' and omega1';
//   8 sphere 1 (R = 0.1 m) with incident spin against a much larger, stiffer and heavier sphere
//     2 (R = 0.5 m) at rest: beta and the recoil angle as test 6.
//
//        test 2-6:   o  v          tests 1, 7, 8:   o -> <- O
//                  =====  plane                     1       2
//
// Inputs: the paper is not at hand; every number is KratosMultiphysics's transcription of it,
//   applications/DEM_application/test_examples/basic_benchmarks/benchmark{1..8}DEM.mdpa
//   (PARTICLE_DENSITY, YOUNG_MODULUS, POISSON_RATIO, friction, COEFFICIENT_OF_RESTITUTION,
//   RADIUS) and DEM_benchmarks_class.py (velocities, the angle sweeps 90 i/(N + 1), the
//   plotted quantities). Doubts: (a) the paper tabulates two materials per test, Kratos's files
//   carry one (test 1 limestone-like E = 20 GPa, nu = 0.25, rho = 2500; test 2 E = 40 GPa,
//   nu = 0.35, rho = 1800; tests 3-4 alumina E = 380 GPa, nu = 0.23, rho = 4000; test 5 steel
//   E = 208 GPa, nu = 0.3, rho = 7850, R = 10 um; tests 6-8 aluminium alloy E = 70 GPa,
//   nu = 0.33, rho = 2700, R = 0.1 m), and only that one is run here; (b) test 8's second
//   sphere is Kratos's (R = 0.5 m, rho = 2.7e6, E = 7e13: a near-rigid, near-immovable partner),
//   the paper's may differ; (c) test 7 as transcribed spins the two spheres in opposite senses
//   about one axis, so their contact points move together (no slip): the exact answer is no
//   tangential impulse, v1_t' = 0 and omega' = omega (Kratos scores v_t' by an absolute error,
//   as for a zero target). `test7_spins=same` gives the frictional variant (slip 2 R omega).
//   (d) The plane is rigid (E* = E/(1 - nu^2), G* = G/(2 - nu)); e = 0 is not run (a viscous
//   dashpot reaches it only at infinite damping): test 3 takes e in (0, 1].
//
// The paper's contact (classical Hertz-Mindlin): F_n = k_H delta^{3/2}, k_H = (4/3) E* sqrt(R*),
//   k_t = k_M delta^{1/2}, k_M = 8 G* sqrt(R*), with 1/E* = sum (1 - nu_i^2)/E_i, 1/G* = sum
//   (2 - nu_i)/G_i, G_i = E_i/(2 (1 + nu_i)), 1/R* = sum 1/R_i (a rigid plane adds nothing).
// Material mapping to the kernel (PFC's form, core/dem/material.hpp): a contact with constants
//   G_k, nu_k has k_H^PFC = 2 G_k sqrt(2 R~)/(3 (1 - nu_k)) and k_M^PFC = 2 G_k sqrt(2 R~)/(2 -
//   nu_k), R~ = R against a wall and 2 R1 R2/(R1 + R2) = 2 R* for two spheres. Every test has
//   one nu for both bodies; with nu_k = nu and both bodies given the same G_k,
//     G_k = 3 (1 - nu) k_H / (2 sqrt(2 R~)),
//   k_H^PFC = k_H exactly, and then k_M^PFC = 3 (1 - nu) k_H/(2 - nu) = 4 (1 - nu) E* sqrt(R*)/(2 -
//   nu), which is 8 G* sqrt(R*) because for equal nu (1 - nu) E*/(2 (2 - nu)) = 1/(2 (2 - nu)
//   (1 + nu) sum 1/E_i) = G*: normal and tangential stiffness are both the paper's. On a rigid
//   plane G_k = sqrt(8) G (PFC's k_H is 1/sqrt(8) of Hertz's there); for two identical spheres
//   G_k = G; for test 8, G_k = 2 (1 - nu) E* (mean G of PFC's mixing rule not used: both bodies
//   carry G_k). Checked by the normal study: the kernel's contact duration, peak overlap and force
//   against Hertz's impact theory from the paper's E*, R*, m* (2.943 delta_max / V).
// Dashpot (e < 1): viscous on the tangent stiffness, 2 zeta sqrt(m* 1.5 k_H delta^{1/2}) delta_dot,
//   i.e. Tsuji's alpha sqrt(m* k_H) delta^{1/4} delta_dot with alpha = sqrt(6) zeta, full tension
//   (the contact ends at delta = 0), for which Antypov & Elliott (2011) give e exactly: zeta =
//   sqrt(5/6) (-ln e)/sqrt(pi^2 + ln^2 e). No tangential dashpot.
// Two spheres as one body on a wall (the oracle): the relative motion has m* = m1 m2/(m1 + m2) in
//   the normal direction; along t an impulse J on body 1 (-J on body 2) at the contact point
//   changes the slip u by J (1/m1 + 1/m2 + R1^2/I1 + R2^2/I2) = J/m_t*, and I_i = kappa_i m_i
//   R_i^2, so the one-body problem (mass m*, radius R1, u = v_t - R1 omega) has the same m_t* with
//     1 + 1/kappa* = m*/m_t*,  i.e.  1/(kappa* m*) = 1/(kappa1 m1) + 1/(kappa2 m2),
//   v_t = v1_t - v2_t and omega_r = (R1 omega1 + R2 omega2)/R1; back: Delta v1 = J/m1,
//   Delta v2 = -J/m2, Delta omega1 = (kappa* m*/(kappa1 m1)) Delta omega_r, Delta omega2 =
//   (kappa* m* R1/(kappa2 m2 R2)) Delta omega_r. With the kernel's lever arms R_i - delta/2 the
//   reduction is exact for identical spheres (tests 1, 7: kappa* = kappa, arm R - delta/2 on both);
//   for test 8 it neglects body 2's arm change, a relative (m1/m2)(delta/R1) ~ 1e-8.
// Oracle: the oblique contact ODE of the same law on the reduced problem (oracles/contact/
//   oblique_contact_ode.hpp: hertz, mindlin (dS/dt = -k_M delta^{1/2} u), Coulomb cap, the
//   lever arm R - delta/2 the kernel takes; CVODE rtol 1e-11); for tests 1-3 the normal ODE
//   (contact_ode.hpp) for the peaks. The rigid-body impulse map (rigid_impact.hpp) is the
//   paper's analytic reference of tests 4-8 and holds in gross sliding.
// Compared (kernel and oracle, the same names): restitution, contact_duration, max_overlap and
//   max_normal_force (tests 1-3); tangential_velocity, spin, rebound_slip,
//   tangential_restitution, contact_tangential_restitution, local_rebound_angle,
//   second_tangential_velocity and second_spin (tests 4-8, as each defines them).
// Error model: the kernel's leapfrog with events (touch, separation, stick/slip switches)
//   inside steps: first order in dt = T_c / steps_per_contact, T_c Hertz's elastic contact
//   duration; the viscous dashpot on the lagged velocity is first order too. Contact duration
//   by linear interpolation of the overlap's zero crossings.
// Labels: verification (studies impact_benchmark.normal, .oblique, .pairs).
// Sample runs:
//   demefg run impact-benchmark --set test=2
//   demefg oracle impact-benchmark --set test=4 --set incident_angle=30
//   demefg run impact-benchmark --set test=3 --set restitution=0.4 --set steps_per_contact=800
// ============================================================================================
#include "cases/impact_benchmark/case.hpp"

#include "dem/contact_parameters.hpp"

#include <cmath>

namespace demefg::cases {

Parameters impact_benchmark_parameters() {
    return Parameters(
        "impact-benchmark",
        {
            choice("test", {"1", "2", "3", "4", "5", "6", "7", "8"}, "4",
                   "Chung & Ooi (2011) test number (inputs: Kratos's transcription)"),
            number("incident_angle", "deg", 45.0, Range{0.0, 90.0, false, false},
                   "the swept angle: test 4 direction of v from the normal; 5, 6, 8 "
                   "atan(u0/v_n); 7 omega1 = (v/R) tan(angle)")
                .when("test", {"4", "5", "6", "7", "8"}),
            number("restitution", "-", 0.5, Range{0.0, 1.0, false, true},
                   "test 3: the target restitution e of the normal dashpot")
                .when("test", {"3"}),
            choice("test7_spins", {"opposite", "same"}, "opposite",
                   "test 7: the second sphere's spin -omega1 (Kratos: no slip) or +omega1")
                .when("test", {"7"}),
            number("steps_per_contact", "-", 200.0, closed(20.0, 1e5),
                   "dt = T_c / steps_per_contact, T_c the elastic Hertz contact duration"),
        });
}

namespace {

/// The paper's material of each test (Kratos's transcription, see the case card).
struct PaperMaterial {
    double density, young_modulus, poisson_ratio;
};
constexpr PaperMaterial limestone{2500.0, 2.0e10, 0.25};      // test 1
constexpr PaperMaterial test2_material{1800.0, 4.0e10, 0.35}; // test 2
constexpr PaperMaterial alumina{4000.0, 3.8e11, 0.23};        // tests 3, 4
constexpr PaperMaterial steel{7850.0, 2.08e11, 0.30};         // test 5
constexpr PaperMaterial aluminium{2700.0, 7.0e10, 0.33};      // tests 6-8
constexpr PaperMaterial test8_partner{2.7e6, 7.0e13, 0.33};   // test 8, sphere 2
constexpr double solid_sphere_kappa = 0.4;

ImpactBody body_of(const PaperMaterial& m, double radius) {
    ImpactBody b;
    b.radius = radius;
    b.density = m.density;
    b.young_modulus = m.young_modulus;
    b.poisson_ratio = m.poisson_ratio;
    b.mass = 4.0 / 3.0 * M_PI * radius * radius * radius * m.density;
    return b;
}

double shear_modulus_of(const ImpactBody& b) {
    return b.young_modulus / (2.0 * (1.0 + b.poisson_ratio));
}

/// Antypov & Elliott (2011): the Tsuji coefficient alpha of a Hertz contact ending at delta = 0
/// with restitution e, alpha = sqrt(5) (-ln e)/sqrt(pi^2 + ln^2 e); the kernel's tangent-stiffness
/// viscous dashpot has alpha = sqrt(6) zeta.
double viscous_damping_ratio_for(double restitution) {
    const double l = std::log(restitution);
    return std::sqrt(5.0 / 6.0) * (-l) / std::sqrt(M_PI * M_PI + l * l);
}

} // namespace

ImpactBenchmarkSetup impact_benchmark_setup(const Parameters& p) {
    ImpactBenchmarkSetup s;
    s.test = std::stoi(p.choice("test"));
    const double theta = s.test >= 4 ? p.number("incident_angle") * M_PI / 180.0 : 0.0; // [rad]
    s.incident_angle = theta;
    // Inputs per test (Kratos's benchmark{n}DEM.mdpa and DEM_benchmarks_class.py).
    switch (s.test) {
    case 1:
        s.on_wall = false;
        s.first = body_of(limestone, 0.01);
        s.second = body_of(limestone, 0.01);
        s.first.normal_velocity = -10.0;
        s.second.normal_velocity = 10.0;
        s.friction = 0.35;
        break;
    case 2:
        s.first = body_of(test2_material, 0.1);
        s.first.normal_velocity = -0.2;
        break;
    case 3:
        s.first = body_of(alumina, 0.0025);
        s.first.normal_velocity = -3.9;
        s.restitution = p.number("restitution");
        break;
    case 4:
        s.first = body_of(alumina, 0.0025);
        s.first.normal_velocity = -3.9 * std::cos(theta);
        s.first.tangential_velocity = 3.9 * std::sin(theta);
        s.friction = 0.092;
        s.restitution = 0.98;
        break;
    case 5:
        s.first = body_of(steel, 1e-5);
        s.first.normal_velocity = -5.0;
        s.first.tangential_velocity = 5.0 * std::tan(theta);
        s.friction = 0.3;
        break;
    case 6:
    case 8:
        s.first = body_of(aluminium, 0.1);
        s.first.normal_velocity = -0.2;
        s.first.spin = -0.2 * std::tan(theta) / s.first.radius; // u0 = -R omega > 0
        s.friction = 0.4;
        s.restitution = 0.5;
        if (s.test == 8) {
            s.on_wall = false;
            s.second = body_of(test8_partner, 0.5);
        }
        break;
    case 7:
        s.on_wall = false;
        s.first = body_of(aluminium, 0.1);
        s.second = body_of(aluminium, 0.1);
        s.first.normal_velocity = -0.2;
        s.second.normal_velocity = 0.2;
        s.first.spin = 0.2 / s.first.radius * std::tan(theta);
        s.second.spin = (p.choice("test7_spins") == "same" ? 1.0 : -1.0) * s.first.spin;
        s.friction = 0.4;
        s.restitution = 0.5;
        break;
    default:
        p.reject("test", "1 ... 8");
    }
    if (s.test >= 4 && s.test != 7 && !(std::tan(theta) <= 1e3))
        p.reject("incident_angle", "(0, 89.94] deg", "tan(angle) > 1e3 makes u0 >> V");

    // The paper's contact: classical Hertz-Mindlin.
    const ImpactBody &a = s.first, &b = s.second;
    double compliance = (1.0 - a.poisson_ratio * a.poisson_ratio) / a.young_modulus;
    double shear_compliance = (2.0 - a.poisson_ratio) / shear_modulus_of(a);
    double inverse_radius = 1.0 / a.radius, inverse_mass = 1.0 / a.mass;
    double inverse_kappa_mass = 1.0 / (solid_sphere_kappa * a.mass);
    if (!s.on_wall) {
        compliance += (1.0 - b.poisson_ratio * b.poisson_ratio) / b.young_modulus;
        shear_compliance += (2.0 - b.poisson_ratio) / shear_modulus_of(b);
        inverse_radius += 1.0 / b.radius;
        inverse_mass += 1.0 / b.mass;
        inverse_kappa_mass += 1.0 / (solid_sphere_kappa * b.mass);
    }
    s.effective_modulus = 1.0 / compliance;
    s.effective_shear_modulus = 1.0 / shear_compliance;
    s.effective_radius = 1.0 / inverse_radius;
    s.effective_mass = 1.0 / inverse_mass;
    s.effective_inertia_factor = 1.0 / (s.effective_mass * inverse_kappa_mass);
    s.hertz_stiffness = 4.0 / 3.0 * s.effective_modulus * std::sqrt(s.effective_radius);
    s.mindlin_stiffness = 8.0 * s.effective_shear_modulus * std::sqrt(s.effective_radius);
    // The kernel's constants (the mapping of the case card).
    const double pfc_radius = s.on_wall ? a.radius : dem::hertz_radius_pfc(a.radius, b.radius);
    s.kernel_poisson_ratio = a.poisson_ratio;
    s.kernel_shear_modulus =
        3.0 * (1.0 - a.poisson_ratio) * s.hertz_stiffness / (2.0 * std::sqrt(2.0 * pfc_radius));
    s.damping_ratio = s.restitution < 1.0 ? viscous_damping_ratio_for(s.restitution) : 0.0;

    s.approach_speed = b.normal_velocity - a.normal_velocity;
    s.incident_slip = a.tangential_velocity - b.tangential_velocity - a.radius * a.spin -
                      (s.on_wall ? 0.0 : b.radius * b.spin);
    // Hertz's impact theory (DESIGN §9): delta_max = (15 m* V^2/(16 E* sqrt(R*)))^{2/5},
    // t_c = 2.943275 delta_max / V.
    const double V = s.approach_speed;
    const double delta_max =
        std::pow(15.0 * s.effective_mass * V * V /
                     (16.0 * s.effective_modulus * std::sqrt(s.effective_radius)),
                 0.4);
    s.contact_duration_elastic = 2.943275 * delta_max / V;
    s.dt = s.contact_duration_elastic / p.number("steps_per_contact");
    require_positive(p, "the time step T_c / steps_per_contact", s.dt, "s",
                     {"test", "steps_per_contact"});
    return s;
}

double impact_benchmark_abscissa(const ImpactBenchmarkSetup& s) {
    switch (s.test) {
    case 4:
        return s.incident_angle * 180.0 / M_PI;
    case 5:
        return s.incident_slip / (s.friction * s.approach_speed);
    case 6:
    case 8:
        return 3.5 * s.friction * (1.0 + s.restitution) * s.approach_speed / s.incident_slip;
    case 7:
        return s.first.spin;
    default:
        return 0.0;
    }
}

namespace {

CaseResult to_case_result(const std::string& engine, const ImpactBenchmarkSetup& s,
                          const ImpactBenchmarkMeasurement& m) {
    CaseResult r;
    r.engine = engine;
    r.output("restitution", m.restitution);
    r.output("contact_duration", m.contact_duration);
    r.output("max_overlap", m.max_overlap);
    r.output("max_normal_force", m.max_normal_force);
    r.output("tangential_velocity", m.tangential_velocity);
    r.output("spin", m.spin);
    r.output("second_tangential_velocity", m.second_tangential_velocity);
    r.output("second_spin", m.second_spin);
    r.output("rebound_slip", m.rebound_slip);
    r.output("tangential_restitution", m.tangential_restitution);
    r.output("contact_tangential_restitution", m.contact_tangential_restitution);
    r.output("local_rebound_angle", m.local_rebound_angle);
    r.output("abscissa",
             s.test >= 4 ? std::optional<double>(impact_benchmark_abscissa(s)) : std::nullopt);
    r.wall_seconds = m.wall_seconds;
    return r;
}

} // namespace

CaseInfo impact_benchmark_case_info() {
    CaseInfo info;
    info.parameters = impact_benchmark_parameters;
    info.run = [](const Parameters& p, const RunOptions&) {
        const ImpactBenchmarkSetup s = impact_benchmark_setup(p);
        const ImpactBenchmarkMeasurement m = run_impact_benchmark_dem(s);
        CaseResult r = to_case_result("dem", s, m);
        r.output("time_step", s.dt);
        r.output("steps", double(m.steps));
        r.output("kernel_shear_modulus", s.kernel_shear_modulus);
        r.output("damping_ratio", s.damping_ratio);
        r.notes.push_back("the kernel's G_k and nu_k make its PFC-form contact the paper's "
                          "classical Hertz-Mindlin one (case card)");
        return r;
    };
    info.oracle = [](const Parameters& p) {
        const ImpactBenchmarkSetup s = impact_benchmark_setup(p);
        CaseResult r = to_case_result("oracle", s, run_impact_benchmark_oracle(s));
        r.output("time_step", std::nullopt);
        r.output("steps", std::nullopt);
        r.output("kernel_shear_modulus", s.kernel_shear_modulus);
        r.output("damping_ratio", s.damping_ratio);
        r.notes.push_back("the contact ODE of the paper's Hertz-Mindlin law on the reduced "
                          "one-body problem (m*, R*, kappa*), CVODE rtol 1e-11");
        return r;
    };
    return info;
}

} // namespace demefg::cases
