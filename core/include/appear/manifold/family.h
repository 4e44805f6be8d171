#pragma once

#include <vector>

#include <appear/image/image.h>
#include <appear/manifold/manifold.h>

namespace appear {

// A parametrised family of manifolds g_t (thesis §7.4.1): one manifold per parameter value
// (time of day, season...), built from (images, t) pairs, with interpolation between members.
// Members must share space, dimension and grid size.
class ManifoldFamily {
  public:
    // Sorted by t on construction; throws InputError for fewer than one member, equal t values,
    // non-finite t, or members that differ in space, dimension or grid.
    ManifoldFamily(std::vector<double> params, std::vector<Manifold> members);

    const std::vector<double>& params() const { return m_params; }
    const std::vector<Manifold>& members() const { return m_members; }
    // The member for parameter t: nodes and densities interpolated linearly in the source space
    // between the two members around t (clamped to the ends).
    Manifold at(double t) const;

  private:
    std::vector<double> m_params;
    std::vector<Manifold> m_members;
};

// The family as one picture (thesis Fig. 7.28): column x is the family at t = x / (width - 1)
// of the members' range, row y its manifold at s = 1 - y / (height - 1) (curves; a patch's
// middle row t2 = 0.5).
Image renderFamily(const ManifoldFamily& family, int width, int height);

// HDR inputs: scales the image so that its `percentile` luminance is 1 (colours above are out of
// the lattice and counted there), so maps of any exposure share one lattice. Returns the scale;
// an all-black image is left as it is (scale 1).
double exposeToPercentile(ImageView linearRgb, double percentile = 0.99);

// The upper `fraction` of the rows (the sky of an equirectangular environment map) as a mask.
std::vector<uint8_t> topRowsMask(int width, int height, double fraction);

}  // namespace appear
