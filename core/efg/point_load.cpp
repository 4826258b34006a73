#include "efg/point_load.hpp"

#include <stdexcept>

namespace demefg::efg {

void add_point_load(const MlsApproximation& approximation, const Eigen::Vector2d& x0,
                    const Eigen::Vector2d& force, Eigen::VectorXd& force_vector) {
    if (force_vector.size() != 2 * approximation.nodes().size())
        throw std::invalid_argument(
            "efg point load: force vector size " + std::to_string(force_vector.size()) +
            " differs from 2N = " + std::to_string(2 * approximation.nodes().size()));
    add_point_load(approximation.evaluate(x0), force, force_vector);
}

void add_point_load(const ShapeValues& shape, const Eigen::Vector2d& force,
                    Eigen::VectorXd& force_vector) {
    for (int a = 0; a < shape.size(); ++a)
        force_vector.segment<2>(2 * shape.nodes[a]) += shape.phi[a] * force;
}

Eigen::VectorXd point_load_vector(const MlsApproximation& approximation, const Eigen::Vector2d& x0,
                                  const Eigen::Vector2d& force) {
    Eigen::VectorXd f = Eigen::VectorXd::Zero(2 * approximation.nodes().size());
    add_point_load(approximation, x0, force, f);
    return f;
}

} // namespace demefg::efg
