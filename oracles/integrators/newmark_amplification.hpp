// Newmark (gamma, beta) on the single-degree-of-freedom oscillator
// x'' + 2 zeta omega x' + omega^2 x = 0, written as the one-step map of
// X = (x, dt v, dt^2 a): X_{n+1} = A X_n with A = L^-1 R,
//   L = [1 0 -beta; 0 1 -gamma; Omega^2 2 zeta Omega 1],
//   R = [1 1 1/2 - beta; 0 1 1 - gamma; 0 0 0],   Omega = omega dt.
// From the principal (complex) eigenvalue lambda = rho exp(i Omega_bar) of A:
//   spectral radius rho, period elongation T_bar / T - 1 = Omega / Omega_bar - 1
//   (T = 2 pi / omega of the undamped oscillator), algorithmic damping ratio
//   xi_bar = -ln(rho) / Omega_bar (Hughes 1987, §9.3). Independent of the EFG kernel.
#pragma once

#include <Eigen/Dense>

#include <complex>

namespace demefg::oracle {

/// The 3x3 amplification matrix for Omega = omega dt >= 0 and physical damping ratio zeta >= 0.
Eigen::Matrix3d newmark_amplification_matrix(double gamma, double beta, double omega_dt,
                                             double damping_ratio = 0.0);

struct NewmarkSpectrum {
    std::complex<double> principal_eigenvalue; ///< the eigenvalue with Im > 0 (or the largest)
    double spectral_radius = 0.0;              ///< max |lambda| over the three eigenvalues
    double phase_per_step = 0.0;               ///< Omega_bar = arg(lambda) [rad]
    double period_elongation = 0.0;            ///< T_bar / T - 1 (inf if lambda is real)
    double algorithmic_damping_ratio = 0.0;    ///< -ln |lambda| / Omega_bar
};

/// Spectral properties for (gamma, beta) at Omega = omega dt > 0. Throws std::invalid_argument
/// for gamma < 0, beta < 0, Omega <= 0 or zeta < 0.
NewmarkSpectrum newmark_spectrum(double gamma, double beta, double omega_dt,
                                 double damping_ratio = 0.0);

} // namespace demefg::oracle
