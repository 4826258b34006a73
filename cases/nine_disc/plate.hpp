// The deformable left wall of the nine-disc test (thesis §6.4.2.1, Fig. 6-12): an EFG strip
// plate 50 x 300 x 1 (plane stress), E = 2.1e14 (also 2.1e13, 2.1e12, 1e10), nu = 0.3,
// rho = 2000, undamped, fixed at its top and bottom edges, 3 x 11 nodes, cubic-spline
// weights; consistent units without names, as the thesis gives them.
//
// Placement: the plate's right edge is the left wall's plane, so it spans
// x in [left - width, left], y in [bottom, top] of the layout; its right edge's nodes, top to
// bottom, are the chain the discs touch (coupling::EfgBoundary; disc 4 meets the node at
// y = 150, a disc-point contact, discs 1 and 7 the segments between the nodes at y = 240 / 270
// and 30 / 60: the thesis's "disc-segment and disc-point contact").
// Node numbering (thesis Table 6-2, Fig. 6-15, not drawn in the text; this project's reading):
// column by column from the left, each from the top down, so nodes 1, 11, 12, 22, 23, 33 are
// the corners and mid-edge nodes on the fixed edges (the table's near-zero entries) and
// 23-33 the loaded edge.
#pragma once

#include "efg/assembly.hpp"
#include "efg/mls_shape.hpp"
#include "efg/nodes.hpp"
#include "efg/quadrature.hpp"
#include "efg/sparsity.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace demefg::cases {

struct NineDiscPlateParameters {
    double width = 50.0, thickness = 1.0; ///< L1, D (the height is the layout's)
    double youngs_modulus = 2.1e14;       ///< E
    double poisson_ratio = 0.3;           ///< nu (plane stress)
    double density = 2000.0;              ///< rho
    int nodes_x = 3, nodes_y = 11;        ///< the thesis's 3 x 11
    int gauss_order = 4;                  ///< per cell and axis
    double d_max = 2.0;                   ///< support half-width / node spacing
    std::string enforcement = "penalty";  ///< of u = 0 on the top and bottom: penalty | nitsche
    double penalty_factor = 1e5;          ///< alpha / E [1/length] (thesis: 1e5)
    double nitsche_factor = 100.0;        ///< beta h / E [-]
};

/// The discretised plate: stiffness with the supports' conditions, consistent mass, and the
/// chain of its right edge. Not movable (the approximation points at the nodes). Throws
/// std::invalid_argument naming a bad parameter.
struct NineDiscPlate {
    NineDiscPlate(const NineDiscPlateParameters& p, double left, double bottom, double top);
    NineDiscPlateParameters parameters;
    efg::Rectangle domain;
    efg::NodeSet nodes;
    efg::MlsApproximation mls;
    efg::BlockPattern pattern;
    Eigen::Matrix3d elasticity;
    efg::SparseMatrix stiffness, mass;
    std::vector<int> chain; ///< the right edge's nodes, top to bottom
    /// The node of the thesis's number n (1-based, column by column from the left, top down).
    int node_of_thesis_number(int n) const;
};

} // namespace demefg::cases
