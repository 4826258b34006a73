// LIGGGHTS restitution configurations and their oracles: see liggghts_restitution.hpp.
#include "cases/crosscode/liggghts_restitution.hpp"

#include "cases/framework/study.hpp"

#include "oracles/contact/restitution_closed_form.hpp"

#include <cmath>
#include <numbers>

namespace demefg::cases::crosscode {

namespace {

std::string number(double x) {
    return fmt(x, "%.17g");
}

/// The documented effective quantities of one contact.
struct LiggghtsScales {
    double mass;             ///< m* [kg]
    double radius;           ///< R* [m]
    double modulus;          ///< Y* [Pa]
    double stiffness;        ///< hooke k_n [N/m]; hertz k_H = 4/3 Y* sqrt(R*) [N/m^1.5]
    double contact_duration; ///< undamped t_c0 [s]
};

LiggghtsScales liggghts_scales(const LiggghtsConfiguration& c) {
    const Bead& b = c.bead;
    const bool wall = c.geometry == Geometry::sphere_on_wall;
    const double m = wall ? bead_mass(b) : bead_mass(b) / 2.0;
    const double R = wall ? b.radius : b.radius / 2.0;
    // the wall is of the particles' material (primitive type 1)
    const double Y = b.youngs_modulus / (2.0 * (1.0 - b.poisson_ratio * b.poisson_ratio));
    const double V = b.impact_speed;
    if (c.option.model == "hooke") {
        const double k = 16.0 / 15.0 * std::sqrt(R) * Y *
                         std::pow(15.0 * m * V * V / (16.0 * std::sqrt(R) * Y), 0.2);
        return {m, R, Y, k, std::numbers::pi * std::sqrt(m / k)};
    }
    const double k_H = 4.0 / 3.0 * Y * std::sqrt(R);
    return {m, R, Y, k_H, oracle::hertz_impact(Y, R, m, V).contact_duration};
}

} // namespace

std::string LiggghtsOption::name() const {
    return "gran model " + model + (limit_force ? " limitForce on" : "");
}

std::vector<LiggghtsOption> liggghts_options() {
    return {{"hooke", false}, {"hooke", true}, {"hertz", false}, {"hertz", true}};
}

OracleAnswer liggghts_oracle(const LiggghtsConfiguration& c) {
    const LiggghtsScales s = liggghts_scales(c);
    const double e = c.restitution;
    const bool clipped = c.option.limit_force;
    OracleAnswer a;
    a.available = true;
    if (e == 1.0) {
        a.restitution = 1.0;
        a.law = "elastic: no dashpot";
        return a;
    }
    const double log_e = std::log(e);
    const double beta = log_e / std::sqrt(log_e * log_e + std::numbers::pi * std::numbers::pi);
    if (c.option.model == "hooke") {
        const double gamma_n =
            std::sqrt(4.0 * s.mass * s.stiffness / (1.0 + std::pow(std::numbers::pi / log_e, 2)));
        const double zeta = gamma_n / (2.0 * std::sqrt(s.mass * s.stiffness));
        a.restitution = clipped ? oracle::linear_no_tension_restitution(zeta)
                                : oracle::kawaguchi_restitution(zeta);
        a.law = std::string(clipped ? "Schwager-Poeschel" : "Kawaguchi") +
                ", zeta = " + fmt(zeta, "%.4g");
        return a;
    }
    // gamma_n = -2 sqrt(5/6) beta sqrt(S_n m*), S_n = 2 Y* sqrt(R*) delta^1/2: per delta^1/4
    const double gamma_per_quarter_power =
        -2.0 * std::sqrt(5.0 / 6.0) * beta *
        std::sqrt(2.0 * s.modulus * std::sqrt(s.radius) * s.mass);
    const double alpha = gamma_per_quarter_power / std::sqrt(s.mass * s.stiffness);
    a.restitution = clipped ? oracle::hertz_no_tension_restitution(alpha)
                            : oracle::antypov_elliott_restitution(alpha);
    a.law = std::string(clipped ? "Hertz no-tension (AE map)" : "Antypov-Elliott") +
            ", alpha = " + fmt(alpha, "%.4g");
    return a;
}

LammpsDeck liggghts_deck(const LiggghtsConfiguration& c, double dt, double run_time) {
    const Bead& b = c.bead;
    const bool wall = c.geometry == Geometry::sphere_on_wall;
    const double extent = box_extent(b, run_time);
    const long steps = std::lround(std::ceil(run_time / dt));
    const std::string limit = c.option.limit_force ? " limitForce on" : "";
    const std::string model = "model " + c.option.model + " tangential no_history";
    std::string d = "atom_style granular\natom_modify map array\nboundary f f f\nnewton off\n"
                    "communicate single vel yes\nunits si\n";
    d += "region box block " + number(-extent) + " " + number(extent) + " " + number(-extent) +
         " " + number(extent) + " " + number(wall ? -b.radius : -extent) + " " + number(extent) +
         " units box\ncreate_box 1 box\nneighbor 0.001 bin\nneigh_modify delay 0\n";
    d += "fix m1 all property/global youngsModulus peratomtype " + number(b.youngs_modulus) + "\n";
    d += "fix m2 all property/global poissonsRatio peratomtype " + number(b.poisson_ratio) + "\n";
    d += "fix m3 all property/global coefficientRestitution peratomtypepair 1 " +
         number(c.restitution) + "\n";
    d += "fix m4 all property/global coefficientFriction peratomtypepair 1 0\n";
    d +=
        "fix m5 all property/global characteristicVelocity scalar " + number(b.impact_speed) + "\n";
    d += "pair_style gran " + model + limit + "\npair_coeff * *\n";
    if (wall)
        d += "fix wall all wall/gran " + model + " primitive type 1 zplane 0.0" + limit + "\n";
    d += bead_commands(c.geometry, b, 0.5 * b.impact_speed * dt);
    d += "fix integrate all nve/sphere\ntimestep " + number(dt) + "\nrun " + std::to_string(steps) +
         "\n";
    d += rebound_print_command(c.geometry);
    return {c.option.name() + " " + geometry_name(c.geometry) + " e " + fmt(c.restitution) +
                " dt " + fmt(dt),
            d};
}

Comparison liggghts_comparison(const LiggghtsConfiguration& c) {
    Comparison cmp;
    cmp.option = c.option.name();
    cmp.geometry = c.geometry;
    cmp.level = c.restitution;
    cmp.bead = c.bead;
    try {
        cmp.oracle = liggghts_oracle(c);
    } catch (const std::exception& e) {
        cmp.oracle_failure = e.what();
    }
    set_run_length(cmp, liggghts_scales(c).contact_duration);
    return cmp;
}

} // namespace demefg::cases::crosscode
