// The nine-disc layouts: the square lattice of the thesis's reading, and a perturbed one whose
// radii differ by up to +-p r (case nine-disc; see case.hpp).
#include "cases/framework/splitmix64.hpp"
#include "cases/nine_disc/case.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace demefg::cases {

namespace nd = oracle::nine_disc;

NineDiscLayout square_nine_disc_layout(double radius) {
    nd::NineDiscParameters p;
    p.radius = radius;
    const nd::SquareLattice lattice = nd::nine_disc_lattice(p);
    NineDiscLayout l;
    for (int row = 0; row < 3; ++row)
        for (int column = 0; column < 3; ++column) {
            l.centre.push_back(nd::lattice_disc_centre(lattice, row, column));
            l.radius.push_back(radius);
        }
    l.left = l.bottom = 0.0;
    l.right = l.top = nd::lattice_box_side(lattice);
    return l;
}

namespace {

// The centre at distance d1 from c1 and d2 from c2 on the side away from `away`.
Eigen::Vector2d touching_both(const Eigen::Vector2d& c1, double d1, const Eigen::Vector2d& c2,
                              double d2, const Eigen::Vector2d& away) {
    const Eigen::Vector2d e = c2 - c1;
    const double d = e.norm();
    const double along = (d * d + d1 * d1 - d2 * d2) / (2.0 * d);
    const double h2 = d1 * d1 - along * along;
    if (!(h2 > 0.0)) throw std::runtime_error("nine-disc layout: two neighbours cannot both touch");
    const Eigen::Vector2d m = c1 + along * e / d, perp(-e.y() / d, e.x() / d);
    const Eigen::Vector2d a = m + std::sqrt(h2) * perp, b = m - std::sqrt(h2) * perp;
    return (a - away).squaredNorm() > (b - away).squaredNorm() ? a : b;
}

} // namespace

NineDiscLayout perturbed_nine_disc_layout(double radius, double perturbation,
                                          unsigned long long seed) {
    SplitMix64 random(seed);
    NineDiscLayout l;
    for (int i = 0; i < 9; ++i)
        l.radius.push_back(radius * (1.0 + perturbation * random.symmetric()));
    l.centre.assign(9, Eigen::Vector2d::Zero());
    l.left = 0.0;
    l.top = 6.0 * radius;
    auto at = [](int row, int column) { return 3 * row + column; };
    for (int row = 0; row < 3; ++row)
        for (int column = 0; column < 3; ++column) {
            const int i = at(row, column);
            const double r = l.radius[std::size_t(i)];
            Eigen::Vector2d& c = l.centre[std::size_t(i)];
            if (row == 0 && column == 0) {
                c = Eigen::Vector2d(l.left + r, l.top - r);
            } else if (row == 0) { // on the top wall, touching its left neighbour
                const auto& n = l.centre[std::size_t(i - 1)];
                const double y = l.top - r, dy = n.y() - y, d = l.radius[std::size_t(i - 1)] + r;
                c = Eigen::Vector2d(n.x() + std::sqrt(d * d - dy * dy), y);
            } else if (column == 0) { // on the left wall, touching the disc above
                const auto& n = l.centre[std::size_t(at(row - 1, 0))];
                const double x = l.left + r, dx = n.x() - x;
                const double d = l.radius[std::size_t(at(row - 1, 0))] + r;
                c = Eigen::Vector2d(x, n.y() - std::sqrt(d * d - dx * dx));
            } else { // on its left and upper neighbours, away from the upper-left one
                const int left = at(row, column - 1), up = at(row - 1, column);
                c = touching_both(l.centre[std::size_t(left)], l.radius[std::size_t(left)] + r,
                                  l.centre[std::size_t(up)], l.radius[std::size_t(up)] + r,
                                  l.centre[std::size_t(at(row - 1, column - 1))]);
            }
        }
    l.right = -1e300;
    l.bottom = 1e300;
    for (int i = 0; i < 9; ++i) {
        l.right = std::max(l.right, l.centre[std::size_t(i)].x() + l.radius[std::size_t(i)]);
        l.bottom = std::min(l.bottom, l.centre[std::size_t(i)].y() - l.radius[std::size_t(i)]);
    }
    // The combs: a tooth along the wall's direction through each touching point, joined at
    // 0.5 r behind the farthest touching point. A tooth's ends are sqrt(1 + 0.36) r_i =
    // 1.166 r_i from its disc's centre, so only the tooth's interior touches.
    const double back_x = l.right + 0.5 * radius, back_y = l.bottom - 0.5 * radius;
    for (int k = 0; k < 3; ++k) {
        const int i = at(k, 2), j = at(2, k);
        const auto& ci = l.centre[std::size_t(i)];
        const auto& cj = l.centre[std::size_t(j)];
        const double ri = l.radius[std::size_t(i)], rj = l.radius[std::size_t(j)];
        const double x = ci.x() + ri, y = cj.y() - rj;
        if (k > 0) {
            l.right_comb.emplace_back(back_x, ci.y() + 0.6 * ri);
            l.bottom_comb.emplace_back(cj.x() - 0.6 * rj, back_y);
        }
        l.right_comb.emplace_back(x, ci.y() + 0.6 * ri);
        l.right_comb.emplace_back(x, ci.y() - 0.6 * ri);
        l.bottom_comb.emplace_back(cj.x() - 0.6 * rj, y);
        l.bottom_comb.emplace_back(cj.x() + 0.6 * rj, y);
        if (k < 2) {
            l.right_comb.emplace_back(back_x, ci.y() - 0.6 * ri);
            l.bottom_comb.emplace_back(cj.x() + 0.6 * rj, back_y);
        }
    }
    // Only lattice neighbours touch: a diagonal pair is sqrt(2) apart in the square lattice.
    for (int i = 0; i < 9; ++i)
        for (int j = i + 1; j < 9; ++j) {
            const bool neighbours = (j == i + 1 && j % 3 != 0) || j == i + 3;
            const double gap = (l.centre[std::size_t(i)] - l.centre[std::size_t(j)]).norm() -
                               l.radius[std::size_t(i)] - l.radius[std::size_t(j)];
            if (!neighbours && gap < 0.1 * radius)
                throw std::runtime_error("nine-disc layout: discs " + std::to_string(i + 1) +
                                         " and " + std::to_string(j + 1) +
                                         " come within 0.1 r without being neighbours");
        }
    return l;
}

} // namespace demefg::cases
