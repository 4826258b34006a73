// Benchmark (label bench; never run by default): the EFG kernel's costs named in issue 5 —
// (a) the thesis beam (20 x 4 nodes, 4 x 4 Gauss points) static assembly + solve, (b) a
// 40,000-node static problem (400 x 100 nodes, 80,000 dofs) assembled and solved, (c) one
// Newmark step with the effective matrix factored once (a back-substitution) against
// refactoring it every step. Prints a table; asserts nothing about time.
//
// The kernel factors with CHOLMOD's supernodal LL^T (static_solver.hpp) and assembles the
// domain integrals on OpenMP threads over fixed chunks of points (sparsity.hpp); (b') also
// times Eigen's SimplicialLDLT on the same matrix, the solver used before. Threads: set
// OMP_NUM_THREADS (assembly) and OPENBLAS_NUM_THREADS (factorisation) to compare.
#define BOOST_TEST_MODULE bench_efg
#include <boost/test/unit_test.hpp>

#include "cases/cantilever_efg/cantilever.hpp"
#include "cases/cantilever_efg/model.hpp"

#include "efg/assembly.hpp"
#include "efg/material.hpp"
#include "efg/newmark.hpp"
#include "efg/penalty.hpp"
#include "efg/static_solver.hpp"

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

using namespace demefg;
using namespace demefg::cases;

namespace {

using Clock = std::chrono::steady_clock;
const auto elapsed_seconds = demefg::cases::seconds_since;

// The thesis beam (§6.4.1) on nodes_x x nodes_y nodes.
CantileverEfgParameters thesis_beam(int nodes_x, int nodes_y) {
    CantileverEfgParameters p = efg_study::thesis_beam();
    p.nodes_x = nodes_x;
    p.nodes_y = nodes_y;
    return p;
}

void print_row(const char* what, long long dofs, double seconds, const char* note) {
    std::printf("%-52s %8lld %12.4g s  %s\n", what, dofs, seconds, note);
}

/// The clamped beam's stiffness (with the x = 0 penalty) and consistent mass, with the
/// seconds spent on nodes and pattern (setup), on the stiffness and on the mass.
struct DynamicBeam {
    explicit DynamicBeam(const CantileverEfgParameters& p, bool with_mass = true)
        : start(Clock::now()), domain{0.0, p.length, -p.depth / 2.0, p.depth / 2.0},
          nodes(efg::regular_node_grid(domain, p.nodes_x, p.nodes_y, p.d_max)), mls(nodes),
          pattern(nodes) {
        setup_seconds = elapsed_seconds(start);
        auto t0 = Clock::now();
        const auto cells = efg::cell_quadrature(domain, p.nodes_x - 1, p.nodes_y - 1, 4);
        const auto root =
            efg::segment_quadrature({0.0, domain.y_max}, {0.0, domain.y_min}, p.nodes_y - 1, 4);
        const efg::Elasticity material{p.youngs_modulus, p.poisson_ratio, p.thickness,
                                       efg::PlaneCondition::plane_stress};
        stiffness = efg::stiffness_matrix(mls, pattern, cells, efg::elasticity_matrix(material),
                                          p.thickness) +
                    efg::penalty_matrix(mls, pattern, root, p.penalty_factor * p.youngs_modulus, {},
                                        p.thickness);
        stiffness_seconds = elapsed_seconds(t0);
        t0 = Clock::now();
        if (with_mass) mass = efg::mass_matrix(mls, pattern, cells, p.density, p.thickness);
        mass_seconds = elapsed_seconds(t0);
    }
    Clock::time_point start;
    double setup_seconds = 0, stiffness_seconds = 0, mass_seconds = 0;
    efg::Rectangle domain;
    efg::NodeSet nodes;
    efg::MlsApproximation mls;
    efg::BlockPattern pattern;
    efg::SparseMatrix stiffness, mass;
};

// Seconds per Newmark step, (a) the kernel's integrator (factored once in its constructor),
// (b) the same step with (M + beta dt^2 K) refactored each step, as a code would that rebuilds
// the effective matrix (gamma = 1/2, beta = 1/4, no damping, free vibration from U0).
std::pair<double, double> newmark_step_costs(const DynamicBeam& b, int steps) {
    const double gamma = 0.5, beta = 0.25, dt = 1e-4;
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(b.stiffness.rows());
    const Eigen::VectorXd u0 = Eigen::VectorXd::Constant(b.stiffness.rows(), 1e-6);
    const efg::SparseMatrix no_damping;
    efg::NewmarkIntegrator once(b.mass, no_damping, b.stiffness, {gamma, beta, dt});
    once.initialise(u0, zero, zero);
    auto t0 = Clock::now();
    for (int n = 0; n < steps; ++n)
        once.step(zero);
    const double factored_once = elapsed_seconds(t0) / steps;

    Eigen::VectorXd u = u0, v = zero;
    Eigen::VectorXd a = efg::StaticSolver(b.mass).solve(-(b.stiffness * u0));
    t0 = Clock::now();
    for (int n = 0; n < steps; ++n) {
        const Eigen::VectorXd u_pred = u + dt * v + dt * dt * (0.5 - beta) * a;
        const Eigen::VectorXd v_pred = v + dt * (1.0 - gamma) * a;
        const efg::SparseMatrix effective = b.mass + (beta * dt * dt) * b.stiffness;
        const efg::StaticSolver factor(effective);
        a = factor.solve(-(b.stiffness * u_pred));
        u = u_pred + beta * dt * dt * a;
        v = v_pred + gamma * dt * a;
    }
    const double refactored = elapsed_seconds(t0) / steps;
    // Same scheme, same data: the two responses agree (printed, not asserted on time).
    std::printf("  newmark check: |u_once - u_refactored| / |u| = %.3g\n",
                (once.displacement() - u).norm() / u.norm());
    return {factored_once, refactored};
}

} // namespace

