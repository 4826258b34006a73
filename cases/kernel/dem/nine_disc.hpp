// Cundall & Strack's nine discs in the kernel (thesis §6.4.2; the set-up as the oracle reads
// it, oracles/nine_disc/cundall_strack_nine_disc.hpp: a 3 x 3 lattice of touching discs r = 50
// in a 300 x 300 box, four rigid frictionless walls moving inward, k_n = 1.35e9, dt =
// 0.01525, discs of unit thickness). Used by the study dem.nine_disc.
#pragma once

#include "oracles/nine_disc/cundall_strack_nine_disc.hpp"

#include <vector>

namespace demefg::cases {

/// The damping of the run: the stiffness-proportional contact dashpot c = beta k, or
/// Cundall & Strack's global (mass-proportional) damping alpha m (no contact dashpot); the
/// value is the parameter block's damping_coefficient.
enum class NineDiscDamping { contact_stiffness_proportional, global_mass_proportional };

struct NineDiscRun {
    std::vector<double> force_c; ///< total normal force at contact C, cycles 0 ... final
    double ledger_drift = 0;     ///< |E_total(final) - E_total(0)| / boundary work
    double wall_seconds = 0;
};

NineDiscRun nine_disc_kernel(const oracle::nine_disc::NineDiscParameters& p,
                             const oracle::nine_disc::NineDiscTest& test, NineDiscDamping damping);

} // namespace demefg::cases
