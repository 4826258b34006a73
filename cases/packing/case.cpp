// ============================================================================================
// Case `packing` — the direct-shear sand of thesis chapter 3 (§3.2, Table 3-1), poured into
// its box and settled; the scene of the performance comparison with LAMMPS (issue 12)
// --------------------------------------------------------------------------------------------
// Experiment: N sand grains (diameters 2.4-2.6 mm uniform, density 2650 kg/m^3) in a box of
//   rigid plane walls with an open top, under gravity: 3D spheres in an L x L box (the thesis's
//   60 x 60 mm shear box, about 6,000 grains), or 2D discs in a box L wide (5,000 discs in
//   270 mm). L follows N (L ~ sqrt(N) in 3D, ~ N in 2D) unless given, so the bed height is the
//   thesis's at any count and the same case runs 1e3 ... 1e6 grains.
//     start=lattice: the grains start at rest on a loose lattice (vertical spacing 2.2 r_max,
//       across L/n >= 2.2 r_max, each jittered by up to 0.09 r_max per coordinate: none touch),
//       fall, collide and settle:   |  o o o o o  |
//                                   |  o o o o o  |   ->   |ooooooooooo|
//                                   |_____________|        |ooooooooooo|
//     start=columns: the grains stacked in vertical columns of pitch L/n >= 2 r_max, each
//       resting on the one below (or the floor) at the overlap carrying its weight and all
//       above: static equilibrium at t = 0, about one contact per grain and its side
//       neighbours inside the Verlet skin (a settled scene at once, for benchmarks).
//   Radii and jitter come from a seeded splitmix64: the same scene on every machine.
// Contact law (Table 3-1, PFC's linear model): per-body stiffnesses (grain k_n = k_s = 5.9e7
//   N/m, wall 1e8 N/m) and a contact takes the series value (thesis eq. 3.1-3.2: a grain pair
//   2.95e7 N/m, a grain on a wall 3.71e7 N/m); Coulomb friction mu = min(mu_1, mu_2) (eq. 3.3:
//   0.55 between grains, 0.2 on a wall), an incremental shear spring (linear_history);
//   a normal dashpot of critical damping ratio 0.7 (viscous, c = 2 zeta sqrt(m_c k)), or
//   LAMMPS's gran/hooke form c = gamma_n m_c with gamma_n = 2 zeta sqrt(k/m_c) at the mean
//   grains (mass_velocity: the ratio is then zeta only for the mean pair; +-6 % across the
//   sizes). Doubt: PFC's "damping coefficient 0.7" is also the default of its local (body)
//   damping; Table 3-1 does not say which, and the issue reads it as the normal ratio.
// Mass in 2D: the disc of thickness t (default the mean diameter, 2.5 mm: masses about the
//   spheres', so the stable step is alike).
// Time step: dt_fraction (0.2) of the smallest critical step of the lightest grain's pair and
//   wall contact, normal spring with its dashpot and shear spring on (2/7) m_c (discs 1/3):
//   about 6e-7 s at the thesis values; a time step at or above it is refused.
// Oracle (demefg oracle packing): statics. At rest the walls carry the bed's weight, the
//   floor and the side walls (by friction, Janssen's arching) together: floor + side-wall
//   vertical force = sum m g exactly. The columns' start is the static state itself: every
//   grain above the first layer on one grain, the first layer on the floor, floor force = W.
// Compared: weight, vertical_wall_force (its relative gap, force_balance_error, is how far
//   from rest the bed is), floor_force (columns). Reported only (no oracle): bed_height,
//   solid_fraction (exact sphere/disc-slab volumes in the slab from 2 d_max above the floor to
//   2 d_max below the bed's top, the box's full width), coordination (2 grain contacts / N),
//   contacts, listed pairs, sliding fraction, kinetic energy, largest speed and overlap,
//   particle-steps per second.
// Labels: verification (packing_case test), crosscode (crosscode_packing_export), bench
//   (bench_packing, bench_lammps_packing, bench_lammps_mpi_forces, bench_packing_scaling).
// Sample runs:
//   demefg run packing --set particles=1000
//   demefg run packing --set dimension=2 --set particles=2000 --vtk 20000
//   demefg run packing --set start=columns --set time_step=5e-8 --set duration=5e-5
// ============================================================================================
#include "cases/packing/case.hpp"

