#pragma once

// Acquisition of a class's colours from a collection (thesis §7.2.1), the pipeline behind
// `appear manifold histogram | build | family` and the OIIO acquisition call: per input the
// mask (alpha, background removal or none; only the upper half for an environment map's sky),
// the exposure of HDR images, and k seeded samples into a histogram. Inputs are read and sampled
// a few at a time in parallel and added in input order, so the histogram does not depend on the
// thread count, and memory stays at a few lattices whatever the collection's size.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <appear/color/types.h>
#include <appear/image/image.h>
#include <appear/manifold/acquire.h>
#include <appear/manifold/histogram.h>
#include <appear/util/progress.h>

namespace appear {

// Which pixels of an image count. Auto: its alpha if it has one, else background removal.
// Coverage is not a user's choice: a model's textures are always masked by the texels its
// surface shows (AcquisitionInput::alphaIsCoverage).
enum class MaskChoice { Auto, Alpha, Background, None, Coverage };
MaskChoice parseMaskChoice(const std::string& text);  // auto | alpha | background | none
const char* toString(MaskChoice m);

struct AcquisitionParams {
    SourceSpace space = SourceSpace::Lab;
    int bins = 16;
    int64_t samples = 4000000;  // k over the whole collection (the thesis: millions)
    uint64_t seed = 1;
    MaskChoice mask = MaskChoice::Auto;
    BackgroundParams background;
    bool topHalfOnly = false;  // the sky of an equirectangular environment map
    bool autoExposure = true;  // float (HDR) images scaled so their 99th percentile is 1
    // A bad input (unreadable, NaN pixels...) is recorded and contributes nothing, as a batch
    // goes on past a bad image; false: the first one stops the run. Not part of the settings:
    // the others' samples are the same either way.
    bool skipBadInputs = false;

    void validate() const;
    // The settings as stored with a histogram, so shards made alike can be told apart.
    std::string toString(size_t collectionSize) const;
};

// One input as its reader delivers it: an image, or a list of colours (a CSV file, rendered
// reflectances), which counts as one input of the collection like an image.
struct AcquisitionInput {
    Image image;  // linear RGB(A); empty for a colour list
    bool hasAlpha = false;
    bool floatStorage = false;  // half/float files: HDR, exposed when autoExposure
    std::vector<Rgb> colours;   // linear Rec.709, for a colour list
    std::vector<double> weights;
    // A 3D model's textures (core/scene's reflectanceAtlas): the alpha is the texels the surface
    // shows, the mask whatever AcquisitionParams::mask says (a texture has no background to
    // remove, and its unmapped texels are not the model's reflectance); no exposure, no region.
    bool alphaIsCoverage = false;
    std::string kind = "image";  // "image", "colour list", "spectra", "model": for reports
    std::string name;            // e.g. its path: messages about it start with it
};

// What one input contributed.
struct InputAcquired {
    std::string kind;
    MaskChoice mask = MaskChoice::None;  // the mask used (images)
    ImageSamples samples;
    double exposureScale = 1.0;
    std::string error;  // skipBadInputs: why the input contributed nothing ("" = it did)
};

// A background mask that keeps less than this share of an image has likely lost the object with
// the background (opencv's orange.jpg: 7% kept, the orange gone): the colours learnt would be
// the table's edges. Said per image, not refused: a small object on a large plain background
// is legitimate.
inline constexpr double kMinBackgroundKeptShare = 0.10;

// "" or, for an image whose background mask kept less than kMinBackgroundKeptShare of it, why
// its colours are suspect and what to try.
std::string maskWarning(const InputAcquired& input);

struct Acquisition {
    Histogram3 histogram;
    std::vector<InputAcquired> inputs;  // in the order of the indices given
};

// Reads input `index` of the collection; throws InputError naming it when it cannot.
using InputReader = std::function<AcquisitionInput(size_t index)>;
// Sees each image's mask (1 = kept, row-major) as it is used, e.g. to save it; called from
// worker threads, one input at a time each.
using MaskObserver =
    std::function<void(size_t index, const std::vector<uint8_t>& mask, int width, int height)>;

// Samples the inputs `indices` of a collection of `collectionSize` (all of them, or one shard):
// each gets samples / collectionSize samples seeded by (seed, index), so shards merged give the
// whole run's histogram. The first failing input (in order) stops the run with its InputError,
// unless params.skipBadInputs (then each is recorded in its InputAcquired::error).
Acquisition acquireCollection(size_t collectionSize, const std::vector<size_t>& indices,
                              const InputReader& read, const AcquisitionParams& params,
                              int nthreads = 0, const ProgressCallback& progress = {},
                              const MaskObserver& onMask = {});

}  // namespace appear
