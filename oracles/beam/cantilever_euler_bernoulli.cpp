#include "oracles/beam/cantilever_euler_bernoulli.hpp"

#include <stdexcept>
#include <string>

namespace demefg::oracle {

namespace {
void validate(const EulerBernoulliBeam& b) {
    const auto positive = [](const char* name, double v) {
        if (!(v > 0.0))
            throw std::invalid_argument(std::string("euler-bernoulli oracle: ") + name + " = " +
                                        std::to_string(v) +
                                        " is outside the allowed range (0, inf)");
    };
    positive("length", b.length);
    positive("youngs_modulus", b.youngs_modulus);
    positive("second_moment", b.second_moment);
}
} // namespace

double euler_bernoulli_deflection(const EulerBernoulliBeam& b, double load, double x) {
    validate(b);
    return load * x * x * (3.0 * b.length - x) / (6.0 * b.youngs_modulus * b.second_moment);
}

double euler_bernoulli_tip_deflection(const EulerBernoulliBeam& b, double load) {
    return euler_bernoulli_deflection(b, load, b.length);
}

double euler_bernoulli_bending_stress(const EulerBernoulliBeam& b, double load, double x,
                                      double y) {
    validate(b);
    return -load * (b.length - x) * y / b.second_moment;
}

} // namespace demefg::oracle
