#include "efg/nodes.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

namespace demefg::efg {

namespace {
[[noreturn]] void reject(const std::string& what) {
    throw std::invalid_argument(what);
}

std::string number(double v) {
    std::ostringstream s;
    s.precision(10);
    s << v;
    return s.str();
}
} // namespace

void validate(const Rectangle& d) {
    if (!(std::isfinite(d.width()) && d.width() > 0.0))
        reject("efg domain: width = " + number(d.width()) +
               " is outside the allowed range (0, inf) m");
    if (!(std::isfinite(d.height()) && d.height() > 0.0))
        reject("efg domain: height = " + number(d.height()) +
               " is outside the allowed range (0, inf) m");
}

NodeSet::NodeSet(std::vector<Eigen::Vector2d> positions, std::vector<double> support_x,
                 std::vector<double> support_y)
    : positions_(std::move(positions)), support_x_(std::move(support_x)),
      support_y_(std::move(support_y)) {
    const std::size_t n = positions_.size();
    if (n == 0) reject("efg nodes: node count = 0 is outside the allowed range [1, inf)");
    if (support_x_.size() != n || support_y_.size() != n)
        reject("efg nodes: support size lists must have one entry per node (" + std::to_string(n) +
               ")");
    Eigen::Vector2d lo = positions_[0], hi = positions_[0];
    for (std::size_t i = 0; i < n; ++i) {
        if (!positions_[i].allFinite())
            reject("efg nodes: node " + std::to_string(i) + " has a non-finite position");
        if (!(support_x_[i] > 0.0) || !std::isfinite(support_x_[i]))
            reject("efg nodes: support_x of node " + std::to_string(i) + " = " +
                   number(support_x_[i]) + " is outside the allowed range (0, inf) m");
        if (!(support_y_[i] > 0.0) || !std::isfinite(support_y_[i]))
            reject("efg nodes: support_y of node " + std::to_string(i) + " = " +
                   number(support_y_[i]) + " is outside the allowed range (0, inf) m");
        lo = lo.cwiseMin(positions_[i]);
        hi = hi.cwiseMax(positions_[i]);
        max_support_x_ = std::max(max_support_x_, support_x_[i]);
        max_support_y_ = std::max(max_support_y_, support_y_[i]);
    }
    origin_ = lo;
    cell_x_ = max_support_x_;
    cell_y_ = max_support_y_;
    cells_x_ = 1 + int((hi.x() - lo.x()) / cell_x_);
    cells_y_ = 1 + int((hi.y() - lo.y()) / cell_y_);
    // Counting sort of the nodes into cells (compressed storage, no per-cell vectors).
    std::vector<int> cell_of(n);
    cell_start_.assign(std::size_t(cells_x_) * cells_y_ + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
        const int cx = std::min(cells_x_ - 1, int((positions_[i].x() - lo.x()) / cell_x_));
        const int cy = std::min(cells_y_ - 1, int((positions_[i].y() - lo.y()) / cell_y_));
        cell_of[i] = cy * cells_x_ + cx;
        ++cell_start_[cell_of[i] + 1];
    }
    for (std::size_t c = 1; c < cell_start_.size(); ++c)
        cell_start_[c] += cell_start_[c - 1];
    cell_nodes_.resize(n);
    std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
        cell_nodes_[fill[cell_of[i]]++] = int(i);
}

template <class Accept>
void NodeSet::search(const Eigen::Vector2d& x, double reach_x, double reach_y, Accept accept,
                     std::vector<int>& nodes) const {
    nodes.clear();
    const auto clamp_x = [&](double v) {
        return std::clamp(int(std::floor((v - origin_.x()) / cell_x_)), 0, cells_x_ - 1);
    };
    const auto clamp_y = [&](double v) {
        return std::clamp(int(std::floor((v - origin_.y()) / cell_y_)), 0, cells_y_ - 1);
    };
    const int x0 = clamp_x(x.x() - reach_x), x1 = clamp_x(x.x() + reach_x);
    const int y0 = clamp_y(x.y() - reach_y), y1 = clamp_y(x.y() + reach_y);
    for (int cy = y0; cy <= y1; ++cy)
        for (int cx = x0; cx <= x1; ++cx) {
            const int c = cy * cells_x_ + cx;
            for (int k = cell_start_[c]; k < cell_start_[c + 1]; ++k)
                if (accept(cell_nodes_[k])) nodes.push_back(cell_nodes_[k]);
        }
    std::sort(nodes.begin(), nodes.end());
}

void NodeSet::nodes_covering(const Eigen::Vector2d& x, std::vector<int>& nodes) const {
    search(
        x, max_support_x_, max_support_y_,
        [&](int i) {
            return std::abs(x.x() - positions_[i].x()) < support_x_[i] &&
                   std::abs(x.y() - positions_[i].y()) < support_y_[i];
        },
        nodes);
}

void NodeSet::nodes_overlapping(int node, std::vector<int>& nodes) const {
    const Eigen::Vector2d& p = positions_[node];
    search(
        p, support_x_[node] + max_support_x_, support_y_[node] + max_support_y_,
        [&](int j) {
            return std::abs(p.x() - positions_[j].x()) < support_x_[node] + support_x_[j] &&
                   std::abs(p.y() - positions_[j].y()) < support_y_[node] + support_y_[j];
        },
        nodes);
}

NodeSet regular_node_grid(const Rectangle& domain, int nodes_x, int nodes_y, double d_max) {
    validate(domain);
    if (nodes_x < 2)
        reject("efg nodes: nodes_x = " + std::to_string(nodes_x) +
               " is outside the allowed range [2, inf)");
    if (nodes_y < 2)
        reject("efg nodes: nodes_y = " + std::to_string(nodes_y) +
               " is outside the allowed range [2, inf)");
    if (!(d_max > 0.0) || !std::isfinite(d_max))
        reject("efg nodes: d_max = " + number(d_max) + " is outside the allowed range (0, inf)");
    const double cx = domain.width() / (nodes_x - 1), cy = domain.height() / (nodes_y - 1);
    std::vector<Eigen::Vector2d> p;
    p.reserve(std::size_t(nodes_x) * nodes_y);
    for (int j = 0; j < nodes_y; ++j)
        for (int i = 0; i < nodes_x; ++i)
            // The last row and column sit exactly on the boundary (no round-off drift).
            p.emplace_back(i == nodes_x - 1 ? domain.x_max : domain.x_min + i * cx,
                           j == nodes_y - 1 ? domain.y_max : domain.y_min + j * cy);
    const std::size_t n = p.size();
    return NodeSet(std::move(p), std::vector<double>(n, d_max * cx),
                   std::vector<double>(n, d_max * cy));
}

NodeSet perturbed_node_grid(const Rectangle& domain, int nodes_x, int nodes_y, double d_max,
                            double perturbation, unsigned seed) {
    if (!(perturbation >= 0.0 && perturbation < 0.5))
        reject("efg nodes: node_perturbation = " + number(perturbation) +
               " is outside the allowed range [0, 0.5)");
    const NodeSet grid = regular_node_grid(domain, nodes_x, nodes_y, d_max);
    const double cx = domain.width() / (nodes_x - 1), cy = domain.height() / (nodes_y - 1);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> shift(-perturbation, perturbation);
    std::vector<Eigen::Vector2d> p;
    std::vector<double> sx, sy;
    for (int node = 0; node < grid.size(); ++node) {
        const int i = node % nodes_x, j = node / nodes_x;
        Eigen::Vector2d x = grid.position(node);
        const double dx = shift(rng), dy = shift(rng); // two draws per node, always
        if (i > 0 && i < nodes_x - 1) x.x() += dx * cx;
        if (j > 0 && j < nodes_y - 1) x.y() += dy * cy;
        p.push_back(x);
        sx.push_back(grid.support_x(node));
        sy.push_back(grid.support_y(node));
    }
    return NodeSet(std::move(p), std::move(sx), std::move(sy));
}

} // namespace demefg::efg
