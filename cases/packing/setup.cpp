// The packing case's parameters and their validation (the derived defaults, the stable step,
// the memory cap). The case card is cases/packing/case.cpp.
#include "cases/packing/case.hpp"

#include "cases/framework/study.hpp"

#include "dem/contact_parameters.hpp"
#include "dem/particles.hpp"
#include "dem/solver.hpp"
#include "dem/stability.hpp"

#include <algorithm>
#include <cmath>

namespace demefg::cases {

namespace {

// Thesis Table 3-1 (sand; walls) and chapter 3's box (60 x 60 mm, about 6,000 sand grains).
constexpr int default_count_3d = 6000, default_count_2d = 5000;      // grains
constexpr double default_width_3d = 0.060, default_width_2d = 0.270; // [m] at those counts
// A generous estimate of the memory a grain costs, used only to refuse a count that cannot
// fit before any work: bench_packing_scaling measures 0.9-1.0 kB per sphere (arrays, the two
// contact lists at the frictional model's 288-byte record, listed pairs, cell grid), and a
// denser pour grows the contact lists to about 3 records per grain.
constexpr double bytes_per_grain = 2048.0;
constexpr double memory_cap = 16.0 * 1024 * 1024 * 1024; // [bytes]

} // namespace

// The contacts' stiffnesses as the kernel's mixing rule forms them (dem::series_stiffness, thesis
// eq. 3.1-3.2), so the columns' overlaps, the stable step and the export use its values.
double PackingSetup::pair_normal_stiffness() const {
    return dem::series_stiffness(grain_normal_stiffness, grain_normal_stiffness);
}
double PackingSetup::wall_contact_normal_stiffness() const {
    return dem::series_stiffness(grain_normal_stiffness, wall_normal_stiffness);
}
double PackingSetup::pair_shear_stiffness() const {
    return dem::series_stiffness(grain_shear_stiffness, grain_shear_stiffness);
}
double PackingSetup::wall_contact_shear_stiffness() const {
    return dem::series_stiffness(grain_shear_stiffness, wall_shear_stiffness);
}
double PackingSetup::grain_mass(double radius) const {
    return dimension == 3 ? dem::particle_mass<3>(density, radius)
                          : dem::particle_mass<2>(density, radius, thickness);
}
double PackingSetup::mean_grain_mass() const {
    return grain_mass(0.5 * (radius_min + radius_max));
}

Parameters packing_parameters() {
    return Parameters(
        "packing",
        {
            choice("dimension", {"3", "2"}, "3", "3: spheres in a square box; 2: discs"),
            choice("start", {"lattice", "columns"}, "lattice",
                   "lattice: poured from a loose lattice and settled; columns: stacked in "
                   "static equilibrium (a settled scene at t = 0, for benchmarks)"),
            number("particles", "-", std::nullopt, closed(1.0, 1e8),
                   "grain count (default 6000 spheres, 5000 discs; capped by memory)"),
            number("box_width", "m", std::nullopt, positive(),
                   "box width L (default 0.06 m x sqrt(N/6000) in 3D, 0.27 m x N/5000 in 2D: "
                   "the thesis bed height at any count)"),
            number("radius_min", "m", 1.2e-3, positive(), "smallest grain radius"),
            number("radius_max", "m", 1.3e-3, positive(),
                   "largest grain radius (radii uniform in [radius_min, radius_max])"),
            number("density", "kg/m^3", 2650.0, positive(), "grain density"),
            number("thickness", "m", 2.5e-3, positive(),
                   "2D: disc thickness (masses per it; the default is the mean diameter)")
                .when("dimension", {"2"}),
            number("gravity", "m/s^2", 9.81, non_negative(), "gravitational acceleration g"),
            number("normal_stiffness", "N/m", 5.9e7, positive(),
                   "grain k_n (per body, thesis eq. 3.1: a grain pair has k_n/2)"),
            number("shear_stiffness", "N/m", 5.9e7, positive(),
                   "grain k_s (per body, thesis eq. 3.2)")
                .when("tangential", {"linear_history"}),
            number("wall_normal_stiffness", "N/m", 1e8, positive(), "wall k_n (per body)"),
            number("wall_shear_stiffness", "N/m", 1e8, positive(), "wall k_s (per body)")
                .when("tangential", {"linear_history"}),
            choice("tangential", {"linear_history", "none"}, "linear_history",
                   "shear spring with Coulomb slider, or frictionless"),
            number("friction", "-", 0.55, non_negative(), "grain friction mu")
                .when("tangential", {"linear_history"}),
            number("wall_friction", "-", 0.2, non_negative(),
                   "wall friction (a contact takes the smaller mu)")
                .when("tangential", {"linear_history"}),
            choice("damping", {"viscous", "mass_velocity"}, "viscous",
                   "viscous: c = 2 zeta sqrt(m_c k) on every contact (PFC); mass_velocity: "
                   "c = gamma_n m_c, gamma_n = 2 zeta sqrt(k/m_c) at the mean grains (LAMMPS "
                   "gran/hooke)"),
            number("damping_ratio", "-", 0.7, half_open(0.0, 1.0),
                   "critical damping ratio zeta of the normal dashpot"),
            number("time_step", "s", std::nullopt, positive(),
                   "dt (default: dt_fraction of the critical step)"),
            number("dt_fraction", "-", 0.2, Range{0.0, 1.0, false, false},
                   "dt as a fraction of the critical step of the lightest pair and wall contact")
                .unless("time_step"),
            number("duration", "s", std::nullopt, positive(),
                   "simulated time (default: lattice 3 x the free fall of its top plus "
                   "0.05 s; columns 1000 steps)"),
            number("seed", "-", 1.0, closed(0.0, 4294967295.0), "radii and lattice jitter"),
        });
}

PackingSetup packing_setup(const Parameters& p) {
    PackingSetup s;
    s.dimension = p.choice("dimension") == "2" ? 2 : 3;
    s.start = p.choice("start") == "columns" ? PackingStart::columns : PackingStart::lattice;
    const double count = p.optional_number("particles")
                             .value_or(s.dimension == 3 ? default_count_3d : default_count_2d);
    if (count != std::floor(count)) p.reject("particles", "whole numbers in [1, 1e8]");
    s.particles = int(count);
    if (double(s.particles) * bytes_per_grain > memory_cap)
        throw UsageError("particles = " + p.text("particles") + " needs about " +
                         fmt(double(s.particles) * bytes_per_grain / 1073741824.0) +
                         " GiB, above the cap of 16 GiB (at most " +
                         fmt(std::floor(memory_cap / bytes_per_grain)) + " grains)");
    s.box_width =
        p.optional_number("box_width")
            .value_or(s.dimension == 3 ? default_width_3d * std::sqrt(count / default_count_3d)
                                       : default_width_2d * count / default_count_2d);
    s.radius_min = p.number("radius_min");
    s.radius_max = p.number("radius_max");
    if (!(s.radius_max >= s.radius_min))
        p.reject("radius_max", "[radius_min = " + p.text("radius_min") + ", inf)");
    s.density = p.number("density");
    s.thickness = s.dimension == 2 ? p.number("thickness") : 1.0;
    s.gravity = p.number("gravity");
    s.grain_normal_stiffness = p.number("normal_stiffness");
    s.wall_normal_stiffness = p.number("wall_normal_stiffness");
    s.tangential = p.choice("tangential");
    if (s.tangential == "linear_history") {
        s.grain_shear_stiffness = p.number("shear_stiffness");
        s.wall_shear_stiffness = p.number("wall_shear_stiffness");
        s.friction = p.number("friction");
        s.wall_friction = p.number("wall_friction");
    }
    s.damping = p.choice("damping");
    s.damping_ratio = p.number("damping_ratio");
    s.seed = (unsigned long long)p.number("seed");
    if (p.number("seed") != std::floor(p.number("seed")))
        p.reject("seed", "whole numbers in [0, 4294967295]");

    // The lightest grain decides the step: its pair with an equal grain (m_c = m/2, k_n/2) and
    // its wall contact (m_c = m); the shear spring on (2/7) m_c (1/3 for a disc).
    const double m_light = s.grain_mass(s.radius_min);
    require_on_scale(p, "the lightest grain's mass", m_light, "kg",
                     {"radius_min", "density", "thickness"});
    const double m_mean = s.mean_grain_mass();
    s.grain_gamma = 2.0 * s.damping_ratio * std::sqrt(s.pair_normal_stiffness() / (0.5 * m_mean));
    s.wall_gamma = 2.0 * s.damping_ratio * std::sqrt(s.wall_contact_normal_stiffness() / m_mean);
    if (s.damping == "mass_velocity" && !(2.0 * s.wall_gamma >= s.grain_gamma))
        p.reject("wall_normal_stiffness",
                 "values with a grain-wall gamma_n >= half the "
                 "grain pair's",
                 "the wall material's gamma_n (twice the contact's less the grain's) would be "
                 "negative");
    const double factor =
        s.dimension == 3 ? dem::tangential_mass_factor<3>() : dem::tangential_mass_factor<2>();
    auto normal_limit = [&](double k, double m_c, double gamma) {
        const double c =
            s.damping == "viscous" ? 2.0 * s.damping_ratio * std::sqrt(m_c * k) : gamma * m_c;
        return dem::critical_time_step(k, c, m_c);
    };
    s.stable_dt = std::min(normal_limit(s.pair_normal_stiffness(), 0.5 * m_light, s.grain_gamma),
                           normal_limit(s.wall_contact_normal_stiffness(), m_light, s.wall_gamma));
    if (s.tangential == "linear_history")
        s.stable_dt = std::min(
            {s.stable_dt,
             dem::critical_time_step(s.pair_shear_stiffness(), 0.0, factor * 0.5 * m_light),
             dem::critical_time_step(s.wall_contact_shear_stiffness(), 0.0, factor * m_light)});
    require_positive(p, "the critical time step", s.stable_dt, "s",
                     {"normal_stiffness", "radius_min", "density"});
    s.dt = p.optional_number("time_step").value_or(p.number("dt_fraction") * s.stable_dt);
    if (!(s.dt < s.stable_dt))
        p.reject(p.given("time_step") ? "time_step" : "dt_fraction",
                 p.given("time_step") ? "(0, " + format_number(s.stable_dt) + ") s" : "(0, 1)",
                 "dt = " + format_number(s.dt) + " s is not below the stable limit " +
                     format_number(s.stable_dt) + " s");

    // The box must hold one layer: at least one lattice site (column) across.
    const double pitch = 2.2 * s.radius_max;
    if (!(s.box_width >= pitch)) {
        if (p.given("box_width"))
            p.reject("box_width", "[" + format_number(pitch) + ", inf) m",
                     "the box must be at least one lattice site (2.2 radius_max) wide");
        throw UsageError("particles = " + p.text("particles") + " gives the box width " +
                         format_number(s.box_width) + " m, below one lattice site (2.2 " +
                         "radius_max = " + format_number(pitch) +
                         " m): give box_width, or more particles");
    }
    // At most 1e4 lattice sites across (3D: 1e8 per layer, an int; a wider box holds any
    // count of this case in one layer).
    if (!(s.box_width <= 1e4 * pitch)) {
        if (p.given("box_width"))
            p.reject("box_width",
                     "[" + format_number(pitch) + ", " + format_number(1e4 * pitch) + "] m",
                     "at most 1e4 grains (2.2 radius_max) across");
        throw UsageError("particles = " + p.text("particles") + " gives the box width " +
                         format_number(s.box_width) + " m, above 1e4 lattice sites (2.2 " +
                         "radius_max) across: give box_width, or fewer particles");
    }
    const double per_row = std::floor(s.box_width / pitch);
    const double layers = std::ceil(count / (s.dimension == 3 ? per_row * per_row : per_row));
    const double top = layers * pitch;
    if (p.given("duration")) {
        s.duration = p.number("duration");
    } else if (s.start == PackingStart::lattice) {
        s.duration = s.gravity > 0 ? 3.0 * std::sqrt(2.0 * top / s.gravity) + 0.05 : 0.05;
    } else {
        s.duration = 1000.0 * s.dt;
    }
    const double steps = std::ceil(s.duration / s.dt - 1e-9);
    if (!(steps <= 1e12))
        throw UsageError("parameters duration = " + fmt(s.duration) + " s and time step " +
                         fmt(s.dt) + " s make " + fmt(steps) + " steps, above 1e12");
    s.steps = long(steps);
    return s;
}

} // namespace demefg::cases
