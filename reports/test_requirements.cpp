// The report's list of what the tests require: every Boost.Test program (labels unit,
// verification, stress; the study tests are the studies themselves) asked for its content
// with --list_content, which prints each test's name and its description, the one-line
// requirement the test checks. Nothing is run but the listing.
#include "reports/report.hpp"

#include "generated/test_programs.hpp"

#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <vector>

namespace demefg::reports {

namespace {

struct ListedTest {
    std::string path; ///< suite/.../test
    std::string description;
};

// The program's --list_content output (Boost.Test's human-readable format: one unit per
// line, four spaces of indentation per suite level, "name*: description", '*' = enabled).
std::string listing_of(const char* program) {
    std::string command = "'"; // built by appending: GCC 12 warns (-Wrestrict) on "'" + s + "..."
    command += program;
    command += "' --list_content 2>&1";
    std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
    if (!pipe) return "";
    std::string out;
    std::array<char, 4096> buf;
    while (std::fgets(buf.data(), int(buf.size()), pipe.get()))
        out += buf.data();
    return out;
}

std::vector<ListedTest> parse_listing(const std::string& listing) {
    std::vector<std::string> lines;
    std::istringstream in(listing);
    for (std::string l; std::getline(in, l);)
        if (!l.empty()) lines.push_back(l);
    std::vector<ListedTest> tests;
    std::vector<std::string> suites;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const std::string& l = lines[i];
        const std::size_t indent = l.find_first_not_of(' ');
        const std::size_t level = indent / 4;
        const std::size_t end_of_name = l.find_first_of("*:", indent);
        const std::string name = l.substr(indent, end_of_name - indent);
        const std::size_t colon = l.find(": ", indent);
        const std::string description = colon == std::string::npos ? "" : l.substr(colon + 2);
        suites.resize(std::min(suites.size(), level));
        const bool is_suite =
            i + 1 < lines.size() && lines[i + 1].find_first_not_of(' ') / 4 > level;
        if (is_suite) {
            suites.push_back(name);
            continue;
        }
        std::string path;
        for (const auto& s : suites)
            path += s + "/";
        tests.push_back({path + name, description});
    }
    return tests;
}

} // namespace

std::string render_test_requirements() {
    std::ostringstream md;
    md << "## What the tests require\n\n"
       << "Every test program but the study tests (one per study above, `study.<id>`, asserting "
          "the study's checks), with each test's requirement as its Boost.Test description "
          "states it (`PROGRAM --list_content`).\n\n";
    std::size_t total = 0, undescribed = 0;
    for (const generated::TestProgram& p : generated::test_programs) {
        md << "### `" << p.name << "` (" << p.labels << ")\n\n";
        if (!std::filesystem::exists(p.path)) {
            md << "(not built)\n\n";
            continue;
        }
        md << "| Test | Requirement |\n|---|---|\n";
        for (const ListedTest& t : parse_listing(listing_of(p.path))) {
            md << "| `" << t.path << "` | "
               << (t.description.empty() ? "**no description**" : escaped(t.description)) << " |\n";
            ++total;
            undescribed += t.description.empty();
        }
        md << "\n";
    }
    md << total << " tests, " << undescribed << " without a stated requirement.\n\n";
    return md.str();
}

} // namespace demefg::reports
