#include "reports/report.hpp"

#include "cases/framework/atomic_files.hpp"
#include "cases/framework/csv.hpp"
#include "cases/framework/study_registry.hpp"
#include "generated/build_info.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace demefg::reports {

using namespace demefg::cases;

namespace {} // namespace

std::string escaped(const std::string& text) {
    std::string out;
    for (char ch : text) {
        if (ch == '|') out += '\\';
        out += ch;
    }
    return out;
}

namespace {

std::string markdown_cell(const Cell& c) {
    if (const double* d = std::get_if<double>(&c)) {
        if (std::isnan(*d)) return "n/a";
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.6g", *d);
        return buf;
    }
    if (const long long* i = std::get_if<long long>(&c)) return std::to_string(*i);
    return escaped(std::get<std::string>(c));
}

std::string markdown_table(const Table& t, std::size_t max_rows) {
    std::ostringstream md;
    md << "|";
    for (const auto& c : t.columns)
        md << " " << c << " |";
    md << "\n|";
    for (std::size_t i = 0; i < t.columns.size(); ++i)
        md << "---|";
    md << "\n";
    for (std::size_t r = 0; r < t.rows.size() && r < max_rows; ++r) {
        md << "|";
        for (const auto& c : t.rows[r])
            md << " " << markdown_cell(c) << " |";
        md << "\n";
    }
    if (t.rows.size() > max_rows)
        md << "\n(" << t.rows.size() - max_rows << " more rows in the CSV)\n";
    md << "\nData: [data/" << t.name << ".csv](data/" << t.name << ".csv)\n\n";
    return md.str();
}

std::string errata() {
    return "## Thesis errata found\n\n"
           "Each correction is applied in the code and named where it is used.\n\n"
           "| Where | As printed | As used here | Effect |\n|---|---|---|---|\n"
           "| eq. 4.2 with eq. 4.1 (§4.2.2) | the height ratio (h-r)/(H-r) is put into "
           "Kawaguchi's formula | e is a velocity ratio: (h-r)/(H-r) = e^2 | zeta halves for "
           "sand (0.22 -> 0.11): see the calibration study |\n"
           "| eq. 5.2 | F_d = 2 delta_dot^2 beta_n sqrt(m_c k_n) | F_d = 2 beta_n sqrt(m_c k_n) "
           "delta_dot | the printed form is not a viscous dashpot (units N s/m x m^2/s^2) |\n"
           "| eq. 5.21-5.22 | exponent without the minus sign | e = exp(-zeta pi / "
           "sqrt(1-zeta^2)) | as printed e > 1 |\n"
           "| rubber alpha (§4.2.2) | 0.078 from h = 31.9 mm | (31.9-5)/(340-5) = 0.0803 | "
           "zeta 0.63 vs 0.626 as a height ratio: see the calibration study |\n"
           "| eq. 6.55 | stray factor dt in the central-difference update | v^{n+1/2} = "
           "v^{n-1/2} + dt F/m | (the DEM integrator of this report) |\n"
           "| eq. 6.5 | cubic spline 4/3 - 4r + 4r^2 - (4/3) r^4 | ... - (4/3) r^3 | as printed "
           "the weight jumps from 1/6 to 1/4 at r = 1/2 |\n"
           "| eq. 6.8 | r_y repeats the x coordinate | r_y = abs(y - y_I)/(d_max c_yI) | as "
           "printed "
           "the support is not rectangular |\n"
           "| eq. 6.14-6.15 | quotient-rule terms of the orthogonal-basis derivatives garbled | "
           "derived anew; agree with the moment-matrix form to round-off | shape-function study |\n"
           "| eq. 6.26 | penalty stiffness as a domain integral of B^T B | alpha times the "
           "boundary integral of Phi^T S Phi | (the EFG penalty of this report) |\n"
           "| eq. 6.30 | third row of B | [phi_,y  phi_,x] | as printed the shear strain is "
           "wrong |\n\n";
}

} // namespace

