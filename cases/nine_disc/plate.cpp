// The EFG plate of the deformable nine-disc test; see plate.hpp.
#include "cases/nine_disc/plate.hpp"

#include "efg/material.hpp"
#include "efg/nitsche.hpp"
#include "efg/penalty.hpp"

#include <algorithm>
#include <stdexcept>

namespace demefg::cases {

namespace {

efg::Rectangle plate_domain(const NineDiscPlateParameters& p, double left, double bottom,
                            double top) {
    if (!(p.width > 0.0) || !(top > bottom))
        throw std::invalid_argument("nine-disc plate: width and height must be positive");
    return {left - p.width, left, bottom, top};
}

} // namespace

NineDiscPlate::NineDiscPlate(const NineDiscPlateParameters& p, double left, double bottom,
                             double top)
    : parameters(p), domain(plate_domain(p, left, bottom, top)),
      nodes(efg::regular_node_grid(domain, p.nodes_x, p.nodes_y, p.d_max)),
      mls(nodes, {efg::MlsFormulation::orthogonal_basis, efg::BasisCoordinates::shifted_scaled}),
      pattern(nodes) {
    const efg::Elasticity material{p.youngs_modulus, p.poisson_ratio, p.thickness,
                                   efg::PlaneCondition::plane_stress};
    elasticity = efg::elasticity_matrix(material);
    const auto cells = efg::cell_quadrature(domain, p.nodes_x - 1, p.nodes_y - 1, p.gauss_order);
    stiffness = efg::stiffness_matrix(mls, pattern, cells, elasticity, p.thickness);
    mass = efg::mass_matrix(mls, pattern, cells, p.density, p.thickness);
    // The supports, u = 0 on the top and bottom edges (outward normals +y and -y).
    std::vector<efg::BoundaryPoint> supports = efg::segment_quadrature(
        {domain.x_max, domain.y_max}, {domain.x_min, domain.y_max}, p.nodes_x - 1, p.gauss_order);
    const auto bottom_edge = efg::segment_quadrature(
        {domain.x_min, domain.y_min}, {domain.x_max, domain.y_min}, p.nodes_x - 1, p.gauss_order);
    supports.insert(supports.end(), bottom_edge.begin(), bottom_edge.end());
    if (p.enforcement == "penalty") {
        // alpha = penalty_factor E per unit length (thesis eq. 6.22: alpha = 1e5 E).
        stiffness += efg::penalty_matrix(mls, pattern, supports,
                                         p.penalty_factor * p.youngs_modulus, {}, p.thickness);
    } else if (p.enforcement == "nitsche") {
        const double h =
            std::min(domain.width() / (p.nodes_x - 1), domain.height() / (p.nodes_y - 1));
        stiffness += efg::nitsche_matrix(mls, pattern, supports, elasticity,
                                         p.nitsche_factor * p.youngs_modulus / h, {}, p.thickness);
    } else {
        throw std::invalid_argument("nine-disc plate: enforcement = '" + p.enforcement +
                                    "' is not one of penalty|nitsche");
    }
    for (int j = p.nodes_y - 1; j >= 0; --j) // regular_node_grid: node i + j nodes_x
        chain.push_back(p.nodes_x - 1 + j * p.nodes_x);
}

int NineDiscPlate::node_of_thesis_number(int n) const {
    const int nx = parameters.nodes_x, ny = parameters.nodes_y;
    if (n < 1 || n > nx * ny)
        throw std::invalid_argument("nine-disc plate: node number " + std::to_string(n) +
                                    " is outside [1, " + std::to_string(nx * ny) + "]");
    const int column = (n - 1) / ny, from_top = (n - 1) % ny;
    return column + (ny - 1 - from_top) * nx;
}

} // namespace demefg::cases
