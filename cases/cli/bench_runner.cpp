#include "cases/cli/bench_runner.hpp"

#include "cases/framework/name_filter.hpp"
#include "cases/framework/parameters.hpp" // UsageError
#include "generated/benchmarks.hpp"       // generated: demefg::generated::benchmarks {name, path}

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace demefg::cases {

namespace {

// A path in single quotes for /bin/sh (a quote inside becomes '\'').
std::string shell_quoted(const std::string& s) {
    std::string q = "'";
    for (char c : s)
        q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

} // namespace

int run_benchmarks(const std::vector<std::string>& args) {
    std::string filter = ".*";
    for (std::size_t i = 1; i < args.size(); ++i) {
        if (args[i] == "--filter" && i + 1 == args.size())
            throw UsageError("option --filter needs a value (a POSIX extended regular expression)");
        if (args[i] == "--filter")
            filter = args[++i];
        else
            throw UsageError("unknown option '" + args[i] + "' (demefg bench [--filter REGEX])");
    }
    const NameFilter pattern(filter, "--filter");
    std::vector<const generated::Benchmark*> chosen;
    std::ostringstream names;
    for (const generated::Benchmark& b : generated::benchmarks) {
        names << " " << b.name;
        if (pattern.matches(b.name)) chosen.push_back(&b);
    }
    if (chosen.empty())
        throw UsageError("option --filter = '" + filter +
                         "' matches no benchmark (one of:" + names.str() + ")");
    int failed = 0;
    for (std::size_t k = 0; k < chosen.size(); ++k) {
        const generated::Benchmark& b = *chosen[k];
        std::cout << "[" << k + 1 << "/" << chosen.size() << "] " << b.name << std::endl;
        if (!std::filesystem::exists(b.path)) {
            std::cerr << "demefg bench: " << b.name << " is not built (" << b.path
                      << "): cmake --build --preset release\n";
            ++failed;
            continue;
        }
        const auto t0 = std::chrono::steady_clock::now();
        const int status = std::system(shell_quoted(b.path).c_str());
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::cout << "[" << k + 1 << "/" << chosen.size() << "] " << b.name
                  << (status == 0 ? " done" : " FAILED") << " in " << seconds << " s" << std::endl;
        if (status != 0) ++failed;
    }
    return failed == 0 ? 0 : 1;
}

} // namespace demefg::cases