#include "cases/framework/study.hpp"

#include "dem/particles.hpp"

#include <chrono>
#include <cmath>

namespace demefg::cases {

namespace {

void common_outputs(CaseResult& r, const PackingSetup& s) {
    r.output("particles", double(s.particles));
    r.output("box_width", s.box_width);
    r.output("time_step", s.dt);
    r.output("stable_time_step", s.stable_dt);
    r.output("steps", double(s.steps));
}

/// The bed's weight from the scene's masses (the kernel's particle_mass of the same radii).
template <int D> double bed_weight(const PackingSetup& s) {
    double w = 0;
    for (double m : packing_scene<D>(s).particles.mass)
        w += m * s.gravity;
    return w;
}

} // namespace

CaseInfo packing_case_info() {
    CaseInfo info;
    info.writes_snapshots = true;
    info.parameters = packing_parameters;
    info.export_lammps = packing_lammps_export;
    info.run = [](const Parameters& p, const RunOptions& o) {
        const PackingSetup s = packing_setup(p);
        const PackingMeasurement m = run_packing_dem(s, o.vtk_every, o.out_dir);
        CaseResult r;
        r.engine = "dem";
        common_outputs(r, s);
        const double vertical = m.floor_force + m.side_wall_force;
        r.output("weight", m.weight);
        r.output("vertical_wall_force", vertical);
        r.output("force_balance_error",
                 m.weight > 0 ? std::optional<double>(std::abs(vertical - m.weight) / m.weight)
                              : std::nullopt);
        r.output("floor_force", m.floor_force);
        r.output("side_wall_force", m.side_wall_force);
        r.output("bed_height", m.bed_height);
        r.output("solid_fraction",
                 m.solid_fraction > 0 ? std::optional<double>(m.solid_fraction) : std::nullopt);
        r.output("coordination", m.coordination);
        r.output("grain_contacts", double(m.grain_contacts));
        r.output("wall_contacts", double(m.wall_contacts));
        r.output("listed_pairs", double(m.listed_pairs));
        r.output("sliding_fraction", m.sliding_fraction);
        r.output("kinetic_energy", m.kinetic_energy);
        r.output("largest_speed", m.largest_speed);
        r.output("largest_overlap", m.largest_overlap);
        r.output("particle_steps_per_second",
                 double(s.particles) * double(m.steps) / std::max(m.loop_seconds, 1e-9));
        r.wall_seconds = m.wall_seconds;
        if (m.weight > 0 && std::abs(vertical - m.weight) > 0.01 * m.weight)
            r.warnings.push_back("the bed is not at rest: the walls carry " +
                                 fmt(vertical / m.weight) +
                                 " of its weight (run longer: duration)");
        r.notes.push_back("forces on the grains [N]; solid_fraction in the slab 2 d_max above "
                          "the floor to 2 d_max below the top");
        return r;
    };
    info.oracle = [](const Parameters& p) {
        const auto t0 = std::chrono::steady_clock::now();
        const PackingSetup s = packing_setup(p);
        CaseResult r;
        r.engine = "oracle";
        common_outputs(r, s);
        const double w = s.dimension == 3 ? bed_weight<3>(s) : bed_weight<2>(s);
        r.output("weight", w);
        r.output("vertical_wall_force", w);
        r.output("force_balance_error", 0.0);
        r.output("floor_force",
                 s.start == PackingStart::columns ? std::optional<double>(w) : std::nullopt);
        r.output("side_wall_force",
                 s.start == PackingStart::columns ? std::optional<double>(0.0) : std::nullopt);
        r.wall_seconds = seconds_since(t0);
        r.notes.push_back("statics: at rest the walls carry the weight; the columns' start is "
                          "in static equilibrium with the floor carrying all of it");
        return r;
    };
    return info;
}

} // namespace demefg::cases
