#include "efg/point_mass.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace demefg::efg {

SparseMatrix point_mass_matrix(const MlsApproximation& approximation, const BlockPattern& pattern,
                               const Eigen::Vector2d& x0, double mass) {
    if (!(mass >= 0.0) || !std::isfinite(mass)) {
        std::ostringstream m;
        m << "efg point mass: mass = " << mass << " is outside the allowed range [0, inf) kg";
        throw std::invalid_argument(m.str());
    }
    BlockAssembler assembler(pattern);
    const ShapeValues s = approximation.evaluate(x0);
    assembler.add_point(s, [&](int a, int b) {
        return Eigen::Matrix2d((mass * s.phi[a] * s.phi[b]) * Eigen::Matrix2d::Identity());
    });
    return assembler.matrix();
}

} // namespace demefg::efg
