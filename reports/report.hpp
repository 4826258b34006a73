// The verification report: every study run, rendered to DIR/verification.md with figures
// (SVG by gnuplot, each with the CSV of its curves beside it) and the tables as CSV in
// DIR/data/. Never edited by hand; deterministic but for the wall times.
#pragma once

#include "cases/framework/study.hpp"

#include <string>
#include <vector>

namespace demefg::reports {

struct ReportOptions {
    std::string out_dir = "report";
    bool quick = false;
    std::string filter = ".*"; ///< POSIX extended regular expression on the study ids
};

/// Run the studies whose id matches the filter (printing progress) and write the report,
/// as a whole: DIR is replaced only once every study has run. Returns true when every
/// study's checks passed. Throws UsageError for a filter that is invalid or matches none.
bool write_report(const ReportOptions& options);

/// Render one study as markdown and write its CSV and figures under `dir`.
std::string render_study(const cases::Study& study, const std::string& dir);

/// `text` for a markdown table cell: the column separator '|' escaped.
std::string escaped(const std::string& text);

/// The section listing every test program's tests with their Boost.Test descriptions.
std::string render_test_requirements();

/// Write one figure: DIR/figures/NAME.csv (curve, x, y) and DIR/figures/NAME.svg (gnuplot;
/// skipped with a note when gnuplot is not installed). Returns the markdown that embeds it.
std::string render_figure(const cases::Figure& figure, const cases::Study& study,
                          const std::string& dir);

} // namespace demefg::reports
