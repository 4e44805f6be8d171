#include <appear/files/strokes_json.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include <appear/color/srgb.h>
#include <appear/files/histogram_file.h>
#include <appear/util/error.h>

namespace appear::files {
namespace {

using nlohmann::json;

constexpr size_t kMaxStrokesFile = size_t(64) << 20;

int hexDigit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

// The stroke's colour as sRGB-encoded values in [0, 1]; false when it is not one of the forms.
bool encodedColour(const json& c, double out[3]) {
    if (c.is_string()) {
        const std::string s = c.get<std::string>();
        if (s.size() != 7 || s[0] != '#') return false;
        for (int k = 0; k < 3; ++k) {
            const int hi = hexDigit(s[size_t(1 + 2 * k)]), lo = hexDigit(s[size_t(2 + 2 * k)]);
            if (hi < 0 || lo < 0) return false;
            out[k] = (16 * hi + lo) / 255.0;
        }
        return true;
    }
    if (!c.is_array() || c.size() != 3) return false;
    for (int k = 0; k < 3; ++k) {
        if (!c[size_t(k)].is_number()) return false;
        out[k] = c[size_t(k)].get<double>();
        if (!(std::isfinite(out[k]) && out[k] >= 0 && out[k] <= 1)) return false;
    }
    return true;
}

}  // namespace

std::vector<Stroke> parseStrokesJson(std::string_view text, const std::string& what) {
    json doc;
    try {
        doc = json::parse(text);
    } catch (const json::exception& e) {
        throw InputError(what + ": not JSON (" + e.what() + ")");
    }
    if (!doc.is_object() || !doc.contains("strokes") || !doc["strokes"].is_array())
        throw InputError(what +
                         ": expected {\"strokes\": [...]} (docs: appear subspace edit --help)");
    std::vector<Stroke> strokes;
    for (size_t i = 0; i < doc["strokes"].size(); ++i) {
        const json& s = doc["strokes"][i];
        const std::string where = what + ": stroke " + std::to_string(i + 1);
        if (!s.is_object()) throw InputError(where + " is not an object");
        Stroke st;
        double c[3];
        if (!s.contains("colour") || !encodedColour(s["colour"], c))
            throw InputError(where +
                             ": \"colour\" must be \"#rrggbb\" or three sRGB values in [0, 1]");
        for (int k = 0; k < 3; ++k) st.rgba[k] = float(srgbDecode(c[k]));
        if (!s.contains("width") || !s["width"].is_number() || !(s["width"].get<double>() > 0) ||
            !std::isfinite(s["width"].get<double>()))
            throw InputError(where + ": \"width\" must be a positive number of pixels");
        st.width = s["width"].get<double>();
        if (s.contains("opacity")) {
            const double o = s["opacity"].is_number() ? s["opacity"].get<double>() : -1;
            if (!(o >= 0 && o <= 1)) throw InputError(where + ": \"opacity\" must be in [0, 1]");
            st.rgba[3] = float(o);
        }
        if (!s.contains("points") || !s["points"].is_array() || s["points"].empty())
            throw InputError(where + ": \"points\" must be a list of at least one [x, y]");
        for (const json& p : s["points"]) {
            if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
                throw InputError(where + ": every point must be [x, y]");
            const Point2 q{p[0].get<double>(), p[1].get<double>()};
            if (!std::isfinite(q.x) || !std::isfinite(q.y))
                throw InputError(where + ": a point is not finite");
            st.points.push_back(q);
        }
        strokes.push_back(std::move(st));
    }
    if (strokes.empty()) throw InputError(what + ": no strokes");
    return strokes;
}

std::vector<Stroke> readStrokesJson(const std::string& path) {
    return parseStrokesJson(readSmallFile(path, kMaxStrokesFile), path);
}

}  // namespace appear::files
