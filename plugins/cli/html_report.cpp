#include "html_report.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <fmt/core.h>

namespace appear::cli {

std::string htmlEscape(const std::string& text) {
    std::string out;
    out.reserve(text.size());
    for (char c : text) {
        switch (c) {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            default:
                out += c;
        }
    }
    return out;
}

std::string htmlPage(const std::string& title, const std::string& body) {
    return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>" +
           htmlEscape(title) +
           "</title>\n<style>\n"
           "body{font-family:system-ui,sans-serif;max-width:1100px;margin:2em auto;padding:0 "
           "1em;color:#222}\n"
           "h1{font-size:1.6em}h2{border-bottom:1px solid "
           "#ccc;padding-bottom:.2em;margin-top:2em}\n"
           "table{border-collapse:collapse;margin:.5em 0}td,th{border:1px solid #ddd;padding:3px "
           "8px;"
           "text-align:right;font-variant-numeric:tabular-nums}th{background:#f4f4f4}\n"
           "td.l,th.l{text-align:left}.pass{color:#07641d;font-weight:bold}.fail{color:#b00;font-"
           "weight:bold}\n"
           ".thumbs{display:flex;flex-wrap:wrap;gap:6px}.thumbs "
           "figure{margin:0;text-align:center;font-size:.75em}\n"
           ".thumbs img{background:repeating-conic-gradient(#ddd 0 25%,#fff 0 50%) 0 0/16px 16px;"
           "border:1px solid #ccc;max-width:160px;max-height:160px}\n"
           "figure.big img{max-width:320px;max-height:320px}code{background:#f4f4f4;padding:0 "
           "3px}\n"
           "</style></head><body>\n" +
           body + "\n</body></html>\n";
}

std::string svgBarChart(const std::vector<std::pair<std::string, double>>& bars,
                        const std::string& unit, const std::vector<std::string>& highlight) {
    const int rowH = 18, labelW = 150, barW = 260, h = rowH * int(bars.size()) + 6;
    double top = 0;
    for (const auto& b : bars) top = std::max(top, b.second);
    if (!(top > 0)) top = 1;
    std::string svg = fmt::format(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" font-size=\"11\" "
        "font-family=\"sans-serif\">",
        labelW + barW + 70, h);
    for (size_t i = 0; i < bars.size(); ++i) {
        const int y = 3 + rowH * int(i);
        const double v = bars[i].second > 0 ? bars[i].second : 0;
        const bool hi =
            std::find(highlight.begin(), highlight.end(), bars[i].first) != highlight.end();
        svg += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text>", labelW - 6,
                           y + 12, htmlEscape(bars[i].first));
        svg += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{:.1f}\" height=\"{}\" fill=\"{}\"/>",
                           labelW, y + 2, barW * v / top, rowH - 5, hi ? "#c0392b" : "#5b84b1");
        svg += fmt::format("<text x=\"{:.1f}\" y=\"{}\">{:.2f}{}</text>",
                           labelW + barW * v / top + 4, y + 12, bars[i].second, htmlEscape(unit));
    }
    return svg + "</svg>";
}

std::string csvTable(const std::string& path) {
    std::ifstream in(path);
    if (!in) return "";
    std::string line, html = "<table>";
    bool header = true;
    while (std::getline(in, line)) {
        html += "<tr>";
        std::stringstream ss(line);
        for (std::string cell; std::getline(ss, cell, ',');) {
            char* end = nullptr;
            const double v = std::strtod(cell.c_str(), &end);
            const bool number = !header && !cell.empty() && end && *end == '\0';
            const std::string text = number ? fmt::format("{:.3g}", v) : htmlEscape(cell);
            html += header ? "<th>" + text + "</th>"
                           : (number ? "<td>" : "<td class=l>") + text + "</td>";
        }
        html += "</tr>\n";
        header = false;
    }
    return html + "</table>\n";
}

}  // namespace appear::cli
