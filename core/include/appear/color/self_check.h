#pragma once

namespace appear {

// The colour-science checks the demo report shows, computed live by the shipped code.
struct ColorSelfCheck {
    int sharmaPairs = 0;
    double sharmaMaxError = 0;         // max |ΔE00 - published| over Sharma et al.'s 34 pairs
    double roundTripMaxError = 0;      // max relative error of RGB -> XYZ -> Lab -> XYZ -> RGB
    long long roundTripSamples = 0;    // over a grid of [-0.5, 16]^3, out-of-gamut and HDR included
    double srgbRoundTripMaxError = 0;  // encode -> decode over the same range
};

ColorSelfCheck runColorSelfCheck();

}  // namespace appear
