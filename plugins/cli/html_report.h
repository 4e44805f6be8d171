#pragma once

#include <string>
#include <utility>
#include <vector>

namespace appear::cli {

// Escapes text for HTML element content and attribute values.
std::string htmlEscape(const std::string& text);

// The shared page frame of appear's reports: title, a small stylesheet (checkerboard behind
// transparent thumbnails, readable tables), body.
std::string htmlPage(const std::string& title, const std::string& body);

// A horizontal bar chart as inline SVG (no script, no file): one bar per (label, value), the
// value printed after it with `unit`; bars scaled to the largest value; `highlight` labels drawn
// in a second colour.
std::string svgBarChart(const std::vector<std::pair<std::string, double>>& bars,
                        const std::string& unit, const std::vector<std::string>& highlight = {});

// A CSV file (first line the header, comma-separated, no quoting) as an HTML table, numbers
// shown with 3 significant digits; "" when the file cannot be read.
std::string csvTable(const std::string& path);

}  // namespace appear::cli
