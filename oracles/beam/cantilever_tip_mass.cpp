// Tip-mass cantilever: frequency equation, Rayleigh model and step response; see
// oracles/beam/cantilever_tip_mass.hpp for the equations and sources.
#include "oracles/beam/cantilever_tip_mass.hpp"

#include "oracles/common/brent_root.hpp"

#include "oracles/common/argument_checks.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include <cmath>
#include <cstddef>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>

namespace demefg::oracle {

namespace {

constexpr const char* oracle_name = "tip-mass cantilever oracle: ";

/// Throws "tip-mass cantilever oracle: name = value is outside the allowed range R" unless
/// `ok` (written so that NaN fails it).
void require(bool ok, const char* name, double value, const char* range) {
    if (!ok)
        throw std::invalid_argument(std::string(oracle_name) + name + " = " +
                                    detail::format_number(value) +
                                    " is outside the allowed range " + range);
}

void require_positive(const char* name, double value) {
    require(std::isfinite(value) && value > 0.0, name, value, "(0, inf)");
}

void require_non_negative(const char* name, double value) {
    require(std::isfinite(value) && value >= 0.0, name, value, "[0, inf)");
}

void require_count(const char* name, int value) {
    require(value >= 1, name, static_cast<double>(value), "[1, inf)");
}

void validate(const BeamSection& b) {
    require_positive("length", b.length);
    require_positive("youngs_modulus", b.youngs_modulus);
    require_positive("density", b.density);
    require_positive("area", b.area);
    require_positive("second_moment", b.second_moment);
}

/// mu = M / (rho A L) [-].
double mass_ratio(const BeamSection& b, double tip_mass) {
    return tip_mass / (b.density * b.area * b.length);
}

/// sqrt(E I / (rho A L^4)) [rad/s]: omega_k = z_k^2 times this.
double frequency_scale(const BeamSection& b) {
    const double L2 = b.length * b.length;
    return std::sqrt(b.youngs_modulus * b.second_moment / (b.density * b.area)) / L2;
}

/// sinh u - sin u without the cancellation of the direct difference for small u: the series
/// 2 sum_j u^(4j+3) / (4j+3)! below u = 1 (terms fall by u^4 / 10^4 at least), direct above.
double sinh_minus_sin(double u) {
    if (u >= 1.0) return std::sinh(u) - std::sin(u);
    const double u4 = u * u * u * u;
    double term = u * u * u / 6.0, sum = 0.0;
    for (int j = 0; j < 10 && term > 1e-18 * sum; ++j) {
        sum += term;
        term *= u4 / ((4 * j + 4) * (4 * j + 5) * (4 * j + 6) * (4 * j + 7));
    }
    return 2.0 * sum;
}

/// The mode shape phi(xi) at xi = x / L in [0, 1] for the root z (normalisation of the header:
/// phi = cosh u - cos u - s (sinh u - sin u), u = z xi). Two algebraically equal forms:
/// - z <= 1: direct, with cosh u - cos u = 2 (sinh^2(u/2) + sin^2(u/2)) and the series for
///   sinh u - sin u, so the O(u^2) shape keeps its relative accuracy as z -> 0 (large mu);
/// - z > 1: cosh u - s sinh u = exp(-u) - (s - 1) sinh u with s - 1 = c / (sinh z + sin z),
///   c = exp(-z) + cos z - sin z, and sinh u / (sinh z + sin z) written with exp(u - z), so
///   no cosh z ~ exp(z) / 2 is formed and subtracted (which would lose z / ln 10 digits).
double mode_shape(double z, double xi) {
    const double u = z * xi;
    if (z <= 1.0) {
        const double s = (std::cosh(z) + std::cos(z)) / (std::sinh(z) + std::sin(z));
        const double sh = std::sinh(0.5 * u), sn = std::sin(0.5 * u);
        return 2.0 * (sh * sh + sn * sn) - s * sinh_minus_sin(u);
    }
    const double e = std::exp(-z);
    // (sinh z + sin z) * 2 exp(-z), positive for z > 0.
    const double d = 1.0 - e * e + 2.0 * std::sin(z) * e;
    const double c = e + std::cos(z) - std::sin(z);
    const double s = 1.0 + 2.0 * e * c / d;
    const double sinh_ratio = (std::exp(u - z) - std::exp(-u - z)) / d;
    return std::exp(-u) - std::cos(u) + s * std::sin(u) - c * sinh_ratio;
}

/// int_0^1 phi(xi)^2 dxi for the root z, by GSL QAG (61-point Gauss-Kronrod, relative 1e-12).
double mode_shape_square_integral(double z) {
    constexpr double relative_tolerance = 1e-12;
    constexpr std::size_t workspace_intervals = 1000;
    gsl_function integrand;
    integrand.function = [](double xi, void* p) {
        const double phi = mode_shape(*static_cast<double*>(p), xi);
        return phi * phi;
    };
    integrand.params = &z;
    std::unique_ptr<gsl_integration_workspace, decltype(&gsl_integration_workspace_free)> workspace(
        gsl_integration_workspace_alloc(workspace_intervals), &gsl_integration_workspace_free);
    if (!workspace)
        throw std::runtime_error(std::string(oracle_name) +
                                 "gsl_integration_workspace_alloc failed");
    gsl_error_handler_t* previous = gsl_set_error_handler_off();
    double integral = 0.0, error_estimate = 0.0;
    const int status =
        gsl_integration_qag(&integrand, 0.0, 1.0, 0.0, relative_tolerance, workspace_intervals,
                            GSL_INTEG_GAUSS61, workspace.get(), &integral, &error_estimate);
    gsl_set_error_handler(previous);
    if (status != GSL_SUCCESS)
        throw std::runtime_error(std::string(oracle_name) +
                                 "gsl_integration_qag failed for the modal mass at b L = " +
                                 detail::format_number(z) + ": " + gsl_strerror(status));
    return integral;
}

} // namespace

std::vector<double> tip_mass_cantilever_eigenvalues(double mu, int count) {
    require_non_negative("mass_ratio", mu);
    require_count("count", count);
    // The frequency equation divided by cosh z: the same roots, bounded for large z.
    const auto f = [mu](double z) {
        return 1.0 / std::cosh(z) + std::cos(z) +
               mu * z * (std::cos(z) * std::tanh(z) - std::sin(z));
    };
    // Root k lies in (r_{k-1}, (2k - 1) pi / 2), r_j the j-th root of tan z = tanh z (r_0 = 0),
    // so adjacent roots are more than 3 pi / 4 - 0.01 > 2 apart and a scan step of pi / 256
    // cannot straddle two of them. The scan starts at z = 0, where f = 2 > 0, so the first
    // root ~ (3 / mu)^(1/4) is bracketed however large mu is; it ends beyond (2 count - 1) pi / 2.
    const double step = std::numbers::pi / 256.0;
    const double end = (count + 1) * std::numbers::pi;
    std::vector<double> roots;
    double lo = 0.0, f_lo = f(lo);
    while (static_cast<int>(roots.size()) < count && lo < end) {
        const double hi = lo + step, f_hi = f(hi);
        if (f_hi == 0.0)
            roots.push_back(hi);
        else if (f_lo * f_hi < 0.0)
            roots.push_back(detail::brent_root(f, lo, hi, "tip-mass cantilever oracle"));
        lo = hi;
        f_lo = f_hi;
    }
    if (static_cast<int>(roots.size()) < count)
        throw std::runtime_error(std::string(oracle_name) + "found only " +
                                 std::to_string(roots.size()) + " of " + std::to_string(count) +
                                 " roots below b L = " + detail::format_number(end));
    return roots;
}

std::vector<double> tip_mass_cantilever_frequencies(const BeamSection& beam, double tip_mass,
                                                    int count) {
    validate(beam);
    require_non_negative("tip_mass", tip_mass);
    require_count("count", count);
    const double scale = frequency_scale(beam);
    std::vector<double> out;
    for (double z : tip_mass_cantilever_eigenvalues(mass_ratio(beam, tip_mass), count))
        out.push_back(z * z * scale);
    return out;
}

double rayleigh_tip_mass_frequency(const BeamSection& beam, double tip_mass) {
    validate(beam);
    require_non_negative("tip_mass", tip_mass);
    const double L = beam.length;
    // The static shape w = (x/L)^2 (3 - x/L) / 2 gives int_0^L rho A w^2 dx = (33/140) rho A L.
    constexpr double distributed_mass_fraction = 33.0 / 140.0;
    const double stiffness = 3.0 * beam.youngs_modulus * beam.second_moment / (L * L * L);
    const double mass = tip_mass + distributed_mass_fraction * beam.density * beam.area * L;
    return std::sqrt(stiffness / mass);
}

namespace {

/// One mode's contribution to the tip deflection under a tip force P:
/// w = P flexibility (1 - cos omega t).
struct TipModalTerm {
    double omega = 0.0;       ///< omega_k [rad/s]
    double flexibility = 0.0; ///< phi_k(L)^2 / (omega_k^2 m_k) [m/N]
};

/// The first `modes` terms; arguments already validated.
std::vector<TipModalTerm> tip_modal_terms(const BeamSection& beam, double tip_mass, int modes) {
    const double mu = mass_ratio(beam, tip_mass);
    const double scale = frequency_scale(beam);
    // phi(L)^2 / (omega^2 m) with m = rho A L (int_0^1 phi^2 dxi + mu phi(1)^2) and
    // omega^2 = z^4 E I / (rho A L^4) is L^3 / (E I) phi(1)^2 / (z^4 (int + mu phi(1)^2)),
    // independent of the normalisation of phi.
    const double L = beam.length;
    const double beam_flexibility = L * L * L / (beam.youngs_modulus * beam.second_moment);
    std::vector<TipModalTerm> terms;
    for (double z : tip_mass_cantilever_eigenvalues(mu, modes)) {
        const double tip = mode_shape(z, 1.0);
        const double tip2 = tip * tip;
        const double z4 = z * z * z * z;
        terms.push_back({z * z * scale, beam_flexibility * tip2 /
                                            (z4 * (mode_shape_square_integral(z) + mu * tip2))});
    }
    return terms;
}

void validate_load_case(const BeamSection& beam, double tip_mass, double load, int modes) {
    validate(beam);
    require_non_negative("tip_mass", tip_mass);
    require(std::isfinite(load), "load", load, "(-inf, inf)");
    require_count("modes", modes);
}

} // namespace

double tip_mass_static_tip_deflection(const BeamSection& beam, double tip_mass, double load,
                                      int modes) {
    validate_load_case(beam, tip_mass, load, modes);
    double w = 0.0;
    for (const TipModalTerm& term : tip_modal_terms(beam, tip_mass, modes))
        w += load * term.flexibility;
    return w;
}

double tip_mass_step_response(const BeamSection& beam, double tip_mass, double load, double time,
                              int modes) {
    validate_load_case(beam, tip_mass, load, modes);
    require_non_negative("time", time);
    double w = 0.0;
    for (const TipModalTerm& term : tip_modal_terms(beam, tip_mass, modes)) {
        // 1 - cos(omega t) = 2 sin^2(omega t / 2): exact zero at t = 0, no cancellation near it.
        const double half = std::sin(0.5 * term.omega * time);
        w += load * term.flexibility * 2.0 * half * half;
    }
    return w;
}

} // namespace demefg::oracle
