// splitmix64 (Steele, Lea & Flood 2014): a portable seeded sequence of doubles, the same on
// every platform and compiler (the standard library's distributions are not specified bit for
// bit), for the cases' seeded layouts (perturbed radii, initial velocities).
#pragma once

namespace demefg::cases {

class SplitMix64 {
  public:
    explicit SplitMix64(unsigned long long seed) : state_(seed) {}
    /// Uniform in [-1, 1), 53 random bits.
    double symmetric() {
        state_ += 0x9e3779b97f4a7c15ULL;
        unsigned long long z = state_;
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        z ^= z >> 31;
        return 2.0 * double(z >> 11) * 0x1.0p-53 - 1.0;
    }

  private:
    unsigned long long state_;
};

} // namespace demefg::cases
