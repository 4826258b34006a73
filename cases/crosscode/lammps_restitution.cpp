// LAMMPS restitution configurations and their oracles: see lammps_restitution.hpp.
#include "cases/crosscode/lammps_restitution.hpp"

#include "cases/framework/study.hpp"

#include "oracles/contact/contact_ode.hpp"
#include "oracles/contact/restitution_closed_form.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace demefg::cases::crosscode {

namespace {

/// Tsuji et al. (1992)'s fit of alpha against e, as pair_granular.rst prints it.
double tsuji_alpha_polynomial(double e) {
    return 1.2728 - 4.2783 * e + 11.087 * e * e - 22.348 * std::pow(e, 3) +
           27.467 * std::pow(e, 4) - 18.022 * std::pow(e, 5) + 4.8218 * std::pow(e, 6);
}

/// E_eff of one material against itself [Pa]: documented, (2 (1 - nu^2) / E)^-1
/// (pair_granular.rst mixing rule; fix_wall_gran.rst's note applies it to a wall).
double same_material_effective_modulus(const Bead& b, ModulusReading reading) {
    const double E = b.youngs_modulus, nu = b.poisson_ratio;
    switch (reading) {
    case ModulusReading::one_minus_nu:
        return E / (2.0 * (1.0 - nu));
    case ModulusReading::rigid_wall:
        return E / (1.0 - nu * nu);
    case ModulusReading::documented:
        break;
    }
    return E / (2.0 * (1.0 - nu * nu));
}

std::string number(double x) {
    return fmt(x, "%.17g");
}

/// The dashpot the documentation states, c(delta) = coefficient * delta^exponent [N s/m]
/// (exponent 0, 1/4 or 1/2).
struct DocumentedDashpot {
    double coefficient;
    double exponent;
};

DocumentedDashpot documented_dashpot(const Configuration& c, const ContactScales& s) {
    const LammpsOption& o = c.option;
    const double m = s.effective_mass, R = s.effective_radius;
    const double d = lammps_damping_coefficient(c);
    if (o.style == "gran/hooke") return {m * d, 0.0}; // m_eff gamma_n
    if (o.style == "gran/hertz/history")
        return {m * d * std::sqrt(R), 0.5};                // sqrt(R delta) m_eff gamma_n
    if (o.damping == "velocity") return {d, 0.0};          // eta_n0
    if (o.damping == "mass_velocity") return {d * m, 0.0}; // eta_n0 m_eff
    if (o.damping == "viscoelastic") return {d * m * std::sqrt(R), 0.5}; // eta_n0 a m_eff
    // tsuji: alpha (m_eff k_n)^1/2, k_n the secant stiffness: k (linear), k_H delta^1/2 (Hertz)
    const double alpha = tsuji_alpha_polynomial(d);
    return {alpha * std::sqrt(m * s.stiffness), o.law() == NormalLaw::hertz ? 0.25 : 0.0};
}

/// The reference dashpot of a damping level zeta: 2 zeta sqrt(m_eff k_ref) [N s/m], k_ref = k
/// (linear) or 3/2 k_H delta_0^1/2 (Hertz, tangent at the undamped peak).
double reference_dashpot(const Configuration& c, const ContactScales& s) {
    const double k_ref = c.option.law() == NormalLaw::linear
                             ? s.stiffness
                             : 1.5 * s.stiffness * std::sqrt(s.peak_overlap);
    return 2.0 * c.level * std::sqrt(s.effective_mass * k_ref);
}

} // namespace

NormalLaw LammpsOption::law() const {
    return style == "gran/hooke" || normal == "hooke" ? NormalLaw::linear : NormalLaw::hertz;
}

std::string LammpsOption::name() const {
    std::string n = style == "granular" ? "granular " + normal + " damping " + damping : style;
    return limit_damping ? n + " limit_damping" : n;
}

std::vector<LammpsOption> restitution_options() {
    std::vector<LammpsOption> options;
    for (bool limit : {false, true}) {
        options.push_back({"gran/hooke", "", "", limit});
        options.push_back({"gran/hertz/history", "", "", limit});
    }
    for (const char* normal : {"hooke", "hertz", "hertz/material"})
        for (const char* damping : {"velocity", "mass_velocity", "viscoelastic", "tsuji"})
            for (bool limit : {false, true})
                options.push_back({"granular", normal, damping, limit});
    return options;
}

