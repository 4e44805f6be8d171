#include <appear/manifold/acquisition.h>

#include <cmath>
#include <sstream>

#include <algorithm>

#include <appear/image/mask.h>
#include <appear/manifold/family.h>
#include <appear/util/check.h>
#include <appear/util/error.h>
#include <appear/util/parallel.h>

namespace appear {

MaskChoice parseMaskChoice(const std::string& text) {
    if (text == "auto") return MaskChoice::Auto;
    if (text == "alpha") return MaskChoice::Alpha;
    if (text == "background") return MaskChoice::Background;
    if (text == "none") return MaskChoice::None;
    throw InputError("mask '" + text + "': expected auto, alpha, background or none");
}

const char* toString(MaskChoice m) {
    switch (m) {
        case MaskChoice::Auto:
            return "auto";
        case MaskChoice::Alpha:
            return "alpha";
        case MaskChoice::Background:
            return "background";
        case MaskChoice::None:
            return "none";
        case MaskChoice::Coverage:
            return "coverage";
    }
    return "?";
}

void AcquisitionParams::validate() const {
    if (bins < 8 || bins > 64)
        throw InputError("acquisition: bins must be 8..64, got " + std::to_string(bins));
    if (samples < 1)
        throw InputError("acquisition: samples must be positive, got " + std::to_string(samples));
    background.validate();
}

std::string AcquisitionParams::toString(size_t collectionSize) const {
    return std::string("space=") + appear::toString(space) + " bins=" + std::to_string(bins) +
           " samples=" + std::to_string(samples) + " images=" + std::to_string(collectionSize) +
           " seed=" + std::to_string(seed) + " mask=" + appear::toString(mask) +
           " region=" + (topHalfOnly ? "top" : "all") +
           " exposure=" + (autoExposure ? "auto" : "none") + " " + background.toString();
}

namespace {

// Samples one input into its own histogram.
InputAcquired sampleInput(Histogram3& h, AcquisitionInput& in, const AcquisitionParams& p,
                          int64_t share, size_t index, const MaskObserver& onMask) {
    InputAcquired out;
    out.kind = in.kind;
    if (in.image.pixelCount() == 0) {
        out.samples = addColourSamples(h, in.colours, in.weights, share);
        return out;
    }
    if (in.alphaIsCoverage) {
        const std::vector<uint8_t> covered = alphaMask(in.image);
        out.mask = MaskChoice::Coverage;
        out.samples = addImageSamples(h, in.image, covered, share, p.seed, index);
        if (onMask) onMask(index, covered, in.image.width(), in.image.height());
        return out;
    }
    if (p.autoExposure && in.floatStorage) out.exposureScale = exposeToPercentile(in.image, 0.99);
    out.mask = p.mask == MaskChoice::Auto
                   ? (in.hasAlpha ? MaskChoice::Alpha : MaskChoice::Background)
                   : p.mask;
    if (out.mask == MaskChoice::Alpha && !in.hasAlpha)
        throw InputError("mask alpha, but the image has no alpha");
    std::vector<uint8_t> mask;
    if (out.mask == MaskChoice::Alpha) mask = alphaMask(in.image);
    // One thread per image: images are already sampled in parallel.
    if (out.mask == MaskChoice::Background) mask = removeBackground(in.image, p.background, 1);
    const int w = in.image.width(), hgt = in.image.height();
    if (p.topHalfOnly) mask = intersectMasks(mask, topRowsMask(w, hgt, 0.5));
    out.samples = addImageSamples(h, in.image, mask, share, p.seed, index);
    if (onMask && !mask.empty()) onMask(index, mask, w, hgt);
    return out;
}

}  // namespace

Acquisition acquireCollection(size_t collectionSize, const std::vector<size_t>& indices,
                              const InputReader& read, const AcquisitionParams& p, int nthreads,
                              const ProgressCallback& progress, const MaskObserver& onMask) {
    p.validate();
    if (collectionSize == 0) throw InputError("acquisition: no inputs");
    for (size_t i : indices) APPEAR_CHECK_LT(i, collectionSize);
    // k over the collection: every input, in every shard, gets the same share.
    const int64_t share = std::max<int64_t>(1, p.samples / int64_t(collectionSize));
    Acquisition result{Histogram3(p.space, p.bins), {}};
    const size_t chunk = size_t(2 * resolveThreadCount(nthreads));
    std::vector<Histogram3> parts(chunk, Histogram3(p.space, p.bins));
    std::vector<InputAcquired> acquired(chunk);
    std::vector<std::string> errors(chunk);
    ProgressCounter counter(progress, "sampling images", int64_t(indices.size()));
    for (size_t first = 0; first < indices.size(); first += chunk) {
        const size_t count = std::min(chunk, indices.size() - first);
        for (size_t j = 0; j < count; ++j)
            parts[j] = Histogram3(p.space, p.bins), errors[j].clear();
        parallelFor(
            0, int64_t(count),
            [&](int64_t jj) {
                const size_t j = size_t(jj), index = indices[first + j];
                try {
                    AcquisitionInput in = read(index);
                    try {
                        acquired[j] = sampleInput(parts[j], in, p, share, index, onMask);
                    } catch (const InputError& e) {
                        throw InputError(in.name.empty() ? e.what() : in.name + ": " + e.what());
                    }
                } catch (const InputError& e) {
                    errors[j] = e.what();
                }
                counter.add();
            },
            nthreads, 1);
        for (size_t j = 0; j < count; ++j) {
            if (!errors[j].empty()) {
                if (!p.skipBadInputs) throw InputError(errors[j]);
                InputAcquired bad;
                bad.error = errors[j];
                result.inputs.push_back(bad);
                continue;
            }
            result.histogram.merge(parts[j]);
            result.inputs.push_back(acquired[j]);
        }
    }
    counter.finish();
    return result;
}

std::string maskWarning(const InputAcquired& in) {
    if (!in.error.empty() || in.kind != "image" || in.mask != MaskChoice::Background ||
        in.samples.pixels <= 0)
        return "";
    const double kept = double(in.samples.kept) / double(in.samples.pixels);
    if (kept >= kMinBackgroundKeptShare) return "";
    std::ostringstream s;
    s << "the background mask kept " << std::lround(100 * kept) << "% of the image (under "
      << std::lround(100 * kMinBackgroundKeptShare)
      << "%): the object may have gone with the background; look at --masks-out, or use "
         "--mask none for an image that is mostly object";
    return s.str();
}

}  // namespace appear
