#pragma once

#include <span>

#include <appear/color/types.h>

namespace appear {

// One published CIEDE2000 test pair.
struct Ciede2000TestPair {
    Lab a, b;
    double deltaE;  // rounded to 4 decimals in the publication
};

// The complete test data of Sharma, Wu & Dalal (2005), "The CIEDE2000 color-difference formula:
// implementation notes, supplementary test data, and mathematical observations", Table 1: 34
// pairs chosen to exercise every branch of the formula (hue wrap-around, achromatic colours, the
// rotation term...). Used by the unit tests and the demo report's colour checks.
std::span<const Ciede2000TestPair> sharma2005TestPairs();

}  // namespace appear