ContactScales contact_scales(const Configuration& c) {
    const Bead& b = c.bead;
    const bool wall = c.geometry == Geometry::sphere_on_wall;
    // fix_wall_gran.rst: m_eff = the particle's mass, R = its radius (a flat wall).
    const double m = wall ? bead_mass(b) : bead_mass(b) / 2.0;
    const double R = wall ? b.radius : b.radius / 2.0;
    const double V = b.impact_speed;
    if (c.option.law() == NormalLaw::linear) {
        const double k = b.hooke_stiffness;
        return {m, R, k, V * std::sqrt(m / k), std::numbers::pi * std::sqrt(m / k)};
    }
    const double k_H =
        c.option.normal == "hertz/material"
            ? 4.0 / 3.0 * same_material_effective_modulus(b, c.modulus) * std::sqrt(R)
            : b.hertz_stiffness * std::sqrt(R);
    // Hertz impact theory with k_H = 4/3 E* sqrt(R*): only the product matters (R* = 1 m).
    const oracle::HertzImpact impact = oracle::hertz_impact(0.75 * k_H, 1.0, m, V);
    return {m, R, k_H, impact.max_overlap, impact.contact_duration};
}

double lammps_damping_coefficient(const Configuration& c) {
    if (c.option.takes_restitution()) return c.level;
    // The coefficient written into the deck: from the documented reading, whichever reading
    // the oracle is then asked about.
    Configuration documented = c;
    documented.modulus = ModulusReading::documented;
    const ContactScales s = contact_scales(documented);
    const double c_ref = reference_dashpot(c, s);
    const double m = s.effective_mass;
    // The coefficient whose documented dashpot equals c_ref at the reference overlap.
    const double a_ref = std::sqrt(s.effective_radius * s.peak_overlap); // contact radius [m]
    const LammpsOption& o = c.option;
    if (o.style == "gran/hooke") return c_ref / m;
    if (o.style == "gran/hertz/history") return c_ref / (m * a_ref);
    if (o.damping == "velocity") return c_ref;
    if (o.damping == "mass_velocity") return c_ref / m;
    if (o.damping == "viscoelastic") return c_ref / (m * a_ref);
    throw std::logic_error("lammps_damping_coefficient: no dashpot for " + o.name());
}

std::vector<Reading> alternative_readings(const Configuration& c) {
    if (c.option.normal != "hertz/material") return {};
    Configuration one_minus_nu = c, rigid = c;
    one_minus_nu.modulus = ModulusReading::one_minus_nu;
    rigid.modulus = ModulusReading::rigid_wall;
    return {{"E_eff = E/(2(1-nu)), (1+nu) times the documented E/(2(1-nu^2))", one_minus_nu},
            {"E_eff = E/(1-nu^2), a rigid wall", rigid}};
}

OracleAnswer restitution_oracle(const Configuration& c) {
    const ContactScales s = contact_scales(c);
    const DocumentedDashpot dashpot = documented_dashpot(c, s);
    const bool clipped = c.option.limit_damping;
    OracleAnswer a;
    if (dashpot.coefficient == 0.0) { // any spring without a dashpot conserves energy
        a.available = true;
        a.restitution = 1.0;
        a.law = "elastic: no dashpot";
        return a;
    }
    if (c.option.law() == NormalLaw::linear) {
        if (dashpot.exponent != 0.0) {
            a.law = "none: a delta^1/2 dashpot on a linear spring";
            return a;
        }
        // c = 2 zeta sqrt(m_eff k)
        const double zeta = dashpot.coefficient / (2.0 * std::sqrt(s.effective_mass * s.stiffness));
        a.available = true;
        a.restitution = clipped ? oracle::linear_no_tension_restitution(zeta)
                                : oracle::kawaguchi_restitution(zeta);
        a.law = std::string(clipped ? "Schwager-Poeschel" : "Kawaguchi") +
                ", zeta = " + fmt(zeta, "%.4g");
        return a;
    }
    if (dashpot.exponent == 0.0) {
        // c delta_dot at every overlap on k_H delta^3/2: the contact ODE's constant dashpot
        // (integrated in t). Its tension c |v| outlasts the spring as delta -> 0, so the body
        // may never leave: the ODE then finds no end by 1e3 contact times (BodyAtRest).
        oracle::ContactOdeInput in;
        in.spring = oracle::OdeSpring::hertz;
        in.stiffness = s.stiffness;
        in.dashpot = oracle::OdeDashpot::constant;
        in.damping = dashpot.coefficient; // c [N s/m]
        in.tension = clipped ? oracle::OdeTension::no_tension : oracle::OdeTension::full;
        in.mass = s.effective_mass;
        in.impact_speed = c.bead.impact_speed;
        in.relative_tolerance = 1e-10;
        a.law = "contact ODE, constant dashpot c = " + fmt(in.damping, "%.4g") + " N s/m";
        try {
            a.restitution = oracle::solve_contact_ode(in).restitution_coefficient;
            a.available = true;
        } catch (const oracle::BodyAtRest&) {
            a.never_leaves = true;
            a.law += ": no end of contact by 1e3 contact times (the body stays)";
        } catch (const std::runtime_error& e) {
            // The creeping end (delta -> 0 as the spring fades under the dashpot) can hold a
            // root function at zero, which CVODE refuses: no answer, said so.
            a.law = "none: the contact ODE with a constant dashpot stops at the creeping end (" +
                    std::string(e.what()) + ")";
        }
        return a;
    }
    if (dashpot.exponent == 0.25) {
        // alpha sqrt(m k_H) delta^1/4 (Tsuji): Antypov & Elliott (2011)
        const double alpha = dashpot.coefficient / std::sqrt(s.effective_mass * s.stiffness);
        a.available = true;
        a.restitution = clipped ? oracle::hertz_no_tension_restitution(alpha)
                                : oracle::antypov_elliott_restitution(alpha);
        a.law = std::string(clipped ? "Hertz no-tension (AE map)" : "Antypov-Elliott") +
                ", alpha = " + fmt(alpha, "%.4g");
        return a;
    }
    // c = c0 delta^1/2 = beta k_H delta^1/2: the stiffness-proportional dashpot on the secant
    // stiffness, integrated by the contact ODE.
    oracle::ContactOdeInput in;
    in.spring = oracle::OdeSpring::hertz;
    in.stiffness = s.stiffness;
    in.dashpot = oracle::OdeDashpot::stiffness_proportional;
    in.dashpot_stiffness = oracle::OdeDashpotStiffness::secant;
    in.damping = dashpot.coefficient / s.stiffness; // beta [s]
    in.tension = clipped ? oracle::OdeTension::no_tension : oracle::OdeTension::full;
    in.mass = s.effective_mass;
    in.impact_speed = c.bead.impact_speed;
    in.relative_tolerance = 1e-10;
    a.available = true;
    a.restitution = oracle::solve_contact_ode(in).restitution_coefficient;
    a.law = "contact ODE, beta = " + fmt(in.damping, "%.4g") + " s";
    return a;
}

