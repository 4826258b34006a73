#include "oracles/beam/cantilever_timoshenko.hpp"

#include <sstream>
#include <stdexcept>
#include <string>

namespace demefg::oracle {

void validate(const CantileverBeam& b) {
    const auto positive = [](const char* name, double v) {
        if (!(v > 0.0))
            throw std::invalid_argument(std::string("cantilever oracle: ") + name + " = " +
                                        std::to_string(v) +
                                        " is outside the allowed range (0, inf)");
    };
    positive("length", b.length);
    positive("depth", b.depth);
    positive("thickness", b.thickness);
    positive("youngs_modulus", b.youngs_modulus);
    const bool admissible =
        b.poisson_ratio > -1.0 && (b.plane_strain ? b.poisson_ratio < 0.5 : b.poisson_ratio <= 0.5);
    if (!admissible) {
        std::ostringstream m;
        m << "cantilever oracle: poisson_ratio = " << b.poisson_ratio
          << (b.plane_strain ? " is outside the allowed range (-1, 0.5) for plane strain"
                             : " is outside the allowed range (-1, 0.5]");
        throw std::invalid_argument(m.str());
    }
}

namespace {
// The (E, nu) that enter the plane-stress displacement formulas: E' = E/(1 - nu^2) and
// nu' = nu/(1 - nu) in plane strain.
struct DisplacementConstants {
    double E, nu;
};
DisplacementConstants displacement_constants(const CantileverBeam& b) {
    const double E = b.youngs_modulus, nu = b.poisson_ratio;
    if (!b.plane_strain) return {E, nu};
    return {E / (1.0 - nu * nu), nu / (1.0 - nu)};
}
} // namespace

std::array<double, 2> timoshenko_goodier_displacement(const CantileverBeam& b, double x, double y) {
    validate(b);
    const auto [E, nu] = displacement_constants(b);
    const double L = b.length, D = b.depth;
    const double c = b.load / (6.0 * E * b.second_moment());
    const double ux = -c * y * ((6.0 * L - 3.0 * x) * x + (2.0 + nu) * (y * y - D * D / 4.0));
    const double uy = c * (3.0 * nu * y * y * (L - x) + (4.0 + 5.0 * nu) * D * D * x / 4.0 +
                           (3.0 * L - x) * x * x);
    return {ux, uy};
}

std::array<double, 4> timoshenko_goodier_displacement_gradient(const CantileverBeam& b, double x,
                                                               double y) {
    validate(b);
    const auto [E, nu] = displacement_constants(b);
    const double L = b.length, D = b.depth;
    const double c = b.load / (6.0 * E * b.second_moment());
    const double dux_dx = -c * y * (6.0 * L - 6.0 * x);
    const double dux_dy = -c * ((6.0 * L - 3.0 * x) * x + (2.0 + nu) * (3.0 * y * y - D * D / 4.0));
    const double duy_dx =
        c * (-3.0 * nu * y * y + (4.0 + 5.0 * nu) * D * D / 4.0 + 6.0 * L * x - 3.0 * x * x);
    const double duy_dy = c * 6.0 * nu * y * (L - x);
    return {dux_dx, dux_dy, duy_dx, duy_dy};
}

std::array<double, 3> timoshenko_goodier_stress(const CantileverBeam& b, double x, double y) {
    validate(b);
    const double I = b.second_moment(), D = b.depth;
    return {-b.load * (b.length - x) * y / I, 0.0, b.load / (2.0 * I) * (D * D / 4.0 - y * y)};
}

} // namespace demefg::oracle
