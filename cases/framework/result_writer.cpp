#include "cases/framework/result_writer.hpp"

#include "cases/framework/atomic_files.hpp"
#include "cases/framework/csv.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace demefg::cases {

std::optional<double> CaseResult::get(const std::string& name) const {
    for (const auto& [n, v] : outputs)
        if (n == name) return v;
    throw std::invalid_argument("no output named " + name);
}

void write_result(const std::string& dir, const std::string& case_name, const Parameters& params,
                  const CaseResult& result) {
    std::filesystem::create_directories(dir);
    nlohmann::ordered_json j;
    j["case"] = case_name;
    j["engine"] = result.engine;
    nlohmann::ordered_json p = nlohmann::ordered_json::object();
    for (const auto& s : params.specs()) {
        if (s.is_choice)
            p[s.name] = params.choice(s.name);
        else if (auto v = params.optional_number(s.name))
            p[s.name] = *v;
        else
            p[s.name] = nullptr;
    }
    j["parameters"] = p;
    nlohmann::ordered_json o = nlohmann::ordered_json::object();
    for (const auto& [name, value] : result.outputs)
        if (value) o[name] = *value; // an output that does not apply is absent, never null
    j["outputs"] = o;
    nlohmann::ordered_json series = nlohmann::ordered_json::object();
    for (const auto& t : result.series)
        series[t.name] = t.name + ".csv";
    j["series"] = series;
    if (!result.outcome.empty()) j["outcome"] = result.outcome;
    j["warnings"] = result.warnings;
    j["notes"] = result.notes;
    j["wall_seconds"] = result.wall_seconds;
    // Series first, result.json last: a result.json on disk means the run completed.
    for (const auto& t : result.series)
        write_file_atomically((std::filesystem::path(dir) / (t.name + ".csv")).string(), to_csv(t));
    write_file_atomically((std::filesystem::path(dir) / "result.json").string(), j.dump(2) + "\n");
}

std::string summary_text(const std::string& case_name, const Parameters& params,
                         const CaseResult& result) {
    std::ostringstream out;
    out << case_name << " (" << result.engine << ")\n  parameters:";
    int k = 0;
    for (const auto& s : params.specs()) {
        out << (k++ % 4 == 0 ? "\n    " : "  ") << s.name << "=" << params.text(s.name);
    }
    out << "\n";
    if (!result.outcome.empty()) out << "  outcome: " << result.outcome << "\n";
    out << "  outputs:\n";
    for (const auto& [name, value] : result.outputs) {
        if (!value) continue; // does not apply to this run
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.10g", *value);
        out << "    " << name << " = " << buf << "\n";
    }
    for (const auto& w : result.warnings)
        out << "  WARNING: " << w << "\n";
    for (const auto& n : result.notes)
        out << "  note: " << n << "\n";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3g", result.wall_seconds);
    out << "  wall time: " << buf << " s\n";
    return out.str();
}

} // namespace demefg::cases
