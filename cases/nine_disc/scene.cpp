// The nine-disc scene; see scene.hpp.
#include "cases/nine_disc/scene.hpp"

#include <algorithm>
#include <cmath>

namespace demefg::cases {

std::vector<dem::Wall<2>*>
build_nine_disc_scene(const NineDiscSetup& s, dem::Scene<2>& scene,
                      const std::function<dem::Wall<2>*(dem::Scene<2>&)>& add_left) {
    const auto& p = s.block;
    const NineDiscLayout& l = s.layout;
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
    std::vector<dem::Wall<2>*> walls;
    walls.push_back(add_left(scene));
    walls.push_back(comb_or_plane(l.right_comb, Vec<2>(l.right, 0), Vec<2>(-1, 0)));
    walls.push_back(&scene.add_plane(Vec<2>(0, l.top), Vec<2>(0, -1), Vec<2>(0, -v), 1));
    walls.push_back(comb_or_plane(l.bottom_comb, Vec<2>(0, l.bottom), Vec<2>(0, 1)));
    return walls;
}

dem::Wall<2>* add_left_plane(const NineDiscSetup& s, dem::Scene<2>& scene) {
    return &scene.add_plane(Vec<2>(s.layout.left, 0), Vec<2>(1, 0), Vec<2>(s.test.wall_speed, 0),
                            1);
}

double largest_magnitude(const std::vector<double>& v) {
    double d = 0.0;
    for (double x : v)
        d = std::max(d, std::abs(x));
    return d;
}

double largest_difference(const std::vector<double>& a, const std::vector<double>& b) {
    double d = 0.0;
    for (std::size_t n = 0; n < std::min(a.size(), b.size()); ++n)
        d = std::max(d, std::abs(a[n] - b[n]));
    return d;
}

dem::ContactModelSpec nine_disc_contact_model(const NineDiscSetup& s) {
    dem::ContactModelSpec spec;
    spec.normal = "hooke";
    spec.damping = s.damping == NineDiscDamping::contact_stiffness_proportional
                       ? "stiffness_proportional"
                       : "none";
    spec.tangential = s.friction > 0 ? "linear_history" : "none";
    return spec;
}

dem::SolverOptions nine_disc_solver_options(const NineDiscSetup& s) {
    dem::SolverOptions o;
    o.dt = s.block.time_step;
    o.skin_fraction = 0.0;
    if (s.damping == NineDiscDamping::global_mass_proportional)
        o.global_damping = s.block.damping_coefficient;
    return o;
}

} // namespace demefg::cases
