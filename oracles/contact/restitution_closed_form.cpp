// Closed-form restitution results for one normal contact without gravity (SI units).
#include "oracles/contact/restitution_closed_form.hpp"

#include "oracles/common/argument_checks.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>

namespace demefg::oracle {
namespace {

using detail::require;
using detail::require_positive;

constexpr double pi = std::numbers::pi;
constexpr double sqrt5 = 2.23606797749978969640917366873128; // sqrt(5), Antypov & Elliott

// Below this distance |1 - zeta| the no-tension half duration is summed as a series.
constexpr double critical_series_half_width = 1e-3;
constexpr int max_series_terms = 60;

/// sqrt(1 - zeta^2) without cancellation near zeta = 1 (1 - zeta is exact there).
double complementary_root(double zeta) {
    return std::sqrt((1.0 - zeta) * (1.0 + zeta));
}

/// The dimensionless half duration h(zeta) = omega0 t_c / 2 of the linear `no_tension`
/// contact, which ends where delta_ddot = 0 (zero total force when g = 0).
///
/// Derivation. delta'' + 2 zeta omega0 delta' + omega0^2 delta = 0, delta(0) = 0,
/// delta'(0) = V.
/// - zeta < 1: delta = (V/omega_d) e^{-zeta omega0 t} sin(omega_d t), omega_d = omega0
///   sqrt(1 - zeta^2). With zeta = cos(psi), delta'' is proportional to
///   -sin(omega_d t - 2 psi), so the force first vanishes at omega_d t = 2 psi = 2 acos(zeta)
///   = pi - 2 asin(zeta) (Schwager & Poeschel 2007, Granular Matter 9, 465, eq. for t_c).
///   h = acos(zeta) / sqrt(1 - zeta^2).
/// - zeta > 1: lambda_{1,2} = -omega0 (zeta -/+ q), q = sqrt(zeta^2 - 1),
///   delta = V (e^{lambda1 t} - e^{lambda2 t}) / (lambda1 - lambda2); delta'' = 0 where
///   lambda1^2 e^{lambda1 t} = lambda2^2 e^{lambda2 t}, i.e.
///   t = 2 ln(lambda2/lambda1)/(lambda1 - lambda2) = ln((zeta+q)/(zeta-q))/(omega0 q)
///   = 2 acosh(zeta)/(omega0 q), since (zeta+q)(zeta-q) = 1.  h = acosh(zeta)/q.
/// - zeta = 1: delta = V t e^{-omega0 t}, delta'' = V omega0 e^{-omega0 t}(omega0 t - 2),
///   t = 2/omega0, h = 1.
/// The three are one analytic function, h = 2F1(1, 1; 3/2; (1 - zeta)/2) (with
/// zeta = cos(2a): a/(sin a cos a) = 2F1(1, 1; 3/2; sin^2 a)); near zeta = 1 its power series
/// sum_n n!/(3/2)_n z^n, z = (1 - zeta)/2, avoids the 0/0 of the closed forms.
double no_tension_half_duration(double zeta) {
    const double distance = zeta - 1.0;
    if (std::abs(distance) < critical_series_half_width) {
        const double z = -0.5 * distance;
        double term = 1.0;
        double sum = 1.0;
        for (int n = 0; n < max_series_terms; ++n) {
            term *= z * (n + 1.0) / (n + 1.5); // ratio of consecutive terms n!/(3/2)_n z^n
            sum += term;
            if (std::abs(term) <= std::numeric_limits<double>::epsilon() * sum) break;
        }
        return sum;
    }
    if (zeta < 1.0) return std::acos(zeta) / complementary_root(zeta);
    return std::acosh(zeta) / std::sqrt((zeta - 1.0) * (zeta + 1.0));
}

/// 2 * integral_0^1 dx / sqrt(1 - x^{5/2}) = t_c V / delta_max for the elastic Hertz impact
/// (Johnson 1985, Contact Mechanics, §11.4): from the energy integral
/// delta'^2 = V^2 (1 - (delta/delta_max)^{5/2}), t_c = 2 int_0^delta_max d delta / delta'.
/// Computed once by GSL QAGS, which handles the integrable 1/sqrt(1 - x) end singularity.
double hertz_contact_time_factor() {
    static const double factor = [] {
        constexpr double exponent = 2.5; // Hertz: elastic energy ~ delta^{5/2}
        constexpr double relative_tolerance = 1e-12;
        constexpr std::size_t workspace_intervals = 1000;
        gsl_function integrand;
        integrand.function = [](double x, void*) {
            // 1 - x^{5/2} as -expm1(2.5 ln x): no cancellation as x -> 1
            return 1.0 / std::sqrt(-std::expm1(exponent * std::log(x)));
        };
        integrand.params = nullptr;

        gsl_error_handler_t* previous = gsl_set_error_handler_off();
        std::unique_ptr<gsl_integration_workspace, decltype(&gsl_integration_workspace_free)>
            workspace(gsl_integration_workspace_alloc(workspace_intervals),
                      &gsl_integration_workspace_free);
        double integral = 0.0;
        double error_estimate = 0.0;
        const int status = workspace
                               ? gsl_integration_qags(&integrand, 0.0, 1.0, 0.0, relative_tolerance,
                                                      workspace_intervals, workspace.get(),
                                                      &integral, &error_estimate)
                               : GSL_ENOMEM;
        gsl_set_error_handler(previous);
        if (status != GSL_SUCCESS) {
            throw std::runtime_error(std::string("gsl_integration_qags failed for the Hertz "
                                                 "contact-time integral: ") +
                                     gsl_strerror(status));
        }
        return 2.0 * integral;
    }();
    return factor;
}

} // namespace

double kawaguchi_restitution(double damping_ratio) {
    require(damping_ratio >= 0.0 && damping_ratio < 1.0, "damping_ratio", damping_ratio, "[0, 1)");
    // Kawaguchi et al. (1992): e = exp(-zeta pi / sqrt(1 - zeta^2)); thesis eq. 4.1
    return std::exp(-damping_ratio * pi / complementary_root(damping_ratio));
}

double kawaguchi_damping_ratio(double restitution) {
    require(restitution > 0.0 && restitution <= 1.0, "restitution", restitution, "(0, 1]");
    const double log_e = std::log(restitution);
    // inverse of Kawaguchi et al. (1992): zeta = -ln e / sqrt(pi^2 + ln^2 e)
    return -log_e / std::hypot(pi, log_e);
}

double linear_full_contact_duration(double damping_ratio, double natural_frequency) {
    require(damping_ratio >= 0.0 && damping_ratio < 1.0, "damping_ratio", damping_ratio, "[0, 1)");
    require_positive("natural_frequency", natural_frequency);
    // half period of the damped oscillation: t_c = pi / omega_d, omega_d = omega0 sqrt(1-zeta^2)
    return pi / (natural_frequency * complementary_root(damping_ratio));
}

double linear_no_tension_restitution(double damping_ratio) {
    detail::require_non_negative("damping_ratio", damping_ratio);
    // e = |delta'(t_c)| / V = exp(-zeta omega0 t_c) on every branch (Schwager & Poeschel
    // 2007, Granular Matter 9, 465; for zeta >= 1, delta'(t_c) = -V e^{lambda2 t} lambda2/lambda1
    // = -V e^{-zeta omega0 t_c}); omega0 t_c = 2 h(zeta)
    return std::exp(-2.0 * damping_ratio * no_tension_half_duration(damping_ratio));
}

double linear_no_tension_contact_duration(double damping_ratio, double natural_frequency) {
    detail::require_non_negative("damping_ratio", damping_ratio);
    require_positive("natural_frequency", natural_frequency);
    // t_c = (pi - 2 asin zeta)/omega_d for zeta < 1 (Schwager & Poeschel 2007), continued
    // analytically through zeta = 1 (t_c = 2/omega0) to 2 acosh(zeta)/(omega0 sqrt(zeta^2-1))
    return 2.0 * no_tension_half_duration(damping_ratio) / natural_frequency;
}

HertzImpact hertz_impact(double effective_modulus, double effective_radius, double effective_mass,
                         double impact_speed) {
    require_positive("effective_modulus", effective_modulus);
    require_positive("effective_radius", effective_radius);
    require_positive("effective_mass", effective_mass);
    require_positive("impact_speed", impact_speed);
    const double modulus_root_radius = effective_modulus * std::sqrt(effective_radius);
    HertzImpact impact{};
    // Johnson (1985) §11.4, energy balance m V^2/2 = (8/15) E* sqrt(R*) delta_max^{5/2}:
    // delta_max = (15 m* V^2 / (16 E* sqrt(R*)))^{2/5}
    impact.max_overlap = std::pow(
        15.0 * effective_mass * impact_speed * impact_speed / (16.0 * modulus_root_radius), 0.4);
    // Hertz force at the peak overlap: F = (4/3) E* sqrt(R*) delta^{3/2} (Johnson 1985 §4.2)
    impact.max_force = 4.0 / 3.0 * modulus_root_radius * std::pow(impact.max_overlap, 1.5);
    // Johnson (1985) §11.4: t_c = 2.9432 delta_max / V (factor by quadrature)
    impact.contact_duration = hertz_contact_time_factor() * impact.max_overlap / impact_speed;
    return impact;
}

double pfc_hertz_stiffness(double shear_modulus, double poisson_ratio, double pfc_radius) {
    require_positive("shear_modulus", shear_modulus);
    require(poisson_ratio > -1.0 && poisson_ratio <= 0.5, "poisson_ratio", poisson_ratio,
            "(-1, 0.5]");
    require_positive("pfc_radius", pfc_radius);
    // Itasca PFC3D Hertz-Mindlin contact model, normal stiffness: k_H = 2 G sqrt(2 R~) / (3 (1 -
    // nu))
    return 2.0 * shear_modulus * std::sqrt(2.0 * pfc_radius) / (3.0 * (1.0 - poisson_ratio));
}

double antypov_elliott_alpha(double restitution) {
    require(restitution > 0.0 && restitution <= 1.0, "restitution", restitution, "(0, 1]");
    const double log_e = std::log(restitution);
    // Antypov & Elliott (2011) EPL 94, 50004: alpha = sqrt(5) (-ln e)/sqrt(pi^2 + ln^2 e)
    return sqrt5 * (-log_e) / std::hypot(pi, log_e);
}

double antypov_elliott_restitution(double tsuji_alpha) {
    require(tsuji_alpha >= 0.0 && tsuji_alpha < sqrt5, "tsuji_alpha", tsuji_alpha, "[0, sqrt(5))");
    // Antypov & Elliott (2011) solved for e: with z = alpha/sqrt(5),
    // e = exp(-z pi / sqrt(1 - z^2))
    const double z = tsuji_alpha / sqrt5;
    return std::exp(-z * pi / complementary_root(z));
}

double hertz_no_tension_restitution(double tsuji_alpha) {
    require(tsuji_alpha >= 0.0 && std::isfinite(tsuji_alpha), "tsuji_alpha", tsuji_alpha,
            "[0, inf)");
    // Antypov & Elliott (2011) substitution: the same linear oscillator as for `full`, now
    // ended at zero force (Schwager & Poeschel 2007 for the linear no_tension contact).
    return linear_no_tension_restitution(tsuji_alpha / sqrt5);
}

} // namespace demefg::oracle
