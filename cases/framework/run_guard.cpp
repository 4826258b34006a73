#include "cases/framework/run_guard.hpp"

#include <cmath>
#include <filesystem>
#include <new>
#include <variant>

namespace demefg::cases {

namespace {

// The parameters the user set, "a=1, b=2" (or "the defaults").
std::string given_parameters(const Parameters& params) {
    std::string text;
    for (const auto& s : params.specs())
        if (params.given(s.name))
            text += (text.empty() ? "" : ", ") + s.name + "=" + params.text(s.name);
    return text.empty() ? "the defaults" : text;
}

void require_finite(const CaseResult& result, const std::string& context) {
    for (const auto& [name, value] : result.outputs)
        if (value && !std::isfinite(*value))
            throw RunFailure(context + ": output " + name + " = " + format_number(*value) +
                             " is not a finite number; no result is written");
    for (const Table& t : result.series)
        for (std::size_t r = 0; r < t.rows.size(); ++r)
            for (std::size_t c = 0; c < t.rows[r].size(); ++c)
                if (const double* x = std::get_if<double>(&t.rows[r][c]); x && !std::isfinite(*x))
                    throw RunFailure(context + ": series " + t.name + ", column " + t.columns[c] +
                                     ", row " + std::to_string(r + 1) + " = " + format_number(*x) +
                                     " is not a finite number");
}

} // namespace

CaseResult guarded_run(const std::string& case_name, const std::string& engine,
                       const Parameters& params, const std::function<CaseResult()>& compute) {
    const std::string context =
        "the " + engine + " of case " + case_name + " (" + given_parameters(params) + ")";
    CaseResult result;
    try {
        result = compute();
    } catch (const UsageError&) {
        throw;
    } catch (const RunFailure&) {
        throw;
    } catch (const std::bad_alloc&) {
        throw RunFailure(context + " ran out of memory; reduce the problem size");
    } catch (const std::length_error& e) {
        throw RunFailure(context + " asked for more memory than can exist (" + e.what() +
                         "); reduce the problem size");
    } catch (const std::exception& e) {
        throw RunFailure(context + " failed: " + e.what());
    }
    require_finite(result, context);
    return result;
}

StagedDirectory open_output_folder(const std::string& dir, const std::string& marker) {
    namespace fs = std::filesystem;
    const fs::path out = fs::path(dir).lexically_normal();
    std::error_code ec;
    if (dir.empty()) throw UsageError("option --out needs a folder name");
    if (fs::exists(out, ec)) {
        if (!fs::is_directory(out, ec))
            throw UsageError("option --out = '" + dir + "' is a file, not a folder");
        if (!fs::is_empty(out, ec) && !fs::exists(out / marker, ec))
            throw UsageError("option --out = '" + dir + "' is a folder with files but no " +
                             marker +
                             "; demefg replaces its "
                             "output folder whole, so name a new or empty folder, or an earlier "
                             "demefg output");
    }
    try {
        return StagedDirectory(out.string());
    } catch (const std::exception& e) {
        throw UsageError("option --out = '" + dir + "': cannot create a folder beside it (" +
                         e.what() + ")");
    }
}

} // namespace demefg::cases
