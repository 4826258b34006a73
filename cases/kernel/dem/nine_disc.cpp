#include "cases/kernel/dem/nine_disc.hpp"

#include "cases/framework/study.hpp"

#include "dem/contact_model/contact_model.hpp"
#include "dem/solver.hpp"

#include <chrono>

namespace demefg::cases {

namespace nd = oracle::nine_disc;

namespace {

template <class Model>
NineDiscRun run(const nd::NineDiscParameters& p, const nd::NineDiscTest& t, bool global) {
    const auto t0 = std::chrono::steady_clock::now();
    const nd::SquareLattice lattice = nd::nine_disc_lattice(p);
    const double side = nd::lattice_box_side(lattice);
    dem::Scene<2> scene;
    dem::Material disc, wall; // per-body 2 k_n: every contact, disc-disc or disc-wall, has k_n
    disc.normal_stiffness = wall.normal_stiffness = 2.0 * p.normal_stiffness;
    disc.stiffness_damping = wall.stiffness_damping = p.damping_coefficient;
    scene.materials = {disc, wall};
    scene.thickness = p.thickness;
    const double mass = nd::nine_disc_mass(p);
    for (int row = 0; row < 3; ++row) // disc numbers 1..9 row by row from the top left
        for (int column = 0; column < 3; ++column)
            scene.particles.add(nd::lattice_disc_centre(lattice, row, column), Vec<2>::Zero(),
                                p.radius, mass);
    const double v = t.wall_speed;
    std::vector<dem::PlaneWall<2>*> walls = {
        &scene.add_plane(Vec<2>(0, 0), Vec<2>(1, 0), Vec<2>(v, 0), 1),      // left
        &scene.add_plane(Vec<2>(side, 0), Vec<2>(-1, 0), Vec<2>(-v, 0), 1), // right
        &scene.add_plane(Vec<2>(0, side), Vec<2>(0, -1), Vec<2>(0, -v), 1), // top
        &scene.add_plane(Vec<2>(0, 0), Vec<2>(0, 1), Vec<2>(0, v), 1)};     // bottom
    dem::SolverOptions o;
    o.dt = p.time_step;
    o.skin_fraction = 0.0;
    if (global) o.global_damping = p.damping_coefficient;
    dem::Solver<2, Model> solver(scene, Model{}, o);
    NineDiscRun out;
    double energy_0 = 0.0;
    for (int cycle = 0; cycle <= p.final_cycle; ++cycle) {
        if (cycle == t.loading_cycles) // the walls stop
            for (auto* w : walls)
                w->velocity.setZero();
        solver.step();  // forces at level `cycle`
        double f = 0.0; // contact C: discs 4 and 5, indices 3 and 4
        for (const auto& c : solver.contacts())
            if (c.kind == dem::PartnerKind::particle && c.particle == 3 && c.partner == 4)
                f = c.force.total;
        out.force_c.push_back(f);
        if (cycle == 0) energy_0 = solver.energy().total();
    }
    out.ledger_drift = std::abs(solver.energy().total() - energy_0) / solver.energy().boundary_work;
    out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
}

} // namespace

NineDiscRun nine_disc_kernel(const nd::NineDiscParameters& p, const nd::NineDiscTest& test,
                             NineDiscDamping damping) {
    using Dashpots = dem::ContactModel<dem::normal::Hooke, dem::damping::StiffnessProportional>;
    using Elastic = dem::ContactModel<dem::normal::Hooke, dem::damping::None>;
    return damping == NineDiscDamping::contact_stiffness_proportional
               ? run<Dashpots>(p, test, false)
               : run<Elastic>(p, test, true);
}

} // namespace demefg::cases
