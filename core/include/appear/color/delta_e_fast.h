#pragma once

namespace appear {

// CIEDE2000 in single precision with a polynomial atan2 and the hue weighting T from one
// sin/cos pair (multiple-angle identities), for inner loops that rank candidates (the SOM's
// best-matching unit). Within 2e-3 of deltaE2000() over L in [0, 100], a and b in [-128, 128]
// (tests/unit/color/delta_e_test.cpp); use deltaE2000() wherever a value is reported.
float deltaE2000Fast(float L1, float a1, float b1, float L2, float a2, float b2);

}  // namespace appear
