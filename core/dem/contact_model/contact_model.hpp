// A contact model: normal, damping, tangential and rolling sub-models composed at compile
// time (the LAMMPS GRANULAR composition; each slot has a null `none`), with the tension
// policy. The orchestrator fixes the order, as LAMMPS does:
//   geometry -> normal spring -> dashpot -> tension clamp -> Coulomb limit -> tangential
//   -> rolling.
// Parameters per pair come from prepare(), called once when a contact opens (the mixing
// rules of dem/material.hpp; Yade's Ip2 stage); the history (shear spring, rolling spring)
// is the solver's to carry from step to step and is handed to evaluate() before it runs.
#pragma once

#include "dem/contact_model/damping.hpp"
#include "dem/contact_model/kinematics.hpp"
#include "dem/contact_model/normal.hpp"
#include "dem/contact_model/rolling.hpp"
#include "dem/contact_model/tangential.hpp"
#include "dem/contact_parameters.hpp"
#include "dem/material.hpp"

#include <string>
#include <type_traits>

namespace demefg::dem {

/// `full`: the dashpot may pull, the contact lasts while the overlap is positive.
/// `no_tension`: the total normal force is clipped at >= 0 (the contact carries no tension;
/// LAMMPS pair granular's `limit_damping` keyword).
enum class TensionPolicy { full, no_tension };

template <class Normal, class Damping, class Tangential = tangential::None,
          class Rolling = rolling::None>
struct ContactModel {
    using normal_type = Normal;
    using damping_type = Damping;
    using tangential_type = Tangential;
    using rolling_type = Rolling;
    /// The scene needs tangential history and spins only for these.
    static constexpr bool frictional = Tangential::active;
    static constexpr bool needs_spin = Tangential::active || Rolling::active;
    /// Every stiffness and dashpot coefficient of a contact is fixed when it opens: a linear
    /// spring with a dashpot whose coefficient does not vary with the overlap (each listed
    /// here; a sub-model added later is checked every step until listed), a linear or no
    /// shear spring, no rolling spring. The solver then checks the step's stability once per
    /// contact (dem/solver.hpp, check_contact).
    static constexpr bool fixed_stiffness =
        std::is_same_v<Normal, normal::Hooke> &&
        (std::is_same_v<Damping, damping::None> || std::is_same_v<Damping, damping::Viscous> ||
         std::is_same_v<Damping, damping::StiffnessProportional> ||
         std::is_same_v<Damping, damping::MassVelocity> ||
         std::is_same_v<Damping,
                        damping::Velocity>)&&(std::is_same_v<Tangential, tangential::None> ||
                                              std::is_same_v<
                                                  Tangential,
                                                  tangential::LinearHistory>)&&!Rolling::active;

    Normal normal{};
    Damping damping{};
    TensionPolicy tension = TensionPolicy::full;
    Tangential tangential{};
    Rolling rolling{};

    /// Parameters of one pair, built when the contact opens.
    struct Pair {
        double effective_mass = 0.0; ///< m_c [kg] (thesis eq. 5.3)
        typename Normal::Pair normal;
        [[no_unique_address]] typename Damping::Pair damping;
        [[no_unique_address]] typename Tangential::Pair tangential;
        [[no_unique_address]] typename Rolling::Pair rolling;
    };
    /// The state a contact carries from step to step.
    template <int D> struct History {
        [[no_unique_address]] typename Tangential::template History<D> tangential;
        [[no_unique_address]] typename Rolling::template History<D> rolling;
    };
    /// One evaluation: the normal part and, if the model has one, the tangential part.
    template <int D> struct Output {
        NormalForce normal;
        [[no_unique_address]] typename Tangential::template Output<D> tangential;
        [[no_unique_address]] typename Rolling::template Output<D> rolling;
    };

    /// The names of the sub-models, as the command line and the LAMMPS export spell them.
    std::string name() const {
        return std::string(Normal::name) + "/" + Damping::name + "/" + Tangential::name + "/" +
               Rolling::name + (tension == TensionPolicy::no_tension ? "/no_tension" : "");
    }

    /// The pair's parameters from the two sides' materials (throws MaterialError naming the
    /// sub-model and parameter when one is missing or out of range).
    Pair prepare(const MaterialPair& m) const {
        Pair p;
        p.effective_mass = effective_mass(m.mass_a, m.mass_b);
        p.normal = normal.prepare(m);
        p.damping = damping.prepare(m);
        p.tangential = tangential.prepare(m);
        p.rolling = rolling.prepare(m);
        return p;
    }

    /// Strain energy stored in the normal spring at this overlap [J] (for the ledger).
    double normal_strain_energy(const Pair& p, double overlap) const {
        return Normal::strain_energy(p.normal, overlap);
    }

    /// Evaluate the contact: normal spring, dashpot, clamp; then the tangential force
    /// against the Coulomb limit of the clamped normal force (the tangential sub-model reads
    /// the normal dashpot's coefficient too: its own dashpot is a multiple of it), and the
    /// rolling torque against its limit.
    template <int D>
    Output<D> evaluate(const ContactKinematics<D>& k, const Pair& p, History<D>& h) const {
        Output<D> out;
        NormalForce& f = out.normal;
        const double overlap = k.overlap;
        f.spring = Normal::force(p.normal, overlap);
        f.tangent_stiffness = Normal::tangent_stiffness(p.normal, overlap);
        if constexpr (Damping::active) {
            f.damping_coefficient = damping.template coefficient<Normal>(p.damping, p.normal,
                                                                         overlap, p.effective_mass);
            f.dashpot = f.damping_coefficient * k.overlap_rate;
        }
        f.total = f.spring + f.dashpot;
        if (tension == TensionPolicy::no_tension && f.total < 0.0) {
            f.total = 0.0;
            f.dashpot = -f.spring;
        }
        if constexpr (Tangential::active)
            out.tangential = Tangential::evaluate(p.tangential, k, f, h.tangential);
        if constexpr (Rolling::active)
            out.rolling = Rolling::evaluate(p.rolling, k, f.total, f.tangent_stiffness, h.rolling);
        return out;
    }
};

} // namespace demefg::dem
