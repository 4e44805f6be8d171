#include <appear/subspace/subspace_render.h>

#include <algorithm>
#include <cmath>

#include <appear/image/resize.h>
#include <appear/util/error.h>

namespace appear {
namespace {

void checkVector(const Subspace& s, const std::vector<float>& v) {
    if (v.size() != size_t(s.dimension()))
        throw InputError("subspace: a vector of " + std::to_string(v.size()) +
                         " values does not match the subspace's " + std::to_string(s.dimension()));
}

}  // namespace

Image vectorColour(const Subspace& s, const std::vector<float>& v) {
    checkVector(s, v);
    Image out(s.resolution, s.resolution, 3);
    for (int i = 0; i < 3 * s.pixels(); ++i)
        out.data()[i] = std::isfinite(v[size_t(i)]) ? v[size_t(i)] : 0.0f;
    return out;
}

Flow vectorDeformation(const Subspace& s, const std::vector<float>& v, int size, int nthreads) {
    checkVector(s, v);
    Flow small(s.resolution, s.resolution);
    const size_t at = size_t(3 * s.pixels());
    for (int i = 0; i < 2 * s.pixels(); ++i) {
        const float d = v[at + size_t(i)];
        small.field.data()[i] =
            std::isfinite(d) ? d * float(s.resolution) : 0.0f;  // canvas units -> small-grid pixels
    }
    return resizeFlow(small, size, size, nthreads);
}

Image renderVector(const Subspace& s, const std::vector<float>& v, int nthreads) {
    const int n = s.canvasSize;
    const Image colour = resize(vectorColour(s, v).view(), n, n, nthreads);
    Image onReference(n, n, 4);
    for (int64_t i = 0; i < onReference.pixelCount(); ++i) {
        for (int c = 0; c < 3; ++c)
            onReference.data()[4 * i + c] = std::max(0.0f, colour.data()[3 * i + c]);
        onReference.data()[4 * i + 3] = s.reference.data()[4 * i + 3];
    }
    // The deformation maps reference pixels into the instance; the picture of the instance
    // needs, per instance pixel, the reference pixel that lands there: the inverse.
    const Flow toInstance = vectorDeformation(s, v, n, nthreads);
    Image out = warpByFlow(onReference.view(), invertFlow(toInstance, 30, nthreads), nthreads);
    for (int64_t i = 0; i < out.pixelCount(); ++i) {
        float* p = out.data() + 4 * i;
        if (p[3] <= 1e-6f)
            for (int c = 0; c < 3; ++c) p[c] = s.background[c];
    }
    return out;
}

std::vector<float> alongBasis(const Subspace& s, int j, double steps) {
    if (j < 0 || j >= s.size())
        throw InputError("subspace: there is no basis vector " + std::to_string(j));
    std::vector<float> x(size_t(s.size()), 0.0f);
    x[size_t(j)] = float(steps * std::sqrt(s.eigenvalues[size_t(j)]));
    return reconstruct(s, x);
}

}  // namespace appear
