// Yade restitution configurations and their oracles: see yade_restitution.hpp.
#include "cases/crosscode/yade_restitution.hpp"

#include "cases/framework/study.hpp"

#include "oracles/contact/inverse_restitution.hpp"
#include "oracles/contact/restitution_closed_form.hpp"

#include <cmath>
#include <numbers>

namespace demefg::cases::crosscode {

namespace {

std::string number(double x) {
    return fmt(x, "%.17g");
}

/// m*: half the sphere's mass for two equal spheres, its mass on a fixed wall [kg].
double effective_mass(const YadeConfiguration& c) {
    const double m = bead_mass(c.bead);
    return c.geometry == Geometry::sphere_on_wall ? m : m / 2.0;
}

/// The documented spring [N/m]: the bead's hooke_stiffness as kn (and the one behind tc), or
/// for (young, poisson, en) kn_x = E d, K_n = 2 kn_1 kn_2/(kn_1 + kn_2) = E d.
double reference_stiffness(const YadeConfiguration& c) {
    return c.input == YadeInput::modulus_restitution ? c.bead.youngs_modulus * 2.0 * c.bead.radius
                                                     : c.bead.hooke_stiffness;
}

/// The undamped contact duration at the reference stiffness, pi sqrt(m*/k) [s]; the tc
/// ViscElMat is given.
double reference_contact_duration(const YadeConfiguration& c) {
    return std::numbers::pi * std::sqrt(effective_mass(c) / reference_stiffness(c));
}

/// The zeta at which the clipped linear contact gives e (Schwager & Poeschel 2007, inverted by
/// Brent's method): the damping (young, poisson, en) asks Yade for.
double no_tension_damping_ratio(double e) {
    constexpr double zeta_max = 50.0; // e(50) ~ 1e-3: far below the e of the study
    return oracle::damping_ratio_for_restitution(oracle::linear_no_tension_restitution, e, 0.0,
                                                 zeta_max);
}

/// A reading of the documentation: zeta = `zeta_factor` times the documented one, the force
/// clipped at zero or not.
struct YadeReading {
    std::string formula;
    double zeta_factor;
    bool clipped;
};

std::vector<YadeReading> alternative_readings(const YadeConfiguration& c) {
    const double half = std::sqrt(0.5); // zeta of K_n, C_n both halved, or of m* halved
    const YadeReading clipped = {"the documented K_n, C_n with the force clipped at >= 0", 1.0,
                                 true};
    const bool wall = c.geometry == Geometry::sphere_on_wall;
    switch (c.input) {
    case YadeInput::stiffness_damping:
        return {{"K_n = kn/2, C_n = cn/2 (A = a_1 a_2/(a_1 + a_2), series springs, issue 85) "
                 "with the force clipped at >= 0",
                 half, true},
                {"K_n = kn/2, C_n = cn/2 (A = a_1 a_2/(a_1 + a_2)) with tension", half, false},
                clipped};
    case YadeInput::time_restitution:
        if (!wall) return {clipped};
        return {{"m* = m/2 in Pournin's formulas (the fixed wall's mass 0 replaced by the "
                 "sphere's m, reduced mass m m/(m + m)) with the force clipped at >= 0",
                 half, true},
                {"m* = m/2 in Pournin's formulas with tension", half, false},
                clipped};
    case YadeInput::modulus_restitution:
        if (!wall) return {};
        return {{"C_n solved for en with m* = m/2 (the fixed wall's mass 0 replaced by the "
                 "sphere's m), the force clipped at >= 0",
                 half, true}};
    }
    return {};
}

/// The linear spring-dashpot's e at zeta, with tension (Kawaguchi) or clipped (Schwager &
/// Poeschel), as an oracle answer.
OracleAnswer linear_answer(double zeta, bool clipped) {
    OracleAnswer a;
    a.available = true;
    if (zeta == 0.0) {
        a.restitution = 1.0;
        a.law = "elastic: no dashpot";
        return a;
    }
    a.restitution =
        clipped ? oracle::linear_no_tension_restitution(zeta) : oracle::kawaguchi_restitution(zeta);
    a.law =
        std::string(clipped ? "Schwager-Poeschel" : "Kawaguchi") + ", zeta = " + fmt(zeta, "%.4g");
    return a;
}

/// The documented zeta = C_n / (2 sqrt(m* K_n)).
double documented_damping_ratio(const YadeConfiguration& c) {
    const YadeContact k = documented_contact(c);
    return k.dashpot / (2.0 * std::sqrt(k.effective_mass * k.stiffness));
}

} // namespace

const char* yade_input_name(YadeInput input) {
    switch (input) {
    case YadeInput::stiffness_damping:
        return "ViscElMat kn, cn";
    case YadeInput::time_restitution:
        return "ViscElMat tc, en";
    case YadeInput::modulus_restitution:
        break;
    }
    return "ViscElMat young, poisson, en";
}

YadeContact documented_contact(const YadeConfiguration& c) {
    const double m = effective_mass(c);
    if (c.input == YadeInput::stiffness_damping) {
        // A = 2 a_1 a_2/(a_1 + a_2) of one material: K_n = kn, C_n = cn
        const YadeMaterialInput in = yade_material_input(c);
        return {in.first, in.second, m};
    }
    if (c.input == YadeInput::modulus_restitution) {
        // K_n = E d; C_n such that the clipped contact gives en
        const double k = reference_stiffness(c);
        return {k, 2.0 * no_tension_damping_ratio(c.restitution) * std::sqrt(m * k), m};
    }
    // Pournin et al. (2001): the full-tension linear contact of duration tc and restitution en
    const double tc = reference_contact_duration(c), log_e = std::log(c.restitution);
    return {m * (std::numbers::pi * std::numbers::pi + log_e * log_e) / (tc * tc),
            -2.0 * m * log_e / tc, m};
}

YadeMaterialInput yade_material_input(const YadeConfiguration& c) {
    if (c.input == YadeInput::time_restitution)
        return {reference_contact_duration(c), c.restitution};
    if (c.input == YadeInput::modulus_restitution) return {c.bead.youngs_modulus, c.restitution};
    const double k = c.bead.hooke_stiffness;
    const double zeta = oracle::kawaguchi_damping_ratio(c.restitution);
    return {k, 2.0 * zeta * std::sqrt(effective_mass(c) * k)};
}

OracleAnswer yade_oracle(const YadeConfiguration& c) {
    return linear_answer(documented_damping_ratio(c), c.input == YadeInput::modulus_restitution);
}

std::pair<std::string, OracleAnswer>
contact_reading(const YadeConfiguration& c, double contact_stiffness, double contact_dashpot) {
    const double zeta = contact_dashpot / (2.0 * std::sqrt(effective_mass(c) * contact_stiffness));
    return {"the K_n, C_n Yade's contact holds (zeta = " + fmt(zeta, "%.5g") + ", documented " +
                fmt(documented_damping_ratio(c), "%.5g") + ") with the force clipped at >= 0",
            linear_answer(zeta, true)};
}

YadeScript yade_script(const YadeConfiguration& c, double dt, double run_time) {
    const Bead& b = c.bead;
    const bool wall = c.geometry == Geometry::sphere_on_wall;
    const long steps = std::lround(std::ceil(run_time / dt));
    const double gap = 0.5 * b.impact_speed * dt;
    const YadeMaterialInput in = yade_material_input(c);
    const std::string R = number(b.radius), V = number(b.impact_speed);
    std::string p = "material = O.materials.append(ViscElMat(";
    switch (c.input) {
    case YadeInput::stiffness_damping:
        p += "kn=" + number(in.first) + ", cn=" + number(in.second) + ", ks=0, cs=0";
        break;
    case YadeInput::time_restitution:
        p += "tc=" + number(in.first) + ", en=" + number(in.second) + ", et=1";
        break;
    case YadeInput::modulus_restitution:
        p += "young=" + number(in.first) + ", poisson=" + number(b.poisson_ratio) +
             ", en=" + number(in.second) + ", et=1";
        break;
    }
    p += ", frictionAngle=0, density=" + number(b.density) + "))\n";
    if (wall) {
        p += "O.bodies.append(utils.wall(0.0, axis=2, material=material))\n";
        p += "s1 = O.bodies.append(utils.sphere((0, 0, " + number(b.radius + gap) + "), " + R +
             ", material=material))\n";
        p += "O.bodies[s1].state.vel = Vector3(0, 0, -" + V + ")\n";
    } else {
        p += "s1 = O.bodies.append(utils.sphere((0, 0, " + number(-(b.radius + gap / 2)) + "), " +
             R + ", material=material))\n";
        p += "s2 = O.bodies.append(utils.sphere((0, 0, " + number(b.radius + gap / 2) + "), " + R +
             ", material=material))\n";
        p += "O.bodies[s1].state.vel = Vector3(0, 0, " + number(b.impact_speed / 2) + ")\n";
        p += "O.bodies[s2].state.vel = Vector3(0, 0, " + number(-b.impact_speed / 2) + ")\n";
    }
    p += "O.engines = [ForceResetter(),\n"
         "    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb()]),\n"
         "    InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom()],\n"
         "                    [Ip2_ViscElMat_ViscElMat_ViscElPhys()],\n"
         "                    [Law2_ScGeom_ViscElPhys_Basic()]),\n"
         "    NewtonIntegrator(damping=0, gravity=(0, 0, 0))]\n";
    p += "O.dt = " + number(dt) + "\n";
    // A few steps in, the contact exists: its ViscElPhys holds the K_n and C_n Yade uses.
    p += "steps = " + std::to_string(steps) + "\nprobe = min(3, steps)\nO.run(probe, True)\n";
    p += "for i in O.interactions:\n"
         "    if i.isReal:\n"
         "        result['contact_kn'] = i.phys.kn\n"
         "        result['contact_cn'] = i.phys.cn\n";
    p += "O.run(steps - probe, True)\n";
    p += "result['v1'] = O.bodies[s1].state.vel[2]\nresult['z1'] = O.bodies[s1].state.pos[2]\n";
    if (!wall)
        p += "result['v2'] = O.bodies[s2].state.vel[2]\n"
             "result['z2'] = O.bodies[s2].state.pos[2]\n";
    return {std::string(yade_input_name(c.input)) + " " + geometry_name(c.geometry) + " e " +
                fmt(c.restitution) + " dt " + fmt(dt),
            p};
}

Comparison yade_comparison(const YadeConfiguration& c) {
    Comparison cmp;
    cmp.option = yade_input_name(c.input);
    cmp.geometry = c.geometry;
    cmp.bead = c.bead;
    try {
        cmp.level =
            c.input == YadeInput::stiffness_damping ? documented_damping_ratio(c) : c.restitution;
        cmp.oracle = yade_oracle(c);
        const double zeta = documented_damping_ratio(c);
        for (const YadeReading& r : alternative_readings(c))
            cmp.readings.emplace_back(r.formula, linear_answer(r.zeta_factor * zeta, r.clipped));
    } catch (const std::exception& e) {
        cmp.oracle_failure = e.what();
    }
    set_run_length(cmp, reference_contact_duration(c));
    return cmp;
}

} // namespace demefg::cases::crosscode
