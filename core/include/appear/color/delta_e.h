#pragma once

#include <appear/color/types.h>

namespace appear {

// Parametric weights of CIEDE2000; 1, 1, 1 are the reference conditions.
struct DeltaE2000Weights {
    double kL = 1.0, kC = 1.0, kH = 1.0;
};

// CIEDE2000 colour difference (CIE 142-2001), written as in Sharma, Wu & Dalal (2005),
// "The CIEDE2000 color-difference formula: implementation notes, supplementary test data, and
// mathematical observations", eqs. (1)-(22). Edge cases handled as the paper prescribes:
//  - a colour with C' = 0 has hue angle 0 (eq. 7, atan2(0, 0) avoided);
//  - when C'1 C'2 = 0 the hue difference is 0 (eq. 10) and the mean hue is h'1 + h'2 (eq. 14);
//  - hue differences and means wrap correctly across 0/360 degrees.
// Symmetric in its arguments; finite for all finite inputs.
double deltaE2000(const Lab& a, const Lab& b, const DeltaE2000Weights& w = {});

// CIE76: Euclidean distance in CIELAB.
double deltaE76(const Lab& a, const Lab& b);

}  // namespace appear
