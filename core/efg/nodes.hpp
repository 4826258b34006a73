// EFG nodes and their rectangular supports, with a bucket-grid range search.
//
// The nodes carry the unknowns of the method: nodal PARAMETERS u_I, not displacements
// (MLS shape functions have no Kronecker delta property, thesis eq. 2.14). The displacement
// at any point is u^h(x) = sum_I phi_I(x) u_I (see field.hpp).
#pragma once

#include <Eigen/Dense>

#include <vector>

namespace demefg::efg {

/// An axis-aligned rectangle [x_min, x_max] x [y_min, y_max] [m].
struct Rectangle {
    double x_min = 0.0, x_max = 0.0, y_min = 0.0, y_max = 0.0;
    double width() const { return x_max - x_min; }
    double height() const { return y_max - y_min; }
};

/// Throws std::invalid_argument unless width and height are positive and finite.
void validate(const Rectangle& domain);

/// Nodes with per-node support half-widths d_mx = d_max c_xI, d_my = d_max c_yI [m]
/// (thesis eq. 6.7-6.8). Immutable after construction.
class NodeSet {
  public:
    /// positions [m]; support_x, support_y: half-widths [m] > 0, one per node.
    NodeSet(std::vector<Eigen::Vector2d> positions, std::vector<double> support_x,
            std::vector<double> support_y);

    int size() const { return int(positions_.size()); }
    const Eigen::Vector2d& position(int node) const { return positions_[node]; }
    double support_x(int node) const { return support_x_[node]; }
    double support_y(int node) const { return support_y_[node]; }

    /// The nodes whose open support contains x (|x - x_I| < d_mx and |y - y_I| < d_my),
    /// ascending, written into `nodes` (cleared first; its storage is reused).
    void nodes_covering(const Eigen::Vector2d& x, std::vector<int>& nodes) const;

    /// The nodes J (I included) whose support rectangle overlaps that of node I: the nodes
    /// that can share a quadrature point with I, ascending, written into `nodes`.
    void nodes_overlapping(int node, std::vector<int>& nodes) const;

  private:
    template <class Accept>
    void search(const Eigen::Vector2d& x, double reach_x, double reach_y, Accept accept,
                std::vector<int>& nodes) const;

    std::vector<Eigen::Vector2d> positions_;
    std::vector<double> support_x_, support_y_;
    double max_support_x_ = 0.0, max_support_y_ = 0.0;
    // Bucket grid: cell size = largest support half-width per axis.
    Eigen::Vector2d origin_;
    double cell_x_ = 0.0, cell_y_ = 0.0;
    int cells_x_ = 1, cells_y_ = 1;
    std::vector<int> cell_start_, cell_nodes_;
};

/// A regular grid of nodes_x x nodes_y nodes on `domain` with spacing c_x = width/(nodes_x-1),
/// c_y = height/(nodes_y-1) and support half-widths d_max c_x, d_max c_y.
/// Throws std::invalid_argument for nodes_x or nodes_y < 2, d_max <= 0, a degenerate domain.
NodeSet regular_node_grid(const Rectangle& domain, int nodes_x, int nodes_y, double d_max);

/// The regular grid with every coordinate that is not on the boundary moved by a uniform
/// random amount in [-perturbation, perturbation] times the spacing along its axis (nodes on
/// an edge slide along it, corners stay), supports as in the regular grid. The irregular
/// layout on which MLS error estimates are generic: a regular grid with symmetric weights
/// superconverges (see the h-convergence study). Deterministic for a given seed and build.
/// Throws std::invalid_argument as regular_node_grid, and for perturbation outside [0, 0.5)
/// (nodes could cross or coincide).
NodeSet perturbed_node_grid(const Rectangle& domain, int nodes_x, int nodes_y, double d_max,
                            double perturbation, unsigned seed);

} // namespace demefg::efg