LammpsDeck restitution_deck(const Configuration& c, double dt, double run_time) {
    const Bead& b = c.bead;
    const bool wall = c.geometry == Geometry::sphere_on_wall;
    const double extent = box_extent(b, run_time);
    const long steps = std::lround(std::ceil(run_time / dt));
    const LammpsOption& o = c.option;
    const std::string limit = o.limit_damping ? " limit_damping" : "";
    const std::string damping = number(lammps_damping_coefficient(c));
    // Tangential stiffness, damping and friction zero: a purely normal contact.
    std::string model; // the normal model, its coefficients, tangential, damping
    if (o.style == "granular") {
        const std::string coefficients =
            o.normal == "hooke" ? number(b.hooke_stiffness) + " " + damping
            : o.normal == "hertz"
                ? number(b.hertz_stiffness) + " " + damping
                : number(b.youngs_modulus) + " " + damping + " " + number(b.poisson_ratio);
        model = o.normal + " " + coefficients + " tangential linear_nohistory 0 0 damping " +
                o.damping + limit;
    } else { // Kn Kt gamma_n gamma_t xmu dampflag
        const double k = o.style == "gran/hooke" ? b.hooke_stiffness : b.hertz_stiffness;
        model = number(k) + " 0 " + damping + " 0 0 0" + limit;
    }
    std::string d = "units si\natom_style sphere\natom_modify map array\ndimension 3\n"
                    "boundary f f f\n";
    d += "region box block " + number(-extent) + " " + number(extent) + " " + number(-extent) +
         " " + number(extent) + " " + number(wall ? -b.radius : -extent) + " " + number(extent) +
         " units box\ncreate_box 1 box\n";
    d += bead_commands(c.geometry, b, 0.5 * b.impact_speed * dt);
    d += "comm_modify vel yes\n";
    if (wall) {
        d += "pair_style none\nfix wall all wall/gran " +
             (o.style == "granular" ? "granular " + model : o.style.substr(5) + " " + model) +
             " zplane 0.0 NULL\n";
    } else if (o.style == "granular") {
        d += "pair_style granular\npair_coeff * * " + model + "\n";
    } else {
        d += "pair_style " + o.style + " " + model + "\npair_coeff * *\n";
    }
    d += "fix integrate all nve/sphere\ntimestep " + number(dt) + "\nthermo 0\nrun " +
         std::to_string(steps) + "\n";
    d += rebound_print_command(c.geometry);
    return {o.name() + " " + geometry_name(c.geometry) + " level " + fmt(c.level) + " dt " +
                fmt(dt),
            d};
}

Comparison lammps_comparison(const Configuration& c) {
    Comparison cmp;
    cmp.option = c.option.name();
    cmp.geometry = c.geometry;
    cmp.level = c.level;
    cmp.bead = c.bead;
    try {
        cmp.oracle = restitution_oracle(c);
        for (const Reading& r : alternative_readings(c))
            cmp.readings.emplace_back(r.formula, restitution_oracle(r.configuration));
        // (a reading the oracle cannot answer has available = false and explains nothing)
    } catch (const std::exception& e) {
        cmp.oracle_failure = e.what();
    }
    set_run_length(cmp, contact_scales(c).contact_duration);
    return cmp;
}

} // namespace demefg::cases::crosscode
