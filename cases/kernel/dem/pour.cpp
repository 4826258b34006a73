// The pour (see pour.hpp): its scene, its parameters from physical targets, and one run with
// the energy ledger on.
#include "cases/kernel/dem/pour.hpp"
#include "cases/framework/splitmix64.hpp"

#include "cases/framework/progress.hpp"
#include "cases/framework/study.hpp"

#include "dem/contact_model/contact_model.hpp"
#include "dem/solver.hpp"
#include "dem/stability.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

namespace demefg::cases {

namespace {

using PourModel = dem::ContactModel<dem::normal::Hooke, dem::damping::Viscous,
                                    dem::tangential::LinearHistory, dem::rolling::Epsd>;

constexpr double mean_radius = 1e-3;       // r [m]
constexpr double radius_spread = 0.1;      // radii r (1 + 0.1 u), u in [-1, 1)
constexpr double lattice_spacing = 2.4;    // a / r
constexpr double density = 2500.0;         // [kg/m^3]
constexpr double gravity = 9.81;           // [m/s^2]
constexpr double stirring_speed = 0.3;     // largest initial velocity component [m/s]
constexpr double reference_speed = 1.0;    // impact speed of the stiffness target [m/s]
constexpr double reference_overlap = 0.05; // its peak overlap on a wall, of r [-]
constexpr double shear_ratio = 2.0 / 7.0;  // k_t / k_n [-]
constexpr double friction = 0.5;           // mu [-]
constexpr double tangential_dashpot = 0.5; // eta_t / eta_n (LAMMPS xgammat) [-]
constexpr double rolling_friction = 0.1;   // mu_r [-]
constexpr double rolling_damping = 0.3;    // eta_r [-]
constexpr unsigned long long seed = 20250611ULL;

template <int D> double grain_mass(double radius) {
    return dem::particle_mass<D>(density, radius);
}

/// The per-grain normal stiffness k_n [N/m] (2D: per thickness) whose undamped contact of the
/// mean grain with a rigid wall at reference_speed peaks at the overlap reference_overlap r:
/// delta_max = V sqrt(m/k_n). A grain pair (series k_n/2 on m_c = m/2 for equal grains) peaks
/// at the same overlap for the same relative speed.
template <int D> double normal_stiffness() {
    const double ratio = reference_speed / (reference_overlap * mean_radius);
    return grain_mass<D>(mean_radius) * ratio * ratio;
}

template <int D> dem::Material pour_material() {
    dem::Material m;
    m.normal_stiffness = normal_stiffness<D>();
    m.shear_stiffness = shear_ratio * normal_stiffness<D>();
    m.friction = friction;
    m.tangential_damping = tangential_dashpot;
    m.rolling_friction = rolling_friction;
    m.rolling_damping = rolling_damping;
    m.damping_ratio = pour_damping_ratio;
    return m;
}

template <int D> double critical_step() {
    const double r = (1.0 - radius_spread) * mean_radius;
    const double m = grain_mass<D>(r), k = normal_stiffness<D>();
    // On a rigid wall the contact has the grain's k_n and m_c = m (dem/material.hpp).
    const double eta_n = 2.0 * pour_damping_ratio * std::sqrt(m * k);
    const double normal = dem::critical_time_step(k, eta_n, m);
    const double tangential = dem::critical_time_step(shear_ratio * k, tangential_dashpot * eta_n,
                                                      dem::tangential_mass_factor<D>() * m);
    // epsd on a wall: k_r = 2.25 k_n mu_r^2 r^2, C_r = eta_r 2 sqrt((I + m r^2) k_r), checked
    // on the grain's I (Solver::rolling_inertia).
    const double inertia = dem::solid_moment_of_inertia<D>(m, r);
    const double k_r = 2.25 * k * rolling_friction * rolling_friction * r * r;
    const double c_r = rolling_damping * 2.0 * std::sqrt((inertia + m * r * r) * k_r);
    const double rolling = dem::critical_time_step(k_r, c_r, inertia);
    return std::min({normal, tangential, rolling});
}

/// The grains on the lattice, the box around them.
template <int D> void build_scene(const Pour& pour, dem::Scene<D>& scene) {
    SplitMix64 random(seed + (unsigned long long)D);
    const double a = lattice_spacing * mean_radius;
    const int per_layer = D == 3 ? pour.columns * pour.columns : pour.columns;
    const double width = pour.columns * a; // L [m]
    scene.materials = {pour_material<D>()};
    scene.gravity = -gravity * Vec<D>::Unit(D - 1);
    for (int n = 0; n < pour.particles; ++n) {
        const int layer = n / per_layer, site = n % per_layer;
        Vec<D> x;
        x[0] = (site % pour.columns + 0.5) * a;
        if constexpr (D == 3) x[1] = (site / pour.columns + 0.5) * a;
        x[D - 1] = (layer + 0.5) * a;
        const double radius = mean_radius * (1.0 + radius_spread * random.symmetric());
        Vec<D> v;
        for (int d = 0; d < D; ++d)
            v[d] = stirring_speed * random.symmetric();
        scene.particles.add(x, v, radius, grain_mass<D>(radius));
    }
    for (int d = 0; d < D; ++d) {
        const Vec<D> e = Vec<D>::Unit(d);
        scene.add_plane(Vec<D>::Zero(), e);
        if (d < D - 1) scene.add_plane(width * e, -e); // the top stays open
    }
}

template <int D> PourRun run(const Pour& pour, double dt) {
    const auto t0 = std::chrono::steady_clock::now();
    const double steps_exact = pour.window / dt;
    const long steps = std::lround(steps_exact);
    if (std::abs(steps_exact - double(steps)) > 1e-9 * steps_exact)
        throw std::invalid_argument("pour: the window " + fmt(pour.window) +
                                    " s is not a whole number of steps dt = " + fmt(dt) + " s");
    dem::Scene<D> scene;
    build_scene<D>(pour, scene);
    PourRun out;
    out.particles = long(scene.particles.size());
    const auto& p = scene.particles;
    for (std::size_t i = 0; i < p.size(); ++i)
        out.available_energy += p.mass[i] * (gravity * (p.position[i][D - 1] - p.radius[i]) +
                                             0.5 * p.velocity[i].squaredNorm());
    dem::SolverOptions o;
    o.dt = dt;
    o.skin_fraction = pour.skin_fraction;
    dem::Solver<D, PourModel> solver(scene, PourModel{}, o);
    Progress progress("pour " + std::to_string(D) + "D, " + std::to_string(out.particles) +
                          " grains, dt = " + fmt(dt) + " s",
                      double(steps), "steps", 256);
    auto count = [&](long& contacts, long& sliding, long& mobilised) {
        contacts = long(solver.contacts().size());
        sliding = mobilised = 0;
        for (const auto& c : solver.contacts()) {
            sliding += c.tangential.sliding ? 1 : 0;
            mobilised += c.rolling.mobilised ? 1 : 0;
        }
    };
    // Step 0 evaluates the forces and the ledger at t = 0; step n at t = n dt.
    solver.step();
    out.start = solver.energy();
    for (long n = 1; n <= steps; ++n) {
        solver.step();
        long contacts = 0, sliding = 0, mobilised = 0;
        count(contacts, sliding, mobilised);
        out.contacts_max = std::max(out.contacts_max, contacts);
        out.sliding_max = std::max(out.sliding_max, sliding);
        out.contacts_closed += long(solver.ended_contacts().size());
        progress.tick(double(n));
    }
    out.end = solver.energy();
    out.steps = steps;
    count(out.contacts_end, out.sliding_end, out.rolling_mobilised_end);
    out.wall_seconds = seconds_since(t0);
    return out;
}

} // namespace

double pour_critical_step(int dimension) {
    return dimension == 3 ? critical_step<3>() : critical_step<2>();
}

PourRun pour_run(const Pour& pour, double dt) {
    if (pour.dimension == 3) return run<3>(pour, dt);
    if (pour.dimension == 2) return run<2>(pour, dt);
    throw std::invalid_argument("pour: dimension " + std::to_string(pour.dimension) +
                                " is not 2 or 3");
}

} // namespace demefg::cases