BOOST_AUTO_TEST_CASE(efg_static_and_newmark_costs) {
    std::printf("%-52s %8s %14s\n", "what", "dofs", "time");

    // (a) The thesis beam, best of 20 (assembly + factorisation + solve).
    double best = 1e300;
    long long dofs = 0;
    for (int i = 0; i < 20; ++i) {
        const CantileverEfgResult r = solve_timoshenko_cantilever(thesis_beam(20, 4));
        best = std::min(best, r.wall_seconds);
        dofs = r.dofs;
    }
    print_row("(a) thesis beam 20x4 nodes, 4x4 Gauss: static", dofs, best,
              "assemble + solve, best of 20 (target < 10 ms)");

    // (b) The classic 48 x 12 m beam on 400 x 100 nodes (spacing 0.12 m).
    CantileverEfgParameters big;
    big.nodes_x = 400;
    big.nodes_y = 100;
    const CantileverEfgResult r = solve_timoshenko_cantilever(big);
    print_row("(b) 400x100 = 40,000 nodes: static", r.dofs, r.wall_seconds,
              "assemble + solve, one run (target < 10 s)");
    std::printf("  (b) l2 error %.3g, energy error %.3g\n", r.displacement_l2_error,
                r.energy_norm_error);
    // (b') The same grid by phase: nodes and pattern, stiffness + penalty, the kernel's
    // CHOLMOD LL^T, one solve; then Eigen's SimplicialLDLT (the former solver) for comparison.
    {
        const DynamicBeam beam(big, false);
        const long long n = beam.stiffness.rows();
        print_row("(b') nodes, supports, pattern", n, beam.setup_seconds, "");
        print_row("(b') stiffness + penalty assembly", n, beam.stiffness_seconds,
                  ("nnz(K) = " + std::to_string(beam.stiffness.nonZeros())).c_str());
        const Eigen::VectorXd f = Eigen::VectorXd::Ones(n);
        auto t0 = Clock::now();
        const efg::StaticSolver solver(beam.stiffness);
        print_row("(b') CHOLMOD supernodal LL^T (AMD): analyse + factor", n, elapsed_seconds(t0),
                  "");
        t0 = Clock::now();
        const Eigen::VectorXd u = solver.solve(f);
        print_row("(b') one back-substitution (CHOLMOD)", n, elapsed_seconds(t0),
                  u.allFinite() ? "" : "NOT FINITE");
        t0 = Clock::now();
        const Eigen::SimplicialLDLT<efg::SparseMatrix> ldlt(beam.stiffness);
        print_row("(b') for comparison: Eigen SimplicialLDLT (AMD)", n, elapsed_seconds(t0),
                  "the solver before CHOLMOD");
        const Eigen::VectorXd u_ldlt = ldlt.solve(f);
        std::printf("  (b') |u_cholmod - u_ldlt| / |u_ldlt| = %.3g\n",
                    (u - u_ldlt).norm() / u_ldlt.norm());
    }
    BOOST_TEST(r.displacement_l2_error < 1e-2); // the big solve is a solve, not noise

    // (c) Newmark step costs on two thesis-beam grids.
    for (auto [nx, ny] : {std::pair{20, 4}, std::pair{100, 20}}) {
        const DynamicBeam beam(thesis_beam(nx, ny));
        const auto [once, refactored] = newmark_step_costs(beam, nx > 50 ? 20 : 200);
        char what[96];
        std::snprintf(what, sizeof what, "(c) Newmark step %dx%d, factored once", nx, ny);
        print_row(what, beam.stiffness.rows(), once, "per step: one back-substitution");
        std::snprintf(what, sizeof what, "(c) Newmark step %dx%d, refactored each step", nx, ny);
        print_row(what, beam.stiffness.rows(), refactored, "per step: factorisation + solve");
        std::printf("  ratio refactored / once = %.1f\n", refactored / once);
    }
}
