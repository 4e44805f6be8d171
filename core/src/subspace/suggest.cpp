#include <appear/subspace/suggest.h>

#include <algorithm>
#include <cmath>

#include <appear/util/error.h>

namespace appear {

void SuggestionParams::validate() const {
    if (!(std::isfinite(varianceShare) && varianceShare > 0 && varianceShare <= 1))
        throw InputError("suggestions: the variance share must be in (0, 1]");
    if (!(std::isfinite(radiusScale) && radiusScale > 0))
        throw InputError("suggestions: the radius scale must be finite and > 0");
}

int suggestionDirections(const Subspace& s, double share) {
    if (s.size() == 0) return 0;
    const double total = s.totalVariance > 0 ? s.totalVariance : 1.0;
    double sum = 0;
    for (int j = 0; j < s.size(); ++j) {
        sum += s.eigenvalues[size_t(j)];
        if (sum >= share * total) return j + 1;
    }
    return s.size();
}

std::vector<Suggestion> suggest(const Subspace& s, const std::vector<float>& query,
                                const SuggestionParams& params) {
    params.validate();
    if (query.size() != size_t(s.size()))
        throw InputError("suggestions: the query's coordinates do not match the subspace");
    const int nd = suggestionDirections(s, params.varianceShare);
    std::vector<Suggestion> out;
    if (nd == 0) return out;
    auto whiten = [&](const std::vector<float>& x, int j) {
        const double sd = std::sqrt(s.eigenvalues[size_t(j)]);
        return sd > 0 ? double(x[size_t(j)]) / sd : 0.0;
    };
    double rho = 0;
    for (const auto& x : s.coordinates) {
        double r2 = 0;
        for (int j = 0; j < nd; ++j) r2 += whiten(x, j) * whiten(x, j);
        rho = std::max(rho, std::sqrt(r2));
    }
    rho *= params.radiusScale;
    if (!(rho > 0)) rho = params.radiusScale;  // one training image: a sphere of one σ
    double q2 = 0;
    for (int j = 0; j < nd; ++j) q2 += whiten(query, j) * whiten(query, j);
    for (int j = 0; j < nd; ++j) {
        // |z_q + t e_j|² = ρ²: t² + 2 t z_j + |z_q|² − ρ² = 0.
        const double zj = whiten(query, j);
        const double disc = zj * zj - q2 + rho * rho;
        if (disc < 0) continue;
        for (double sign : {-1.0, 1.0}) {
            const double t = -zj + sign * std::sqrt(disc);
            if (sign > 0 && disc == 0) continue;  // one touching point, once
            Suggestion sg;
            sg.direction = j, sg.step = t;
            sg.coordinates = query;
            sg.coordinates[size_t(j)] = float((zj + t) * std::sqrt(s.eigenvalues[size_t(j)]));
            out.push_back(std::move(sg));
        }
    }
    return out;
}

}  // namespace appear
