// Inverse problem e -> zeta by GSL root finding (Brent) on any monotone e(zeta).
#pragma once
#include <functional>

namespace demefg::oracle {

/// The damping ratio zeta in [zeta_min, zeta_max] with restitution(zeta) = e, by GSL's Brent
/// solver to absolute tolerance 1e-13. Throws std::invalid_argument when e is not bracketed
/// (naming e and the range [restitution(zeta_max), restitution(zeta_min)]).
double damping_ratio_for_restitution(const std::function<double(double)>& restitution, double e,
                                     double zeta_min, double zeta_max);

} // namespace demefg::oracle
