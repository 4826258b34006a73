// Case `cantilever-efg`: the element-free Galerkin cantilever (Timoshenko & Goodier beam,
// static, modal or Newmark free vibration). See cases/cantilever_efg/case.cpp for the case card.
#pragma once

#include "cases/framework/case_registry.hpp"
#include "cases/framework/parameters.hpp"

namespace demefg::cases {

/// The parameters of the case; defaults are the classic EFG benchmark beam
/// (CantileverEfgParameters: L = 48 m, D = 12 m, t = 1 m, E = 3e7 Pa, nu = 0.3, P = 1000 N).
Parameters cantilever_efg_parameters();

} // namespace demefg::cases
