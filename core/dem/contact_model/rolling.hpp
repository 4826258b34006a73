// Rolling-resistance sub-models (LAMMPS pair granular's `rolling` slot). Only the null
// object exists so far; the elastic-plastic spring-dashpot of Ai et al. (2011) goes here.
#pragma once

#include "dem/material.hpp"

namespace demefg::dem::rolling {

/// No rolling resistance (the null object): no history, no torque.
struct None {
    static constexpr const char* name = "none";
    static constexpr bool active = false;
    struct Pair {};
    template <int D> struct History {};
    Pair prepare(const MaterialPair&) const { return {}; }
};

} // namespace demefg::dem::rolling
