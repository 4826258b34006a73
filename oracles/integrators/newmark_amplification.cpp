#include "oracles/integrators/newmark_amplification.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace demefg::oracle {

Eigen::Matrix3d newmark_amplification_matrix(double gamma, double beta, double omega_dt,
                                             double zeta) {
    Eigen::Matrix3d l, r;
    l << 1.0, 0.0, -beta, 0.0, 1.0, -gamma, omega_dt * omega_dt, 2.0 * zeta * omega_dt, 1.0;
    r << 1.0, 1.0, 0.5 - beta, 0.0, 1.0, 1.0 - gamma, 0.0, 0.0, 0.0;
    return l.partialPivLu().solve(r);
}

NewmarkSpectrum newmark_spectrum(double gamma, double beta, double omega_dt, double zeta) {
    const auto reject = [](const char* name, double v, const char* range) {
        throw std::invalid_argument(std::string("newmark amplification oracle: ") + name + " = " +
                                    std::to_string(v) + " is outside the allowed range " + range);
    };
    if (!(gamma >= 0.0)) reject("gamma", gamma, "[0, inf)");
    if (!(beta >= 0.0)) reject("beta", beta, "[0, inf)");
    if (!(omega_dt > 0.0)) reject("omega_dt", omega_dt, "(0, inf)");
    if (!(zeta >= 0.0)) reject("damping_ratio", zeta, "[0, inf)");
    const Eigen::Vector3cd ev =
        newmark_amplification_matrix(gamma, beta, omega_dt, zeta).eigenvalues();
    NewmarkSpectrum s;
    s.spectral_radius = ev.cwiseAbs().maxCoeff();
    int k = 0;
    for (int i = 1; i < 3; ++i)
        if (ev(i).imag() > ev(k).imag() ||
            (ev(i).imag() == ev(k).imag() && std::abs(ev(i)) > std::abs(ev(k))))
            k = i;
    s.principal_eigenvalue = ev(k);
    s.phase_per_step = std::arg(ev(k));
    if (s.phase_per_step > 0.0) {
        s.period_elongation = omega_dt / s.phase_per_step - 1.0;
        s.algorithmic_damping_ratio = -std::log(std::abs(ev(k))) / s.phase_per_step;
    } else {
        s.period_elongation = std::numeric_limits<double>::infinity();
        s.algorithmic_damping_ratio = std::numeric_limits<double>::infinity();
    }
    return s;
}

} // namespace demefg::oracle
