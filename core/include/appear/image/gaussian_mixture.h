#pragma once

// A mixture of full-covariance Gaussians over 3-vectors (pixel colours), fitted the way GrabCut
// fits its colour models (Rother et al. 2004): k-means for the initial split, then each point is
// hard-assigned to its most likely component and the components re-estimated.

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace appear {

using Vec3d = std::array<double, 3>;

class GaussianMixture3 {
  public:
    struct Component {
        double weight = 0;
        Vec3d mean{};
        std::array<double, 9> inverse{};  // of the regularised covariance, row-major
        double logNormaliser = 0;         // log(weight) - log((2 pi)^1.5 sqrt(det))
    };

    // `components` >= 1 from `points` (k-means seeded with `seed`, `kmeansIterations` rounds).
    // Every covariance gets `regulariser` added to its diagonal, so a flat cluster (a uniform
    // background) stays invertible. Throws InputError for no points.
    static GaussianMixture3 fit(const std::vector<Vec3d>& points, int components, uint64_t seed,
                                double regulariser = 1.0, int kmeansIterations = 10);

    // Re-estimates every component from the points assigned to it (component ids in
    // [0, components())); a component given no point is dropped (weight 0).
    void refit(const std::vector<Vec3d>& points, const std::vector<int>& assignment);

    // The component with the highest weighted density at x.
    int mostLikely(const Vec3d& x) const;
    // -log of the mixture's density at x (finite for finite x: log-sum-exp).
    double negLogDensity(const Vec3d& x) const;

    int components() const { return int(m_components.size()); }
    const Component& component(int k) const { return m_components[size_t(k)]; }

  private:
    void estimate(const std::vector<Vec3d>& points, const std::vector<int>& assignment);
    double logWeightedDensity(int k, const Vec3d& x) const;

    std::vector<Component> m_components;
    double m_regulariser = 1.0;
};

}  // namespace appear
