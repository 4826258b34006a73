// The comparisons every test writes the same way. Include after <boost/test/unit_test.hpp>.
//   within(actual, expected, rel, abs_floor): |actual - expected| <= rel |expected| + abs_floor
//     (never a signed difference; the floor for expected values at or near zero);
//   Comparison: the same bound over a sweep, reporting the largest error it saw;
//   rejects<Error>(call, {"fragment", ...}): the call throws Error (or a type derived from
//     it) with a one-line message that contains every fragment -- the parameter's name, the
//     value, the allowed range.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace demefg::verification {

/// |actual - expected| <= rel |expected| + abs_floor.
inline bool within(double actual, double expected, double rel, double abs_floor = 0.0) {
    return std::abs(actual - expected) <= rel * std::abs(expected) + abs_floor;
}

/// Checks each comparison of one quantity against rel |expected| + abs_floor and, when it
/// goes out of scope, prints the largest absolute and relative errors it saw.
class Comparison {
  public:
    Comparison(std::string quantity, double rel, double abs_floor)
        : quantity_(std::move(quantity)), rel_(rel), abs_floor_(abs_floor) {}

    void check(double actual, double expected, const std::string& where) {
        const double error = std::abs(actual - expected);
        max_error_ = std::max(max_error_, error);
        if (expected != 0.0) max_relative_ = std::max(max_relative_, error / std::abs(expected));
        BOOST_CHECK_MESSAGE(within(actual, expected, rel_, abs_floor_),
                            quantity_ << " at " << where << ": " << std::setprecision(17) << actual
                                      << " vs " << expected << ", |error| = " << error);
    }
    ~Comparison() {
        BOOST_TEST_MESSAGE(quantity_ << ": max |error| = " << std::setprecision(3) << max_error_
                                     << ", max relative error = " << max_relative_);
    }
    Comparison(const Comparison&) = delete;
    Comparison& operator=(const Comparison&) = delete;

  private:
    std::string quantity_;
    double rel_;
    double abs_floor_;
    double max_error_ = 0.0;
    double max_relative_ = 0.0;
};

/// The call throws Error whose message is one line containing every fragment.
template <class Error = std::invalid_argument>
void rejects(const std::function<void()>& call, const std::vector<std::string>& fragments) {
    try {
        call();
        BOOST_ERROR("no exception; expected one naming '"
                    << (fragments.empty() ? std::string() : fragments.front()) << "'");
    } catch (const Error& e) {
        const std::string what = e.what();
        BOOST_TEST_MESSAGE("refused: " << what);
        BOOST_TEST(what.find('\n') == std::string::npos, "one line: " << what);
        for (const auto& f : fragments)
            BOOST_TEST(what.find(f) != std::string::npos, "'" << f << "' in: " << what);
    }
}

} // namespace demefg::verification