std::string render_study(const Study& study, const std::string& dir) {
    namespace fs = std::filesystem;
    fs::create_directories(fs::path(dir) / "data");
    std::ostringstream md;
    md << "## " << study.title << "\n\n"
       << "*Study `" << study.id << "` (" << escaped(study.summary)
       << "): " << (study.passed() ? "**PASS**" : "**FAIL**") << ", "
       << markdown_cell(study.wall_seconds) << " s.*\n\n"
       << "**Question.** " << study.question << "\n\n"
       << "**Oracle.** " << study.oracle << "\n\n"
       << "**Acceptance.** " << study.acceptance << "\n\n";
    md << "| Requirement | Result | Measured |\n|---|---|---|\n";
    for (const auto& c : study.checks)
        md << "| " << escaped(c.requirement) << " | " << (c.passed ? "pass" : "**FAIL**") << " | "
           << escaped(c.detail) << " |\n";
    md << "\n";
    if (!study.discussion.empty()) md << "**Findings.** " << study.discussion << "\n\n";
    for (const auto& f : study.figures)
        md << render_figure(f, study, dir);
    for (const auto& t : study.tables) {
        write_file_atomically((fs::path(dir) / "data" / (t.name + ".csv")).string(), to_csv(t));
        md << "**Table `" << t.name << "`**\n\n" << markdown_table(t, 60);
    }
    return md.str();
}

bool write_report(const ReportOptions& options) {
    namespace fs = std::filesystem;
    const std::vector<const StudyInfo*> studies = matching_studies(options.filter);
    const bool full_report = options.filter == ".*"; // then also the tests' requirements
    // Everything goes to a staging folder swapped in at the end: an interrupted report leaves
    // the previous one, markdown and data, whole.
    StagedDirectory out(options.out_dir);
    std::ostringstream body, contents;
    bool all_passed = true;
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t k = 0; k < studies.size(); ++k) {
        std::cout << "[" << k + 1 << "/" << studies.size() << "] " << studies[k]->id << " ..."
                  << std::flush;
        StudyOptions so;
        so.quick = options.quick;
        const Study s = run_study(*studies[k], so);
        std::cout << (s.passed() ? " pass" : " FAIL") << " (" << s.wall_seconds << " s)\n";
        all_passed = all_passed && s.passed();
        contents << "- [" << s.title << "](#" << s.id << ") — " << (s.passed() ? "pass" : "FAIL")
                 << "\n";
        body << "<a id=\"" << s.id << "\"></a>\n\n" << render_study(s, out.path());
    }
    const double total =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::ostringstream md;
    md << "# demefg verification report\n\n"
       << "Every number below is computed by this build when the report is generated; "
          "errors are measured against oracles that share no code with the kernels.\n\n"
       << "| Build | |\n|---|---|\n"
       << "| git | " << DEMEFG_GIT_HASH << " |\n"
       << "| compiler | " << DEMEFG_COMPILER << " |\n"
       << "| build type, flags | " << DEMEFG_BUILD_TYPE << ", `" << DEMEFG_BUILD_FLAGS << "` |\n"
       << "| Eigen, GSL, SUNDIALS | " << DEMEFG_EIGEN_VERSION << ", " << DEMEFG_GSL_VERSION << ", "
       << DEMEFG_SUNDIALS_VERSION << " |\n"
       << "| Boost, CGAL | " << DEMEFG_BOOST_VERSION << ", " << DEMEFG_CGAL_VERSION << " |\n"
       << "| CHOLMOD, Spectra | " << DEMEFG_CHOLMOD_VERSION << ", " << DEMEFG_SPECTRA_VERSION
       << " |\n"
       << "| BLAS | `" << DEMEFG_BLAS_LIBRARY << "` |\n"
       << "| sweep | " << (options.quick ? "quick" : "full") << " |\n"
       << "| studies | " << studies.size() << " of " << all_studies().size()
       << (full_report ? std::string() : ", --filter '" + escaped(options.filter) + "'") << " |\n"
       << "| total study time | " << markdown_cell(total) << " s |\n"
       << "| verdict | " << (all_passed ? "all studies pass" : "**some studies fail**") << " |\n\n"
       << "Wall times are of this machine and are the only numbers that change between runs.\n\n"
       << "## Contents\n\n"
       << contents.str()
       << (full_report ? "- [What the tests require](#what-the-tests-require)\n" : "") << "\n"
       << body.str() << (full_report ? render_test_requirements() : std::string()) << errata();
    write_file_atomically((fs::path(out.path()) / "verification.md").string(), md.str());
    out.commit();
    const std::string path = (fs::path(options.out_dir) / "verification.md").string();
    std::cout << "wrote " << path << (all_passed ? "" : " (some studies FAIL)") << "\n";
    return all_passed;
}

} // namespace demefg::reports
