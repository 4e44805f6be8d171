#include <appear/subspace/collection_alignment.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include <appear/color/convert_image.h>
#include <appear/image/metrics.h>
#include <appear/image/resize.h>
#include <appear/util/error.h>

namespace appear {

void CollectionParams::validate() const {
    pair.validate();
    if (distanceSize < 8 || distanceSize > 1024)
        throw InputError("collection alignment: distance size must be in [8, 1024]");
    if (!(std::isfinite(poolingFraction) && poolingFraction >= 0 && poolingFraction <= 0.25))
        throw InputError("collection alignment: pooling fraction must be in [0, 0.25]");
    if (!(std::isfinite(epsilon) && epsilon >= 0))
        throw InputError("collection alignment: epsilon must be finite and >= 0");
    if (!(std::isfinite(minSsim) && minSsim >= -1 && minSsim <= 1))
        throw InputError("collection alignment: min SSIM must be in [-1, 1]");
}

std::string CollectionParams::toString() const {
    std::ostringstream s;
    s << pair.toString() << " distance_size=" << distanceSize << " s=" << poolingFraction
      << " epsilon=" << epsilon << " min_ssim=" << minSsim << " indirect=" << indirect;
    return s.str();
}

CollectionParams CollectionParams::fromString(const std::string& text) {
    CollectionParams p;
    PairwiseParams& q = p.pair;
    std::istringstream in(text);
    std::string token;
    while (in >> token) {
        const size_t eq = token.find('=');
        const std::string key = token.substr(0, eq);
        std::istringstream value(eq == std::string::npos ? std::string() : token.substr(eq + 1));
        double v = 0;
        if (!(value >> v) || !value.eof())
            throw InputError("alignment settings: '" + token + "' is not key=number");
        auto flag = [&](bool& b) { b = v != 0; };
        auto integer = [&](int& i) {
            if (v != std::floor(v) || std::abs(v) > 1e6)
                throw InputError("alignment settings: '" + token + "' needs a whole number");
            i = int(v);
        };
        if (key == "r")
            q.searchRadius = v;
        else if (key == "l")
            integer(q.patchRadius);
        else if (key == "sigma_s")
            q.patchSigma = v;
        else if (key == "w_mag")
            q.magnitudeWeight = v;
        else if (key == "gamma")
            q.agreementGamma = v;
        else if (key == "threshold")
            q.confidenceThreshold = v;
        else if (key == "curvature")
            flag(q.useCurvature);
        else if (key == "agreement")
            flag(q.useAgreement);
        else if (key == "sigma_d")
            q.blurSigmaD = v;
        else if (key == "sigma_c")
            q.blurSigmaC = v;
        else if (key == "blur_levels")
            integer(q.blurLevels);
        else if (key == "rigid")
            integer(q.rigidSize);
        else if (key == "levels")
            integer(q.levels);
        else if (key == "refine")
            integer(q.refineRadius);
        else if (key == "distance_size")
            integer(p.distanceSize);
        else if (key == "s")
            p.poolingFraction = v;
        else if (key == "epsilon")
            p.epsilon = v;
        else if (key == "min_ssim")
            p.minSsim = v;
        else if (key == "indirect")
            flag(p.indirect);
        else
            throw InputError("alignment settings: unknown key '" + key + "'");
    }
    p.validate();
    return p;
}

namespace {

// SSIM of two canvases composited over their background (the Lab images' colours), sRGB-encoded.
double canvasSsim(const Image& labA, const Image& labB, int nthreads) {
    Image a(labA.width(), labA.height(), 3), b(labB.width(), labB.height(), 3);
    labToLinearRgbImage(labA.view(), a.view(), nthreads),
        labToLinearRgbImage(labB.view(), b.view(), nthreads);
    srgbEncodeImage(a.view(), a.view(), nthreads), srgbEncodeImage(b.view(), b.view(), nthreads);
    for (Image* im : {&a, &b})
        for (float& v : im->values()) v = std::isfinite(v) ? std::clamp(v, 0.0f, 1.0f) : 0.0f;
    return ssim(a.view(), b.view(), 1.0, nthreads);
}

}  // namespace

Image distanceImage(const Image& lab, const CollectionParams& params, int nthreads) {
    const int w = lab.width(), h = lab.height(), ds = params.distanceSize,
              longer = std::max({w, h, 1});
    const int dw = std::max(1, int(std::lround(double(w) * ds / longer))),
              dh = std::max(1, int(std::lround(double(h) * ds / longer)));
    return resize(lab.view(), dw, dh, nthreads);
}

int poolingPixels(const CollectionParams& params) {
    return std::max(1, int(std::lround(params.poolingFraction * params.distanceSize)));
}

CollectionAlignment alignCollection(const std::vector<Image>& labs, const CollectionParams& params,
                                    int nthreads, const ProgressCallback& progress) {
    params.validate();
    const size_t n = labs.size();
    if (n == 0) throw InputError("collection alignment: no images");
    for (size_t i = 0; i < n; ++i)
        if (labs[i].width() != labs[0].width() || labs[i].height() != labs[0].height() ||
            labs[i].channels() < 3)
            throw InputError("collection alignment: image " + std::to_string(i) +
                             " differs in size from image 0 (put all on one canvas)");
    const int w = labs[0].width(), h = labs[0].height();
    // Distances at a small size.
    const int s = poolingPixels(params);
    std::vector<Image> small;
    for (const Image& l : labs) small.push_back(distanceImage(l, params, nthreads));
    std::vector<std::vector<double>> dist(n, std::vector<double>(n, 0.0));
    const int64_t pairs = int64_t(n) * int64_t(n - 1) / 2;
    int64_t done = 0;
    for (size_t i = 0; i < n; ++i)
        for (size_t j = i + 1; j < n; ++j) {
            dist[i][j] = dist[j][i] =
                minPooledDistance(small[i].view(), small[j].view(), s, nthreads);
            if (progress && (++done % 64 == 0 || done == pairs))
                progress(0.2 * double(done) / double(pairs), "image distances");
        }
    CollectionAlignment out;
    out.graph = buildAlignmentGraph(dist, params.epsilon);
    const int ref = out.graph.reference;
    out.backward.assign(n, Flow(w, h)), out.forward.assign(n, Flow(w, h));
    // Edges in an order where each image's parent is done first: by hops to the reference.
    std::vector<int> order(n);
    std::vector<int> hops(n);
    for (size_t i = 0; i < n; ++i)
        order[i] = int(i), hops[i] = int(out.graph.pathToReference(int(i)).size());
    std::stable_sort(order.begin(), order.end(),
                     [&](int x, int y) { return hops[size_t(x)] < hops[size_t(y)]; });
    int finished = 0;
    for (int i : order) {
        if (i == ref) continue;
        const int parent = params.indirect ? out.graph.parent[size_t(i)] : ref;
        // a = the image, b = its parent: ba on the parent's grid into the image, ab the reverse.
        const PairAlignment al =
            alignPair(labs[size_t(i)].view(), labs[size_t(parent)].view(), params.pair, nthreads);
        ++out.edgesAligned;
        if (parent == ref) {
            out.backward[size_t(i)] = al.ba, out.forward[size_t(i)] = al.ab;
        } else {
            out.backward[size_t(i)] = composeFlows(out.backward[size_t(parent)], al.ba, nthreads);
            out.forward[size_t(i)] = composeFlows(al.ab, out.forward[size_t(parent)], nthreads);
        }
        if (progress)
            progress(0.2 + 0.75 * double(++finished) / double(std::max<size_t>(n - 1, 1)),
                     "pairwise alignment");
    }
    out.ssim.assign(n, 1.0), out.kept.assign(n, true);
    for (size_t i = 0; i < n; ++i) {
        if (int(i) == ref) continue;
        out.ssim[i] = canvasSsim(labs[size_t(ref)],
                                 warpByFlow(labs[i].view(), out.backward[i], nthreads), nthreads);
        out.kept[i] = out.ssim[i] >= params.minSsim;
    }
    if (progress) progress(1.0, "alignment quality");
    return out;
}

}  // namespace appear
