// The null object of a contact-model slot with state (tangential, rolling): no parameters, no
// history, no output, never evaluated. Each slot names its own `None` after it, so the
// LAMMPS-style name reads "none" in every slot.
#pragma once

#include "dem/material.hpp"

namespace demefg::dem {

struct NullSubModel {
    static constexpr const char* name = "none";
    static constexpr bool active = false;
    struct Pair {};
    template <int D> struct History {};
    template <int D> struct Output {};
    Pair prepare(const MaterialPair&) const { return {}; }
};

} // namespace demefg::dem
