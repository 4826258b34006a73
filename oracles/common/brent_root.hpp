// A root of a scalar function by GSL's Brent solver (gsl_root_fsolver_brent), to a relative
// tolerance of 1e-14: the bracketing step of the beam-frequency oracles.
#pragma once

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <memory>
#include <stdexcept>
#include <string>

namespace demefg::oracle::detail {

/// The root of f in [lo, hi] (f(lo) f(hi) < 0). Throws std::runtime_error, prefixed with
/// `who`, if GSL cannot allocate, bracket or iterate.
template <class F> double brent_root(F f, double lo, double hi, const char* who) {
    gsl_function fn;
    fn.function = [](double x, void* p) { return (*static_cast<F*>(p))(x); };
    fn.params = &f;
    std::unique_ptr<gsl_root_fsolver, decltype(&gsl_root_fsolver_free)> s(
        gsl_root_fsolver_alloc(gsl_root_fsolver_brent), &gsl_root_fsolver_free);
    if (!s) throw std::runtime_error(std::string(who) + ": gsl_root_fsolver_alloc failed");
    if (gsl_root_fsolver_set(s.get(), &fn, lo, hi) != GSL_SUCCESS)
        throw std::runtime_error(std::string(who) + ": gsl_root_fsolver_set failed");
    for (int iter = 0; iter < 200; ++iter) {
        if (gsl_root_fsolver_iterate(s.get()) != GSL_SUCCESS)
            throw std::runtime_error(std::string(who) + ": gsl_root_fsolver_iterate failed");
        const double a = gsl_root_fsolver_x_lower(s.get()), b = gsl_root_fsolver_x_upper(s.get());
        if (gsl_root_test_interval(a, b, 0.0, 1e-14) == GSL_SUCCESS) break;
    }
    return gsl_root_fsolver_root(s.get());
}

} // namespace demefg::oracle::detail
