// The packing's kernel run (see the case card, cases/packing/case.cpp): the step loop and the
// measurements of the final state.
#include "cases/packing/case.hpp"

#include "cases/framework/progress.hpp"
#include "cases/framework/study.hpp"

#include "dem/contact_model/dispatch.hpp"
#include "dem/solver.hpp"
#include "dem/vtk_writer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

namespace demefg::cases {

namespace {

template <class Damping, class Tangential>
using PackingModel = dem::ContactModel<dem::normal::Hooke, Damping, Tangential>;
using PackingModels =
    dem::ModelList<PackingModel<dem::damping::Viscous, dem::tangential::None>,
                   PackingModel<dem::damping::Viscous, dem::tangential::LinearHistory>,
                   PackingModel<dem::damping::MassVelocity, dem::tangential::None>,
                   PackingModel<dem::damping::MassVelocity, dem::tangential::LinearHistory>>;

/// Volume (3D; 2D: area) of a sphere (disc) of radius r centred at height c that lies between
/// the heights z1 < z2: the integral of the section pi (r^2 - u^2) (2D: 2 sqrt(r^2 - u^2)).
template <int D> double slab_volume(double r, double c, double z1, double z2) {
    const double a = std::clamp(z1 - c, -r, r), b = std::clamp(z2 - c, -r, r);
    if (b <= a) return 0.0;
    if constexpr (D == 3) {
        auto F = [r](double u) { return M_PI * (r * r * u - u * u * u / 3.0); };
        return F(b) - F(a);
    } else {
        auto F = [r](double u) {
            return u * std::sqrt(std::max(r * r - u * u, 0.0)) + r * r * std::asin(u / r);
        };
        return F(b) - F(a);
    }
}

template <int D, class Model>
PackingMeasurement run(const PackingSetup& s, const Model& model, long vtk_every,
                       const std::string& vtk_dir) {
    const auto t0 = std::chrono::steady_clock::now();
    dem::Scene<D> scene = packing_scene<D>(s);
    dem::SolverOptions o;
    o.dt = s.dt;
    o.track_energy = false;
    o.skin_fraction = s.skin_fraction;
    dem::Solver<D, Model> solver(scene, model, o);
    const auto& p = scene.particles;
    Progress progress("packing " + std::to_string(D) + "D, " + std::to_string(s.particles) +
                          " grains",
                      double(s.steps), "steps", 64);
    auto snapshot = [&](long n) {
        if (vtk_every > 0 && n % vtk_every == 0)
            dem::write_vtp<D>(
                (std::filesystem::path(vtk_dir) / ("packing_" + std::to_string(n) + ".vtp"))
                    .string(),
                p);
    };
    const auto loop_start = std::chrono::steady_clock::now();
    for (long n = 0; n < s.steps; ++n) {
        solver.step();
        snapshot(n);
        progress.tick(double(n));
    }
    PackingMeasurement m;
    m.loop_seconds = seconds_since(loop_start);
    m.steps = solver.step_count();
    m.time = solver.time();
    double r_max = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        m.weight += p.mass[i] * s.gravity;
        m.bed_height = std::max(m.bed_height, p.position[i][D - 1] + p.radius[i]);
        m.kinetic_energy += 0.5 * p.mass[i] * p.velocity[i].squaredNorm();
        if constexpr (Model::needs_spin) {
            if constexpr (D == 3)
                m.kinetic_energy += 0.5 * p.inertia[i] * p.angular_velocity[i].squaredNorm();
            else
                m.kinetic_energy +=
                    0.5 * p.inertia[i] * p.angular_velocity[i] * p.angular_velocity[i];
        }
        m.largest_speed = std::max(m.largest_speed, p.velocity[i].norm());
        r_max = std::max(r_max, p.radius[i]);
    }
    // The sampling slab: 2 largest diameters above the floor to 2 below the bed's top, the
    // box's full width (wall layers included).
    const double z1 = 4.0 * r_max, z2 = m.bed_height - 4.0 * r_max;
    if (z2 > z1) {
        double solid = 0;
        for (std::size_t i = 0; i < p.size(); ++i)
            solid += slab_volume<D>(p.radius[i], p.position[i][D - 1], z1, z2);
        const double area = D == 3 ? s.box_width * s.box_width : s.box_width;
        m.solid_fraction = solid / (area * (z2 - z1));
    }
    const int floor = 2 * (D - 1); // walls: x = 0, x = L, (y = 0, y = L,) floor
    long sliding = 0;
    for (const auto& c : solver.contacts()) {
        const double smaller =
            c.kind == dem::PartnerKind::particle
                ? std::min(p.radius[std::size_t(c.particle)], p.radius[std::size_t(c.partner)])
                : p.radius[std::size_t(c.particle)];
        m.largest_overlap = std::max(m.largest_overlap, c.overlap / smaller);
        if constexpr (Model::tangential_type::active) sliding += c.tangential.sliding ? 1 : 0;
        if (c.kind == dem::PartnerKind::particle) {
            ++m.grain_contacts;
            continue;
        }
        ++m.wall_contacts;
        Vec<D> f = c.force.total * c.normal;
        if constexpr (Model::tangential_type::active) f += c.tangential.force;
        (c.partner == floor ? m.floor_force : m.side_wall_force) += f[D - 1];
    }
    const long contacts = m.grain_contacts + m.wall_contacts;
    m.sliding_fraction = contacts > 0 ? double(sliding) / double(contacts) : 0.0;
    m.coordination = 2.0 * double(m.grain_contacts) / double(p.size());
    m.listed_pairs = long(solver.broad_phase().pairs().size());
    m.particle_bytes = double(p.memory_bytes());
    m.solver_bytes = double(solver.memory_bytes());
    m.contact_record_bytes = double(dem::Solver<D, Model>::contact_record_bytes());
    m.wall_seconds = seconds_since(t0);
    return m;
}

} // namespace

PackingMeasurement run_packing_dem(const PackingSetup& s, long vtk_every,
                                   const std::string& vtk_dir) {
    dem::ContactModelSpec spec;
    spec.normal = "hooke";
    spec.damping = s.damping;
    spec.tangential = s.tangential;
    return dem::with_contact_model<PackingModels>(spec, [&](const auto& model) {
        using Model = std::decay_t<decltype(model)>;
        return s.dimension == 3 ? run<3, Model>(s, model, vtk_every, vtk_dir)
                                : run<2, Model>(s, model, vtk_every, vtk_dir);
    });
}

} // namespace demefg::cases
