#pragma once

// Small sampling helpers shared by direct lighting and the path tracer.

namespace appear {

// The power heuristic (Veach): the weight of a sample drawn with pdf a against another strategy
// that draws the same direction with pdf b; 0 when both are 0.
inline double powerHeuristic(double a, double b) {
    const double a2 = a * a, b2 = b * b;
    return a2 + b2 > 0 ? a2 / (a2 + b2) : 0.0;
}

// Sample k of n as a point of [0, 1)², jittered by (j1, j2) inside its stratum: a side x side
// grid when n is a square (side = its root), else n strata along the first coordinate.
struct Strata {
    int n = 1, side = 1;
    bool grid = true;
    double perSide = 1, perSample = 1;  // reciprocals: the strata are on the hot path
    explicit Strata(int count) : n(count) {
        while ((side + 1) * (side + 1) <= n) ++side;
        grid = side * side == n;
        perSide = 1.0 / side, perSample = 1.0 / n;
    }
    double u1(int k, double j1) const {
        return grid ? (k % side + j1) * perSide : (k + j1) * perSample;
    }
    double u2(int k, double j2) const { return grid ? (k / side + j2) * perSide : j2; }
};

}  // namespace appear
