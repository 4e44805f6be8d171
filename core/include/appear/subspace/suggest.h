#pragma once

#include <vector>

#include <appear/subspace/subspace.h>

namespace appear {

// Shape and colour suggestions (thesis §6.3.2). In whitened coordinates z_j = x_j / sqrt(λ_j),
// the fewest leading directions n_d whose eigenvalues cover `varianceShare` of the total
// variance; for each, the line through the query's z along that direction meets the
// n_d-dimensional sphere of radius ρ = radiusScale × the largest ‖z‖ (over those directions) of
// a training image at up to two points: the suggestions. A query outside the sphere along a
// direction the line misses gives none there. Coordinates beyond n_d keep the query's.
struct SuggestionParams {
    double varianceShare = 0.7;  // thesis: 70%
    double radiusScale = 1.0;
    void validate() const;
};

struct Suggestion {
    int direction = 0;               // which eigen-direction
    double step = 0;                 // along it, in σ (signed)
    std::vector<float> coordinates;  // x, ready for reconstruct()
};

// n_d: at least 1 when the subspace has a direction, 0 for a subspace of the mean alone.
int suggestionDirections(const Subspace& subspace, double varianceShare);

std::vector<Suggestion> suggest(const Subspace& subspace,
                                const std::vector<float>& queryCoordinates,
                                const SuggestionParams& params = {});

}  // namespace appear
