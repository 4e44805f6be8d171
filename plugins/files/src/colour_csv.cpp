#include <appear/files/colour_csv.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include <appear/files/histogram_file.h>
#include <appear/util/error.h>

namespace appear::files {

namespace {

std::vector<std::string> splitCsv(const std::string& line) {
    std::vector<std::string> out;
    std::string cell;
    std::istringstream in(line);
    while (std::getline(in, cell, ',')) {
        const size_t a = cell.find_first_not_of(" \t\r\""), b = cell.find_last_not_of(" \t\r\"");
        out.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
    }
    return out;
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

}  // namespace

ColourList readColourCsv(const std::string& path) {
    const std::string text = readSmallFile(path, size_t(256) << 20);
    std::istringstream in(text);
    std::string line;
    int lineNo = 0;
    int col[3] = {-1, -1, -1}, weightCol = -1;
    ColourList list;
    bool header = false, scale255 = false;
    while (std::getline(in, line)) {
        ++lineNo;
        if (line.find_first_not_of(" \t\r") == std::string::npos ||
            line[line.find_first_not_of(" \t")] == '#')
            continue;
        const std::vector<std::string> cells = splitCsv(line);
        auto where = [&](int n) { return path + ":" + std::to_string(n) + ": "; };
        if (!header) {
            for (size_t i = 0; i < cells.size(); ++i) {
                const std::string c = cells[i], lc = lower(c);
                if (c == "L")
                    col[0] = int(i), list.space = ColourList::Space::Lab;
                else if (c == "a" && list.space == ColourList::Space::Lab && col[0] >= 0)
                    col[1] = int(i);
                else if (c == "b" && list.space == ColourList::Space::Lab && col[0] >= 0)
                    col[2] = int(i);
                else if (lc == "r")
                    col[0] = int(i), list.space = ColourList::Space::Srgb;
                else if (lc == "g")
                    col[1] = int(i);
                else if (lc == "b" && list.space == ColourList::Space::Srgb)
                    col[2] = int(i);
                else if (lc == "weight")
                    weightCol = int(i);
            }
            if (col[0] < 0 || col[1] < 0 || col[2] < 0)
                throw InputError(where(lineNo) +
                                 "the header must name the columns L,a,b or r,g,b (got '" + line +
                                 "')");
            header = true;
            continue;
        }
        double v[3];
        for (int k = 0; k < 3; ++k) {
            if (size_t(col[k]) >= cells.size())
                throw InputError(where(lineNo) + "the row has too few columns");
            char* end = nullptr;
            v[k] = std::strtod(cells[size_t(col[k])].c_str(), &end);
            if (cells[size_t(col[k])].empty() || *end != '\0' || !std::isfinite(v[k]))
                throw InputError(where(lineNo) + "'" + cells[size_t(col[k])] +
                                 "' is not a finite number");
        }
        double w = 1;
        if (weightCol >= 0) {
            if (size_t(weightCol) >= cells.size())
                throw InputError(where(lineNo) + "the row has no weight");
            char* end = nullptr;
            w = std::strtod(cells[size_t(weightCol)].c_str(), &end);
            if (*end != '\0' || !(w >= 0) || !std::isfinite(w))
                throw InputError(where(lineNo) + "weights must be finite and >= 0");
        }
        if (list.space == ColourList::Space::Srgb && (v[0] > 1 || v[1] > 1 || v[2] > 1))
            scale255 = true;
        list.values.push_back({v[0], v[1], v[2]});
        list.weights.push_back(w);
    }
    if (!header) throw InputError(path + ": no header line (L,a,b or r,g,b)");
    if (list.values.empty()) throw InputError(path + ": the colour list is empty");
    if (scale255)
        for (Rgb& c : list.values) c = {c.r / 255.0, c.g / 255.0, c.b / 255.0};
    return list;
}

}  // namespace appear::files
