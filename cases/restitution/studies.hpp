// The restitution studies (thesis §4.2.2, Fig. 4-5): each runs a sweep of the kernel
// against the oracle and returns a Study that a test asserts on and the report renders.
#pragma once

#include "cases/framework/case_registry.hpp"
#include "cases/framework/study.hpp"

#include <vector>

namespace demefg::cases {

/// 1. e(zeta) for linear `full`, linear `no_tension` and Hertz + viscous over the thesis's
///    material sets: Fig. 4-5 reproduced, kernel against oracle, (in)dependence on
///    stiffness and density.
Study restitution_e_of_zeta(const StudyOptions& options);
/// 2. Time-step convergence of e for each law: observed order, error at the default
///    dt_fraction, work-precision.
Study restitution_dt_convergence(const StudyOptions& options);
/// 3. Energy-balance error of the ledger against dt.
Study restitution_energy_balance(const StudyOptions& options);
/// 4. Single-contact stability: dt / dt_crit sweep against the central-difference limit.
Study restitution_stability(const StudyOptions& options);
/// 5. The thesis calibration: zeta from rebound heights 170 mm and 31.9 mm, read as a
///    height ratio (as the thesis does) and as a velocity ratio.
Study restitution_calibration(const StudyOptions& options);

/// 6. Contact duration, peak overlap and peak force against the ODE and Hertz theory.
Study restitution_impact_quantities(const StudyOptions& options);

std::vector<StudyInfo> restitution_studies();

} // namespace demefg::cases
