#include "oracles/beam/cantilever_frequencies.hpp"

#include "oracles/common/brent_root.hpp"

#include <Eigen/Dense>
#include <gsl/gsl_errno.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>

namespace demefg::oracle {

namespace {

void validate(const BeamSection& b, bool timoshenko) {
    const auto positive = [](const char* name, double v) {
        if (!(v > 0.0))
            throw std::invalid_argument(std::string("beam frequency oracle: ") + name + " = " +
                                        std::to_string(v) +
                                        " is outside the allowed range (0, inf)");
    };
    positive("length", b.length);
    positive("youngs_modulus", b.youngs_modulus);
    positive("density", b.density);
    positive("area", b.area);
    positive("second_moment", b.second_moment);
    if (timoshenko) {
        positive("shear_modulus", b.shear_modulus);
        positive("shear_coefficient", b.shear_coefficient);
    }
}

// Determinant of the Timoshenko boundary-condition matrix at omega (rows scaled by
// positive factors, which keeps the sign).
double timoshenko_determinant(const BeamSection& b, double omega) {
    const double E = b.youngs_modulus, kG = b.shear_coefficient * b.shear_modulus;
    const double rho = b.density, A = b.area, I = b.second_moment, L = b.length;
    const double w2 = omega * omega;
    const double k = rho * w2 / kG;
    const double bb = w2 * (rho / E + rho / kG);
    const double c0 = rho * A * w2 * (rho * I * w2 - kG * A) / (kG * A * E * I);
    const double root = std::sqrt(bb * bb - 4.0 * c0);
    const double a = std::sqrt(0.5 * (-bb + root)), be = std::sqrt(0.5 * (bb + root));
    const double ga = (a * a + k) / a, gb = (k - be * be) / be; // psi amplitudes per w term
    const double ch = std::cosh(a * L), sh = std::sinh(a * L);
    const double cs = std::cos(be * L), sn = std::sin(be * L);
    Eigen::Matrix4d m;
    m << 1.0, 0.0, 1.0, 0.0, // w(0) = 0
        0.0, ga, 0.0, -gb,   // psi(0) = 0
        (a * a + k) * ch / ch, (a * a + k) * sh / ch, (k - be * be) * cs / ch,
        (k - be * be) * sn / ch, // psi'(L) = 0
        -(k / a) * sh / ch, -(k / a) * ch / ch, -(k / be) * sn / ch, (k / be) * cs / ch; // w' - psi
    return m.determinant();
}

} // namespace

double rectangular_shear_coefficient(double nu) {
    return 10.0 * (1.0 + nu) / (12.0 + 11.0 * nu);
}

std::vector<double> euler_bernoulli_cantilever_eigenvalues(int count) {
    if (count < 1)
        throw std::invalid_argument("beam frequency oracle: count = " + std::to_string(count) +
                                    " is outside the allowed range [1, inf)");
    // (1 + cos z cosh z) / cosh z: the same roots, bounded for large z.
    const auto f = [](double z) { return 1.0 / std::cosh(z) + std::cos(z); };
    std::vector<double> roots;
    for (int k = 1; k <= count; ++k) {
        const double centre = (2 * k - 1) * std::numbers::pi / 2.0;
        roots.push_back(detail::brent_root(f, centre - 0.5, centre + 0.5, "beam frequency oracle"));
    }
    return roots;
}

std::vector<double> euler_bernoulli_cantilever_frequencies(const BeamSection& b, int count) {
    validate(b, false);
    const double c = std::sqrt(b.youngs_modulus * b.second_moment / (b.density * b.area));
    std::vector<double> out;
    for (double z : euler_bernoulli_cantilever_eigenvalues(count))
        out.push_back(z * z / (b.length * b.length) * c);
    return out;
}

std::vector<double> timoshenko_cantilever_frequencies(const BeamSection& b, int count) {
    validate(b, true);
    const double cutoff =
        std::sqrt(b.shear_coefficient * b.shear_modulus * b.area / (b.density * b.second_moment));
    // Timoshenko frequencies lie below the Euler-Bernoulli ones; scan upward from well below
    // the first in steps of 0.2 % (adjacent cantilever frequencies differ by a factor > 1.5,
    // so no step can straddle two roots).
    const double start = 1e-2 * euler_bernoulli_cantilever_frequencies(b, 1)[0];
    const auto det = [&](double w) { return timoshenko_determinant(b, w); };
    std::vector<double> out;
    double lo = start, f_lo = det(lo);
    while (int(out.size()) < count) {
        const double hi = lo * 1.002;
        if (hi >= cutoff)
            throw std::runtime_error("timoshenko beam oracle: only " + std::to_string(out.size()) +
                                     " frequencies lie below the cut-off " +
                                     std::to_string(cutoff) + " rad/s");
        const double f_hi = det(hi);
        if (f_lo == 0.0 || f_lo * f_hi < 0.0)
            out.push_back(f_lo == 0.0 ? lo
                                      : detail::brent_root(det, lo, hi, "beam frequency oracle"));
        lo = hi;
        f_lo = f_hi;
    }
    return out;
}

} // namespace demefg::oracle
