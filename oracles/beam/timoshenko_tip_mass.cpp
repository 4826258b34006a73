#include "oracles/beam/timoshenko_tip_mass.hpp"

#include "oracles/beam/cantilever_tip_mass.hpp"
#include "oracles/common/brent_root.hpp"

#include <Eigen/Dense>
#include <gsl/gsl_integration.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

namespace demefg::oracle {

namespace {

void validate(const BeamSection& b, double tip_mass, int count) {
    auto positive = [](const char* name, double v) {
        if (!(v > 0.0) || !std::isfinite(v))
            throw std::invalid_argument(std::string("timoshenko tip-mass oracle: ") + name + " = " +
                                        std::to_string(v) +
                                        " is outside the allowed range (0, inf)");
    };
    positive("length", b.length);
    positive("youngs_modulus", b.youngs_modulus);
    positive("shear_modulus", b.shear_modulus);
    positive("density", b.density);
    positive("area", b.area);
    positive("second_moment", b.second_moment);
    positive("shear_coefficient", b.shear_coefficient);
    if (!(tip_mass >= 0.0) || !std::isfinite(tip_mass))
        throw std::invalid_argument(
            "timoshenko tip-mass oracle: tip_mass = " + std::to_string(tip_mass) +
            " is outside the allowed range [0, inf)");
    if (count < 1)
        throw std::invalid_argument("timoshenko tip-mass oracle: count = " + std::to_string(count) +
                                    " is outside [1, inf)");
}

/// The wavenumbers and the condition matrix at omega (below the cut-off).
struct Harmonic {
    double a = 0, b = 0, k = 0; // k = rho omega^2 / (kappa G)
    Eigen::Matrix4d conditions;
    /// w and psi of the coefficients C at x.
    double w(const Eigen::Vector4d& c, double x) const {
        return c(0) * std::cosh(a * x) + c(1) * std::sinh(a * x) + c(2) * std::cos(b * x) +
               c(3) * std::sin(b * x);
    }
    double psi(const Eigen::Vector4d& c, double x) const {
        // From kappa G A (w'' - psi') = -rho A omega^2 w: psi' = w'' + k w, integrated with
        // psi's constant fixed by the same equation (no rigid-body term).
        const double ga = (a * a + k) / a, gb = (k - b * b) / b;
        return ga * (c(0) * std::sinh(a * x) + c(1) * std::cosh(a * x)) +
               gb * (c(2) * std::sin(b * x) - c(3) * std::cos(b * x));
    }
};

Harmonic harmonic(const BeamSection& s, double tip_mass, double omega) {
    const double E = s.youngs_modulus, kG = s.shear_coefficient * s.shear_modulus;
    const double rho = s.density, A = s.area, I = s.second_moment, L = s.length;
    const double w2 = omega * omega;
    Harmonic h;
    h.k = rho * w2 / kG;
    const double bb = w2 * (rho / E + rho / kG);
    const double c0 = rho * A * w2 * (rho * I * w2 - kG * A) / (kG * A * E * I);
    const double root = std::sqrt(bb * bb - 4.0 * c0);
    h.a = std::sqrt(0.5 * (-bb + root));
    h.b = std::sqrt(0.5 * (bb + root));
    const double a = h.a, be = h.b, k = h.k;
    const double ga = (a * a + k) / a, gb = (k - be * be) / be;
    const double ch = std::cosh(a * L), sh = std::sinh(a * L);
    const double cs = std::cos(be * L), sn = std::sin(be * L);
    const double mass_term = tip_mass * w2 / (kG * A); // M omega^2 / (kappa G A) [1/m]
    // Rows: w(0) = 0; psi(0) = 0; psi'(L) = 0; (w' - psi)(L) - M omega^2 w(L) / (kappa G A) = 0
    // (the last two divided by cosh(aL), which keeps the determinant's sign).
    h.conditions << 1.0, 0.0, 1.0, 0.0, 0.0, ga, 0.0, -gb, (a * a + k), (a * a + k) * sh / ch,
        (k - be * be) * cs / ch, (k - be * be) * sn / ch, -(k / a) * sh / ch - mass_term,
        -(k / a) - mass_term * sh / ch, -(k / be) * sn / ch - mass_term * cs / ch,
        (k / be) * cs / ch - mass_term * sn / ch;
    return h;
}

double cutoff(const BeamSection& b) {
    return std::sqrt(b.shear_coefficient * b.shear_modulus * b.area /
                     (b.density * b.second_moment));
}

} // namespace

double timoshenko_static_tip_flexibility(const BeamSection& b) {
    validate(b, 0.0, 1);
    const double L = b.length;
    return L * L * L / (3.0 * b.youngs_modulus * b.second_moment) +
           L / (b.shear_coefficient * b.shear_modulus * b.area);
}

namespace {

/// The first `count` roots below the cut-off; with `required`, fewer is an error.
std::vector<double> scan_frequencies(const BeamSection& b, double tip_mass, int count,
                                     bool required) {
    validate(b, tip_mass, count);
    // Below every frequency: Rayleigh's tip-mass frequency bounds the Euler-Bernoulli first
    // from above, and shear lowers it by at most sqrt(1 + 3 E I / (kappa G A L^2)) (a few for
    // any beam no deeper than long); start a hundred times below and scan upward in steps of
    // 0.2 %.
    const double start = 1e-2 * rayleigh_tip_mass_frequency(b, tip_mass);
    const double top = cutoff(b);
    const auto det = [&](double w) { return harmonic(b, tip_mass, w).conditions.determinant(); };
    std::vector<double> out;
    double lo = start, f_lo = det(lo);
    while (int(out.size()) < count) {
        const double hi = lo * 1.002;
        if (hi >= top && !required) break;
        if (hi >= top)
            throw std::runtime_error(
                "timoshenko tip-mass oracle: only " + std::to_string(out.size()) +
                " frequencies lie below the cut-off " + std::to_string(top) + " rad/s");
        const double f_hi = det(hi);
        if (f_lo == 0.0 || f_lo * f_hi < 0.0)
            out.push_back(
                f_lo == 0.0 ? lo : detail::brent_root(det, lo, hi, "timoshenko tip-mass oracle"));
        lo = hi;
        f_lo = f_hi;
    }
    return out;
}

} // namespace

std::vector<double> timoshenko_tip_mass_frequencies(const BeamSection& b, double tip_mass,
                                                    int count) {
    return scan_frequencies(b, tip_mass, count, true);
}

std::vector<TipModalShare> timoshenko_tip_mass_modes(const BeamSection& b, double tip_mass,
                                                     int count) {
    std::vector<TipModalShare> out;
    const double L = b.length;
    std::unique_ptr<gsl_integration_glfixed_table, decltype(&gsl_integration_glfixed_table_free)>
        table(gsl_integration_glfixed_table_alloc(64), &gsl_integration_glfixed_table_free);
    for (double omega : scan_frequencies(b, tip_mass, count, false)) {
        const Harmonic h = harmonic(b, tip_mass, omega);
        // The null vector: the right singular vector of the smallest singular value.
        Eigen::JacobiSVD<Eigen::Matrix4d> svd(h.conditions, Eigen::ComputeFullV);
        const Eigen::Vector4d c = svd.matrixV().col(3);
        // Modal mass by 64-point Gauss-Legendre on 16 panels (the mode has at most `count`
        // half-waves; 1e-14 relative for the first dozen modes).
        double mass = 0.0;
        const int panels = 16;
        for (int p = 0; p < panels; ++p) {
            const double x0 = L * p / panels, x1 = L * (p + 1) / panels;
            for (std::size_t q = 0; q < 64; ++q) {
                double x = 0, weight = 0;
                gsl_integration_glfixed_point(x0, x1, q, &x, &weight, table.get());
                const double w = h.w(c, x), psi = h.psi(c, x);
                mass +=
                    weight * (b.density * b.area * w * w + b.density * b.second_moment * psi * psi);
            }
        }
        const double tip = h.w(c, L);
        mass += tip_mass * tip * tip;
        out.push_back({omega, tip * tip / (omega * omega * mass)});
    }
    return out;
}

} // namespace demefg::oracle
