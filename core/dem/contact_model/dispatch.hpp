// From run-time names to a compiled contact model: the allow-list of sub-model combinations
// the kernel is compiled for, and one dispatch that calls a generic function with the model
// a specification names. Cases and tools name models by these strings (the LAMMPS pair
// granular spelling where the physics is the same); a combination outside the allow-list
// is refused, naming it and listing what is allowed.
#pragma once

#include "dem/contact_model/contact_model.hpp"

#include <stdexcept>
#include <string>
#include <type_traits>

namespace demefg::dem {

/// A contact model by name, with its scene-wide options.
struct ContactModelSpec {
    std::string normal = "hooke"; ///< hooke | hertz
    std::string damping =
        "none"; ///< none | viscous | stiffness_proportional | mass_velocity | velocity
    std::string tangential = "none"; ///< none | linear_history | mindlin/force
    std::string rolling = "none";    ///< none | epsd
    TensionPolicy tension = TensionPolicy::full;
    damping::DashpotStiffness dashpot_stiffness = damping::DashpotStiffness::tangent;

    std::string name() const {
        return normal + "/" + damping + "/" + tangential + "/" + rolling +
               (tension == TensionPolicy::no_tension ? "/no_tension" : "");
    }
};

/// A list of model types (the allow-list is one).
template <class... Models> struct ModelList {};

/// Every combination of normal x damping, frictionless or with the linear shear spring.
template <class T>
using DampingVariants = ModelList<
    ContactModel<normal::Hooke, damping::None, T>, ContactModel<normal::Hooke, damping::Viscous, T>,
    ContactModel<normal::Hooke, damping::StiffnessProportional, T>,
    ContactModel<normal::Hooke, damping::MassVelocity, T>,
    ContactModel<normal::Hooke, damping::Velocity, T>,
    ContactModel<normal::Hertz, damping::None, T>, ContactModel<normal::Hertz, damping::Viscous, T>,
    ContactModel<normal::Hertz, damping::StiffnessProportional, T>,
    ContactModel<normal::Hertz, damping::MassVelocity, T>,
    ContactModel<normal::Hertz, damping::Velocity, T>>;

/// The frictionless models (normal laws only: what the normal-contact cases need).
using FrictionlessModels = DampingVariants<tangential::None>;

/// Hertz with every damping sub-model and the tangential sub-model T.
template <class T>
using HertzDampingVariants =
    ModelList<ContactModel<normal::Hertz, damping::None, T>,
              ContactModel<normal::Hertz, damping::Viscous, T>,
              ContactModel<normal::Hertz, damping::StiffnessProportional, T>,
              ContactModel<normal::Hertz, damping::MassVelocity, T>,
              ContactModel<normal::Hertz, damping::Velocity, T>>;

/// Two allow-lists as one.
template <class... A, class... B>
ModelList<A..., B...> concatenate(ModelList<A...>, ModelList<B...>);

/// The frictional models: hooke and hertz with each damping and linear_history (its
/// tangential dashpot a material parameter), and hertz with each damping and mindlin/force.
using FrictionalModels = decltype(concatenate(DampingVariants<tangential::LinearHistory>{},
                                              HertzDampingVariants<tangential::MindlinForce>{}));

template <class Model> bool model_matches(const ContactModelSpec& s) {
    return s.normal == Model::normal_type::name && s.damping == Model::damping_type::name &&
           s.tangential == Model::tangential_type::name && s.rolling == Model::rolling_type::name;
}

/// The model value a specification names (its scene-wide options set).
template <class Model> Model make_model(const ContactModelSpec& s) {
    Model m;
    m.tension = s.tension;
    if constexpr (std::is_same_v<typename Model::damping_type, damping::Viscous>)
        m.damping.stiffness_seen = s.dashpot_stiffness;
    return m;
}

template <class... Models> std::string allowed_names(ModelList<Models...>) {
    std::string text;
    ((text += (text.empty() ? "" : ", ") + std::string(Models::normal_type::name) + "/" +
              Models::damping_type::name + "/" + Models::tangential_type::name + "/" +
              Models::rolling_type::name),
     ...);
    return text;
}

/// Call f with the first model of the list that `spec` names (the caller has checked that
/// one does: the last is taken without a test).
template <class F, class First, class... Rest>
decltype(auto) dispatch_model(const ContactModelSpec& spec, F& f, ModelList<First, Rest...>) {
    if constexpr (sizeof...(Rest) == 0) {
        return f(make_model<First>(spec));
    } else {
        if (model_matches<First>(spec)) return f(make_model<First>(spec));
        return dispatch_model(spec, f, ModelList<Rest...>{});
    }
}

/// Call f(model) with the model of `spec` from the allow-list `List`; throws
/// std::invalid_argument naming the combination when it is not in the list. f is compiled
/// once per listed model and must return the same type for all.
template <class List, class F>
decltype(auto) with_contact_model(const ContactModelSpec& spec, F&& f) {
    const bool listed = []<class... Models>(const ContactModelSpec& s, ModelList<Models...>) {
        return (model_matches<Models>(s) || ...);
    }(spec, List{});
    if (!listed)
        throw std::invalid_argument("contact model " + spec.name() +
                                    " is not compiled in; allowed: " + allowed_names(List{}));
    return dispatch_model(spec, f, List{});
}

} // namespace demefg::dem
