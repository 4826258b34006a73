// Benchmark (label bench, never run by default): one detection pass for 1e3 ... 1e6
// polydisperse discs and 1e3 ... 1e5 spheres, cell grid against brute force (to 1e4), time
// per particle and memory; the fixed-fixed saving on asperity scenes with up to 1e5 base
// discs. Prints the study's tables; asserts nothing about time.
#include "cases/kernel/geometry/detection_cost.hpp"

#include <exception>
#include <iostream>
#include <variant>

using namespace demefg::cases;

int main() {
    try {
        const Study s = geometry_detection_cost_sweep(1000000, 100000, 10000, 100000);
        for (const auto& t : s.tables) {
            std::cout << "# " << t.name << "\n";
            for (std::size_t k = 0; k < t.columns.size(); ++k)
                std::cout << (k ? "," : "") << t.columns[k];
            std::cout << "\n";
            for (const auto& row : t.rows) {
                for (std::size_t k = 0; k < row.size(); ++k) {
                    std::cout << (k ? "," : "");
                    std::visit([](const auto& v) { std::cout << v; }, row[k]);
                }
                std::cout << "\n";
            }
        }
        for (const auto& c : s.checks)
            std::cout << (c.passed ? "PASS " : "FAIL ") << c.requirement << ": " << c.detail
                      << "\n";
        std::cout << "wall " << s.wall_seconds << " s\n";
        return s.passed() ? 0 : 1;
    } catch (const std::exception& e) {
        std::cerr << "bench_broad_phase: " << e.what() << "\n";
        return 2;
    }
}
