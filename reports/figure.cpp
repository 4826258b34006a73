#include "reports/report.hpp"

#include "cases/framework/atomic_files.hpp"
#include "cases/framework/csv.hpp"
#include "cases/framework/parameters.hpp" // format_number
#include "generated/build_info.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace demefg::reports {

using namespace demefg::cases;

namespace {

std::string cell_as_text(const Cell& c) {
    if (const double* d = std::get_if<double>(&c)) return format_number(*d);
    if (const long long* i = std::get_if<long long>(&c)) return std::to_string(*i);
    return std::get<std::string>(c);
}

double cell_as_number(const Cell& c) {
    if (const double* d = std::get_if<double>(&c)) return *d;
    if (const long long* i = std::get_if<long long>(&c)) return double(*i);
    return std::nan("");
}

std::string quoted(const std::string& s) {
    std::string q = "\"";
    for (char ch : s)
        q += ch == '"' ? std::string("\\\"") : std::string(1, ch);
    return q + "\"";
}

} // namespace

std::string render_figure(const Figure& figure, const Study& study, const std::string& dir) {
    namespace fs = std::filesystem;
    const fs::path figures = fs::path(dir) / "figures";
    fs::create_directories(figures);

    // The data of every curve in long form: curve index, x, y.
    Table data;
    data.name = figure.name;
    data.columns = {"curve", "title", figure.xlabel, figure.ylabel};
    for (std::size_t k = 0; k < figure.curves.size(); ++k) {
        const Curve& c = figure.curves[k];
        const Table& t = study.table(c.table);
        const std::size_t ix = t.column_index(c.x), iy = t.column_index(c.y);
        const std::size_t jf = c.filter_column.empty() ? 0 : t.column_index(c.filter_column);
        for (const auto& row : t.rows) {
            if (!c.filter_column.empty() && cell_as_text(row.at(jf)) != c.filter_value) continue;
            const double x = cell_as_number(row.at(ix)), y = cell_as_number(row.at(iy));
            if (!std::isfinite(x) || !std::isfinite(y)) continue;
            if ((figure.log_x && x <= 0) || (figure.log_y && y <= 0)) continue;
            std::string title = c.title;
            for (char& ch : title)
                if (ch == ',') ch = ';';
            data.add_row({(long long)k, title, x, y});
        }
    }
    const std::string csv = (figures / (figure.name + ".csv")).string();
    write_file_atomically(csv, to_csv(data));

    const std::string gnuplot = DEMEFG_GNUPLOT;
    std::ostringstream md;
    md << "![" << figure.title << "](figures/" << figure.name << ".svg)\n\n"
       << "Data: [figures/" << figure.name << ".csv](figures/" << figure.name << ".csv)\n\n";
    if (gnuplot.empty() || gnuplot.find("NOTFOUND") != std::string::npos) {
        md << "(gnuplot was not found at build time: the figure was not drawn.)\n\n";
        return md.str();
    }
    std::ostringstream gp;
    gp << "set terminal svg size 760,620 dynamic font 'Helvetica,12'\n"
       << "set output " << quoted((figures / (figure.name + ".svg.tmp")).string()) << "\n"
       << "set datafile separator ','\n"
       << "set title " << quoted(figure.title) << " noenhanced\n"
       << "set xlabel " << quoted(figure.xlabel) << " noenhanced\n"
       << "set ylabel " << quoted(figure.ylabel) << " noenhanced\n"
       << "set key below left horizontal maxcols 2 noenhanced\nset grid\n"
       << (figure.log_x ? "set logscale x\nset format x '10^{%L}'\n" : "")
       << (figure.log_y ? "set logscale y\nset format y '10^{%L}'\n" : "") << "plot ";
    bool any = false;
    for (std::size_t k = 0; k < figure.curves.size(); ++k) {
        bool has_rows = false;
        for (const auto& row : data.rows)
            if (std::get<long long>(row[0]) == (long long)k) has_rows = true;
        if (!has_rows) continue;
        gp << (any ? ", \\\n     " : "") << quoted(csv) << " every ::1 using "
           << "(column(1) == " << k << " ? column(3) : NaN):4 with " << figure.curves[k].style
           << " title " << quoted(figure.curves[k].title);
        any = true;
    }
    gp << "\n";
    if (!any) return md.str() + "(no finite data to draw)\n\n";
    const std::string script = (figures / (figure.name + ".gp")).string();
    write_file_atomically(script, gp.str());
    const std::string cmd = quoted(gnuplot) + " " + quoted(script) + " 2>/dev/null";
    if (std::system(cmd.c_str()) == 0)
        fs::rename(figures / (figure.name + ".svg.tmp"), figures / (figure.name + ".svg"));
    else
        md << "(gnuplot failed on " << figure.name << ".gp)\n\n";
    return md.str();
}

} // namespace demefg::reports
