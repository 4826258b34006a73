// The nine-disc test in the DEM kernel (case nine-disc): the layout's discs between four
// plane walls moving inward at the test's speed for its loading cycles, then at rest.
#include "cases/framework/progress.hpp"
#include "cases/framework/study.hpp"
#include "cases/nine_disc/case.hpp"

#include "dem/contact_model/dispatch.hpp"
#include "dem/solver.hpp"

#include <chrono>
#include <cmath>

namespace demefg::cases {

namespace nd = oracle::nine_disc;

namespace {

using NineDiscModels = dem::ModelList<
    dem::ContactModel<dem::normal::Hooke, dem::damping::StiffnessProportional>,
    dem::ContactModel<dem::normal::Hooke, dem::damping::None>,
    dem::ContactModel<dem::normal::Hooke, dem::damping::StiffnessProportional,
                      dem::tangential::LinearHistory>,
    dem::ContactModel<dem::normal::Hooke, dem::damping::None, dem::tangential::LinearHistory>>;

template <class Model> NineDiscMeasurement run(const NineDiscSetup& s, const Model& model) {
    const auto t0 = std::chrono::steady_clock::now();
    const nd::NineDiscParameters& p = s.block;
    const NineDiscLayout& l = s.layout;
    dem::Scene<2> scene;
    // Per-body stiffnesses 2 k: every contact, disc-disc (two bodies in series) or disc-wall
    // (a rigid wall adds nothing), has the block's k_n and k_s. The walls are frictionless.
    dem::Material disc, wall;
    disc.normal_stiffness = wall.normal_stiffness = 2.0 * p.normal_stiffness;
    disc.shear_stiffness = wall.shear_stiffness = 2.0 * p.shear_stiffness;
    disc.friction = s.friction;
    wall.friction = 0.0;
    if (s.damping == NineDiscDamping::contact_stiffness_proportional)
        disc.stiffness_damping = wall.stiffness_damping = p.damping_coefficient;
    scene.materials = {disc, wall};
    scene.thickness = p.thickness;
    for (std::size_t i = 0; i < l.centre.size(); ++i) {
        const double r = l.radius[i];
        scene.particles.add(l.centre[i], Vec<2>::Zero(), r, p.density * M_PI * r * r * p.thickness);
    }
    const double v = s.test.wall_speed;
    // In the network's order: left, right, top, bottom; a comb is a polyline moving as the
    // plane it replaces.
    auto comb_or_plane = [&](const std::vector<Eigen::Vector2d>& comb, const Vec<2>& point,
                             const Vec<2>& normal) -> dem::Wall<2>* {
        if (comb.empty()) return &scene.add_plane(point, normal, normal * v, 1);
        auto& w = scene.add_wall(dem::PolylineWall(std::vector<Vec<2>>(comb.begin(), comb.end())));
        w.velocity = normal * v;
        w.material = 1;
        return &w;
    };
    std::vector<dem::Wall<2>*> walls = {
        &scene.add_plane(Vec<2>(l.left, 0), Vec<2>(1, 0), Vec<2>(v, 0), 1),
        comb_or_plane(l.right_comb, Vec<2>(l.right, 0), Vec<2>(-1, 0)),
        &scene.add_plane(Vec<2>(0, l.top), Vec<2>(0, -1), Vec<2>(0, -v), 1),
        comb_or_plane(l.bottom_comb, Vec<2>(0, l.bottom), Vec<2>(0, 1))};
    dem::SolverOptions o;
    o.dt = p.time_step;
    o.skin_fraction = 0.0;
    if (s.damping == NineDiscDamping::global_mass_proportional)
        o.global_damping = p.damping_coefficient;
    dem::Solver<2, Model> solver(scene, model, o);
    NineDiscMeasurement out;
    double energy_0 = 0.0;
    Progress progress("nine-disc kernel run", double(p.final_cycle));
    for (int cycle = 0; cycle <= p.final_cycle; ++cycle) {
        progress.tick(double(cycle));
        if (cycle == s.test.loading_cycles) // the walls stop
            for (auto* w : walls)
                w->velocity.setZero();
        solver.step();  // forces at level `cycle`
        double f = 0.0; // contact C: discs 4 and 5, indices 3 and 4
        for (const auto& c : solver.contacts()) {
            if (c.kind == dem::PartnerKind::particle && c.particle == 3 && c.partner == 4)
                f = c.force.total;
            if constexpr (Model::frictional)
                if (c.kind == dem::PartnerKind::particle && c.tangential.sliding) {
                    ++out.sliding_contact_cycles;
                    out.last_sliding_cycle = cycle;
                }
        }
        out.force_c.push_back(f);
        if (cycle == 0) energy_0 = solver.energy().total();
    }
    for (const auto& c : solver.contacts()) {
        NineDiscContactForce k;
        k.disc = c.particle;
        k.wall = c.kind == dem::PartnerKind::wall;
        k.partner = c.partner;
        k.normal = -c.normal; // the kernel's normal points from the partner to the particle
        k.normal_force = c.force.total;
        if constexpr (Model::frictional) {
            const Eigen::Vector2d t(-k.normal.y(), k.normal.x());
            k.tangential_force = c.tangential.force.dot(t);
        }
        out.contacts.push_back(k);
    }
    out.max_tangential_ratio = max_tangential_ratio(out.contacts);
    const double boundary = solver.energy().boundary_work;
    out.ledger_drift = boundary != 0 ? std::abs(solver.energy().total() - energy_0) / boundary : 0;
    out.wall_seconds = seconds_since(t0);
    return out;
}

} // namespace

NineDiscMeasurement run_nine_disc_dem(const NineDiscSetup& s) {
    dem::ContactModelSpec spec;
    spec.normal = "hooke";
    spec.damping = s.damping == NineDiscDamping::contact_stiffness_proportional
                       ? "stiffness_proportional"
                       : "none";
    spec.tangential = s.friction > 0 ? "linear_history" : "none";
    return dem::with_contact_model<NineDiscModels>(
        spec, [&](const auto& model) { return run(s, model); });
}

} // namespace demefg::cases
