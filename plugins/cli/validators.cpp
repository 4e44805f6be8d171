#include "validators.h"

#include <cmath>
#include <string>

#include <fmt/format.h>

namespace appear::cli {

namespace {

// The number in `text`, or NaN when it is not one (the option's own parse reports that).
double numberIn(const std::string& text) {
    try {
        size_t used = 0;
        const double v = std::stod(text, &used);
        return used == text.size() ? v : NAN;
    } catch (const std::exception&) {
        return NAN;
    }
}

CLI::Validator check(std::string description, std::function<std::string(double)> why) {
    return CLI::Validator(
        [why](std::string& text) {
            const double v = numberIn(text);
            if (std::isnan(v)) return std::string();  // not a number: the type's own message
            const std::string reason = why(v);
            return reason.empty() ? reason : fmt::format("{} is not allowed: {}", text, reason);
        },
        std::move(description));
}

}  // namespace

CLI::Validator positive() {
    return check("> 0", [](double v) {
        return v > 0 && std::isfinite(v) ? "" : std::string("the value must be greater than 0");
    });
}

CLI::Validator nonNegative() {
    return check(">= 0", [](double v) {
        return v >= 0 && std::isfinite(v) ? "" : std::string("the value must be 0 or more");
    });
}

CLI::Validator inRange(double lo, double hi) {
    return check(fmt::format("{} to {}", lo, hi), [lo, hi](double v) {
        return v >= lo && v <= hi ? "" : fmt::format("the value must be from {} to {}", lo, hi);
    });
}

}  // namespace appear::cli
