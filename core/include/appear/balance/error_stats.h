#pragma once

#include <vector>

namespace appear {

// The summary statistics the colour-constancy literature reports for angular errors (Hordley &
// Finlayson 2006, Gijsenij et al. 2011): mean, median, Tukey's trimean (Q1 + 2 Q2 + Q3) / 4, the
// mean of the best 25% and of the worst 25%, and the maximum. Empty input gives all zeros.
struct AngularErrorStats {
    double mean = 0, median = 0, trimean = 0, best25 = 0, worst25 = 0, max = 0;
    int count = 0;
};

AngularErrorStats summarizeAngularErrors(std::vector<double> errors);

}  // namespace appear
