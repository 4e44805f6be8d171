#include <appear/color/self_check.h>

#include <algorithm>
#include <cmath>

#include <appear/color/delta_e.h>
#include <appear/color/lab.h>
#include <appear/color/reference_data.h>
#include <appear/color/srgb.h>

namespace appear {

ColorSelfCheck runColorSelfCheck() {
    ColorSelfCheck c;
    for (const Ciede2000TestPair& p : sharma2005TestPairs()) {
        c.sharmaMaxError = std::max(c.sharmaMaxError, std::fabs(deltaE2000(p.a, p.b) - p.deltaE));
        ++c.sharmaPairs;
    }
    auto rel = [](double got, double want) {
        return std::fabs(got - want) / std::max(1.0, std::fabs(want));
    };
    for (double r = -0.5; r <= 16.0; r += 0.25)
        for (double g = -0.5; g <= 16.0; g += 0.25)
            for (double b = -0.5; b <= 16.0; b += 0.25) {
                const Rgb back = labToLinearRgb(linearRgbToLab({r, g, b}));
                const Rgb enc = srgbDecode(srgbEncode(Rgb{r, g, b}));
                c.roundTripMaxError =
                    std::max({c.roundTripMaxError, rel(back.r, r), rel(back.g, g), rel(back.b, b)});
                c.srgbRoundTripMaxError = std::max(
                    {c.srgbRoundTripMaxError, rel(enc.r, r), rel(enc.g, g), rel(enc.b, b)});
                ++c.roundTripSamples;
            }
    return c;
}

}  // namespace appear
