// Shared pieces of the EFG cantilever studies (cantilever_efg_study_*.cpp): the discretised
// beam built from physical parameters, its error norms against the Timoshenko & Goodier
// solution, the thesis beam (§6.4.1) and the figure helpers. The studies themselves are
// declared in cases/cantilever_efg/cantilever.hpp.
//
// Error model used for the acceptance bands: MLS with a linear basis is first-order
// consistent, so for a smooth solution ||u - u^h||_L2 = O(h^2) and the energy norm O(h);
// penalty conditions add an O(E / (alpha h)) inconsistency, Gauss quadrature of the
// rational shape functions an error that falls with the order but is never exactly zero.
#pragma once

#include "cases/cantilever_efg/cantilever.hpp"
#include "cases/framework/study.hpp"
#include "oracles/beam/cantilever_timoshenko.hpp"

#include "efg/assembly.hpp"
#include "efg/material.hpp"

#include <chrono>
#include <sstream>
#include <string>
#include <vector>

namespace demefg::cases::efg_study {

using Clock = std::chrono::steady_clock;

inline std::string fmt_digits(double v, int precision = 4) {
    std::ostringstream s;
    s.precision(precision);
    s << v;
    return s.str();
}

inline oracle::CantileverBeam oracle_beam(const CantileverEfgParameters& p) {
    return {p.length,        p.depth, p.thickness,        p.youngs_modulus,
            p.poisson_ratio, p.load,  p.plane == "strain"};
}

/// The discretised beam: nodes, approximation, cells, stiffness with the x = 0 conditions
/// (penalty or Nitsche), and the force vector: the parabolic end shear, plus the exact
/// displacements at x = 0 if `exact_displacement_at_root` (else u = 0 there: a clamp).
/// Not movable (the approximation points at the nodes). Throws std::invalid_argument for
/// bad parameters (one line naming the parameter).
struct BeamModel {
    BeamModel(const CantileverEfgParameters& p, bool exact_displacement_at_root);
    CantileverEfgParameters parameters;
    efg::Rectangle domain;
    efg::NodeSet nodes;
    efg::MlsApproximation mls;
    efg::BlockPattern pattern;
    efg::Elasticity material;
    Eigen::Matrix3d elasticity;
    std::vector<efg::QuadraturePoint> cells;
    std::vector<efg::BoundaryPoint> root, tip;
    efg::SparseMatrix stiffness;
    Eigen::VectorXd force;
};

struct ErrorNorms {
    double l2 = 0.0, energy = 0.0, max_stress = 0.0;
};

/// Relative L2 and energy-norm errors of the nodal parameters u against the exact solution,
/// and the largest stress error relative to max |sigma_xx|.
ErrorNorms error_norms(const BeamModel& m, const Eigen::VectorXd& u);

/// The worst moment-matrix condition number over the model's Gauss points.
double worst_condition(const BeamModel& m);

/// The thesis beam (§6.4.1): 1 x 0.2 m, t = 0.025 m, E = 2.1e8 Pa, nu = 0.3, rho = 2000 kg/m^3,
/// end shear P = 100 N, 20 x 4 nodes.
CantileverEfgParameters thesis_beam();

/// The beam clamped at x = 0 (u = 0 on the whole edge by the chosen enforcement), with the
/// consistent mass and the tip mass at (L, 0) if any.
struct ClampedBeam {
    explicit ClampedBeam(const CantileverEfgParameters& p);
    BeamModel model;
    efg::SparseMatrix mass;
};

/// A curve of a figure (see Curve), optionally restricted to the rows where filter_column
/// equals filter_value.
Curve curve(std::string table, std::string x, std::string y, std::string title,
            std::string filter_column = {}, std::string filter_value = {});

/// A figure with logarithmic x and y axes.
Figure log_log(std::string name, std::string title, std::string x, std::string y);

} // namespace demefg::cases::efg_study
