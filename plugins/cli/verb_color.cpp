// appear color: convert colour values between spaces, and colour differences.

#include <map>
#include <memory>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <appear/color/delta_e.h>
#include <appear/color/lab.h>
#include <appear/color/srgb.h>
#include <appear/color/xyz.h>

#include "verbs.h"

namespace appear::cli {

namespace {

enum class Space { Linear, Srgb, Srgb255, Xyz, Lab, Lch };

const std::map<std::string, Space> kSpaces = {{"linear", Space::Linear},   {"srgb", Space::Srgb},
                                              {"srgb255", Space::Srgb255}, {"xyz", Space::Xyz},
                                              {"lab", Space::Lab},         {"lch", Space::Lch}};

const char* kSpaceHelp =
    "linear (linear Rec.709/sRGB, white = 1 1 1), srgb (encoded, 0-1), srgb255 (encoded, "
    "0-255), xyz (CIE 1931, D65 white Y = 1), lab (CIELAB, D65), lch (CIELCh, hue in degrees)";

Lab toLab(Space s, const double* v) {
    switch (s) {
        case Space::Linear:
            return linearRgbToLab({v[0], v[1], v[2]});
        case Space::Srgb:
            return srgbToLab({v[0], v[1], v[2]});
        case Space::Srgb255:
            return srgbToLab({v[0] / 255.0, v[1] / 255.0, v[2] / 255.0});
        case Space::Xyz:
            return xyzToLab({v[0], v[1], v[2]});
        case Space::Lab:
            return {v[0], v[1], v[2]};
        case Space::Lch:
            return lchToLab({v[0], v[1], v[2]});
    }
    return {};
}

std::array<double, 3> fromLab(Space s, const Lab& c) {
    switch (s) {
        case Space::Linear: {
            const Rgb r = labToLinearRgb(c);
            return {r.r, r.g, r.b};
        }
        case Space::Srgb: {
            const Rgb r = labToSrgb(c);
            return {r.r, r.g, r.b};
        }
        case Space::Srgb255: {
            const Rgb r = labToSrgb(c);
            return {r.r * 255, r.g * 255, r.b * 255};
        }
        case Space::Xyz: {
            const Xyz x = labToXyz(c);
            return {x.x, x.y, x.z};
        }
        case Space::Lab:
            return {c.L, c.a, c.b};
        case Space::Lch: {
            const LCh l = labToLch(c);
            return {l.L, l.C, l.h};
        }
    }
    return {};
}

struct ColorOptions {
    std::string from = "srgb", to = "lab", space;
    bool lab = false, srgb = false, srgb255 = false, linear = false;
    std::string formula = "2000";
    std::vector<double> values;
    bool json = false;
};

// The --space value, or the shortcut flag that was given (--lab, --srgb...).
Space chosenSpace(const ColorOptions& o) {
    int flags = int(o.lab) + int(o.srgb) + int(o.srgb255) + int(o.linear);
    if (flags > 1 || (flags == 1 && !o.space.empty()))
        throw CLI::ValidationError("give one of --space, --lab, --srgb, --srgb255, --linear");
    if (o.lab) return Space::Lab;
    if (o.srgb) return Space::Srgb;
    if (o.srgb255) return Space::Srgb255;
    if (o.linear) return Space::Linear;
    return kSpaces.at(o.space.empty() ? "lab" : o.space);
}

void requireFinite(const std::vector<double>& v) {
    for (double x : v)
        if (!std::isfinite(x)) throw CLI::ValidationError("colour values must be finite numbers");
}

void addConvert(CLI::App* cmd, const std::shared_ptr<ColorOptions>& o, ExitCode& exit) {
    auto spaceCheck = CLI::IsMember(kSpaces);
    auto* convert = cmd->add_subcommand("convert", "Convert one colour between spaces");
    convert->add_option("--from", o->from, std::string("Input space: ") + kSpaceHelp)
        ->check(spaceCheck)
        ->capture_default_str();
    convert->add_option("--to", o->to, "Output space (same names)")
        ->check(spaceCheck)
        ->capture_default_str();
    convert->add_option("values", o->values, "Three components")->expected(3)->required();
    convert->add_flag("--json", o->json, "Print JSON");
    convert->footer(
        "Examples:\n  appear color convert --from srgb255 --to lab 255 0 0\n"
        "  appear color convert --from lab --to linear 50 20 -10");
    convert->callback([o, &exit] {
        requireFinite(o->values);
        const auto out = fromLab(kSpaces.at(o->to), toLab(kSpaces.at(o->from), o->values.data()));
        if (o->json)
            fmt::print("{}\n",
                       nlohmann::json{
                           {"from", o->from}, {"to", o->to}, {"input", o->values}, {"output", out}}
                           .dump());
        else
            fmt::print("{:.6f} {:.6f} {:.6f}\n", out[0], out[1], out[2]);
        exit.value = 0;
    });
}

void addDeltaE(CLI::App* cmd, const std::shared_ptr<ColorOptions>& o, ExitCode& exit) {
    auto spaceCheck = CLI::IsMember(kSpaces);
    auto* de = cmd->add_subcommand("delta-e", "Colour difference between two colours");
    de->add_option("--space", o->space,
                   std::string("Space of both colours (default lab): ") + kSpaceHelp)
        ->check(spaceCheck);
    de->add_flag("--lab", o->lab, "Colours are CIELAB (the default)");
    de->add_flag("--srgb", o->srgb, "Colours are encoded sRGB in 0-1");
    de->add_flag("--srgb255", o->srgb255, "Colours are encoded sRGB in 0-255");
    de->add_flag("--linear", o->linear, "Colours are linear Rec.709 RGB");
    de->add_option("--formula", o->formula, "2000 (CIEDE2000) or 76 (CIE76, Euclidean in Lab)")
        ->check(CLI::IsMember({"2000", "76"}))
        ->capture_default_str();
    de->add_option("values", o->values, "Six components: the first colour, then the second")
        ->expected(6)
        ->required();
    de->add_flag("--json", o->json, "Print JSON");
    de->footer(
        "Examples:\n  appear color delta-e --lab 50 2.6772 -79.7751 50 0 -82.7485   (prints "
        "2.0425)\n"
        "  appear color delta-e --srgb255 255 0 0 250 10 10");
    de->callback([o, &exit] {
        requireFinite(o->values);
        const Space s = chosenSpace(*o);
        const Lab a = toLab(s, o->values.data()), b = toLab(s, o->values.data() + 3);
        const double d = o->formula == "76" ? deltaE76(a, b) : deltaE2000(a, b);
        if (o->json)
            fmt::print("{}\n",
                       nlohmann::json{{"formula", o->formula == "76" ? "CIE76" : "CIEDE2000"},
                                      {"lab1", {a.L, a.a, a.b}},
                                      {"lab2", {b.L, b.a, b.b}},
                                      {"delta_e", d}}
                           .dump());
        else
            fmt::print("{:.4f}\n", d);
        exit.value = 0;
    });
}

}  // namespace

void addColorVerb(CLI::App& app, ExitCode& exit) {
    auto* cmd =
        app.add_subcommand("color", "Convert colour values between spaces; colour differences");
    cmd->require_subcommand(1);
    cmd->footer(
        "Examples:\n  appear color convert --from srgb255 --to lab 255 0 0\n"
        "  appear color delta-e --lab 50 2.6772 -79.7751 50 0 -82.7485\n"
        "Run `appear color VERB --help` for a verb's options.");
    auto o = std::make_shared<ColorOptions>();  // the two subcommands share the parsed values
    addConvert(cmd, o, exit);
    addDeltaE(cmd, o, exit);
}

}  // namespace appear::cli
