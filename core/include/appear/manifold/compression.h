#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <appear/image/image.h>
#include <appear/manifold/chroma_coords.h>
#include <appear/manifold/codebook.h>

namespace appear {

// Colour compression in manifold coordinates (thesis §7.4.2). CIELAB lightness is kept (exactly,
// or quantised with `lightness` bits); the chroma, taken relative to lightness
// (RelativeChroma), is sent as the manifold position t of its nearest point plus a residual in
// the local frame there (ChromaCoordinates: across and along a curve, a and b for a patch), each
// coordinate quantised uniformly to a few bits over the image's own range of it (0 bits drops a
// coordinate: a curve with no residual bits reduces every colour to the class's 1D colour at
// that lightness). The residual is taken against the manifold at the *quantised* t (closed
// loop), so the position's quantisation error is what the residual codes, and nothing the
// decoder cannot see is assumed.
//
// When it beats uniform CIELAB at equal bits: when the chroma fills a thin, curved band along the
// spends its levels on the band's bounding box, the manifold on the band (t along it, at the
// density the manifold learnt; the residual across it, over the band's width).

// The coded coordinates, in this order in ChromaCodes.
enum ChromaCoordinate {
    kCodeLightness = 0,
    kCodeT1,
    kCodeT2,
    kCodeResidual0,
    kCodeResidual1,
    kChromaCoordinates
};

// The coder's settings: each coordinate's bits, and the chroma's sampling. With chromaStep s > 1
// the chroma coordinates are coded once per s x s block of pixels (the block's relative chroma
// averaged with the weights (L + 16)^2, i.e. in CIELAB units), lightness still per pixel; the
// decoder interpolates the blocks' relative chroma bilinearly and scales it by each pixel's own
// L + 16, so chroma edges follow the full-resolution lightness where it has them.
struct ChromaBits {
    int lightness = 0;         // 0: kept as is (float); 1..16: uniform over the image's range
    int t[2] = {6, 0};         // t1 (and t2 for a patch); t1 >= 1
    int residual[2] = {4, 0};  // curve: across, along; patch: a, b
    int chromaStep = 1;        // 1..4
    void validate(int manifoldDim) const;  // throws InputError
    int chromaBits() const { return t[0] + t[1] + residual[0] + residual[1]; }
    int of(int coordinate) const;  // bits of a ChromaCoordinate
    // Bits per pixel of the codes before entropy coding (a kept lightness counts as 32, a float;
    // the chroma's bits are shared by a block's pixels).
    double nominalBitsPerPixel() const {
        return double(chromaBits()) / double(chromaStep * chromaStep) +
               (lightness > 0 ? lightness : 32);
    }
};

// The quantisers' ranges, per coordinate (ChromaCoordinate order).
struct ChromaRanges {
    double lo[kChromaCoordinates] = {}, hi[kChromaCoordinates] = {};
};

// Codes for one image: one code per coordinate per pixel (none for a 0-bit coordinate), and each
// coordinate's range in this image (side information, like the CIELAB baseline's ranges, not
// counted in the bits).
struct ChromaCodes {
    int width = 0, height = 0;
    ChromaBits bits;
    std::vector<float> lightness;  // CIELAB L per pixel when bits.lightness == 0
    // Lightness codes per pixel, the chroma coordinates' per block (chromaWidth x chromaHeight,
    // row by row).
    std::vector<uint16_t> codes[kChromaCoordinates];
    ChromaRanges
        ranges;  // of lightness always; of the chroma coordinates when `codebooks` is empty
    ConditionalCodebooks codebooks;  // a class's trained quantisers (fitChromaCodebooks), or empty
    int bitsOf(int coordinate) const { return bits.of(coordinate); }
    int chromaWidth() const { return (width + bits.chromaStep - 1) / bits.chromaStep; }
    int chromaHeight() const { return (height + bits.chromaStep - 1) / bits.chromaStep; }
    // The grid of the coordinate's codes: pixels for lightness, blocks for the others (whatever
    // its bits), and how many codes that is.
    int gridWidthOf(int coordinate) const {
        return coordinate == kCodeLightness ? width : chromaWidth();
    }
    int gridHeightOf(int coordinate) const {
        return coordinate == kCodeLightness ? height : chromaHeight();
    }
    size_t samplesOf(int coordinate) const {
        return size_t(gridWidthOf(coordinate)) * size_t(gridHeightOf(coordinate));
    }
};

// Encodes a linear RGB image (first three channels). The quantisers' ranges are either the
// image's own (`fixed` null: found over the pixels `rangeMask` selects, one byte per pixel,
// non-zero = in, or empty for all, e.g. the class's opaque pixels; sent as side information) or
// fixed for a whole class (`fixed`, from fitChromaRanges over training images: no side
// information). Pixels outside a range are clamped to it. Non-finite pixels code as black.
ChromaCodes encodeChroma(ConstImageView linear, const ChromaCoordinates& coords,
                         const ChromaBits& bits, std::span<const uint8_t> rangeMask = {},
                         int nthreads = 0, const ChromaRanges* fixed = nullptr);
// Decodes to linear RGB (3 channels); finite for any codes.
Image decodeChroma(const ChromaCodes& codes, const ChromaCoordinates& coords, int nthreads = 0);

// A class coder's ranges: each coordinate's range over the masked pixels of all the images
// (masks may be empty = all pixels), the residuals taken at the positions quantised with
// these bits, as encodeChroma will.
ChromaRanges fitChromaRanges(const std::vector<ConstImageView>& images,
                             const std::vector<std::span<const uint8_t>>& masks,
                             const ChromaCoordinates& coords, const ChromaBits& bits,
                             int nthreads = 0);

// A class coder's trained quantisers (no side information): Lloyd–Max codebooks fitted on the
// masked pixels of training images, at most `maxSamples` of them (evenly strided). t1 has one
// codebook; t2, the across and the along residual (ConditionalCodebooks::given[0..2]) each have
// one per t1 code, so the residual's levels follow the class's spread at that place along the
// manifold. Errors are weighted by (L + 16)^2, i.e. measured in CIELAB units rather than in
// relative chroma. Lightness, if quantised, keeps the image's own range.
ConditionalCodebooks fitChromaCodebooks(const std::vector<ConstImageView>& images,
                                        const std::vector<std::span<const uint8_t>>& masks,
                                        const ChromaCoordinates& coords, const ChromaBits& bits,
                                        int nthreads = 0,
                                        double uniformShare = CodebookPrior::kDefaultUniformShare,
                                        size_t maxSamples = 400000);
// Throws InputError unless the codebooks have the shape fitChromaCodebooks gives for these bits
// (what the encoder, the decoder and a file writer all need).
void checkChromaCodebooks(const ConditionalCodebooks& codebooks, const ChromaBits& bits);
// Encodes with trained codebooks (which must have been fitted with these bits; throws InputError
// otherwise). The codes carry the codebooks, so decodeChroma needs nothing else.
ChromaCodes encodeChromaTrained(ConstImageView linear, const ChromaCoordinates& coords,
                                const ChromaBits& bits, const ConditionalCodebooks& codebooks,
                                int nthreads = 0);

// Baselines at the same budget. CIELAB: lightness as in ChromaBits, a and b quantised uniformly
// over a range: the image's own (`fixed` null; over rangeMask's pixels), or a fixed one such as
// labEncodingRanges() (the ICC 8-bit CIELAB encoding's [-128, 127], what "uniform CIELAB
// quantisation" means without side information) or a class's. sRGB: encoded R, G, B quantised
// uniformly over [0, 1] with `bitsPerChannel` each (1..16).
struct LabRanges {
    double lo[3] = {0, -128, -128}, hi[3] = {100, 127, 127};
};
inline LabRanges labEncodingRanges() {
    return {};
}
LabRanges fitLabRanges(const std::vector<ConstImageView>& images,
                       const std::vector<std::span<const uint8_t>>& masks, int nthreads = 0);
Image quantizeLabChroma(ConstImageView linear, int lightnessBits, int bitsA, int bitsB,
                        std::span<const uint8_t> rangeMask = {}, int nthreads = 0,
                        const LabRanges* fixed = nullptr);
// The same trained quantisers for CIELAB, the ablation that tells the coordinates' share of a
// gain from the trained quantisers' share: a Lloyd–Max codebook for a, and one for b per a code.
// Lightness is kept.
ConditionalCodebooks fitLabCodebooks(const std::vector<ConstImageView>& images,
                                     const std::vector<std::span<const uint8_t>>& masks, int bitsA,
                                     int bitsB, int nthreads = 0,
                                     double uniformShare = CodebookPrior::kDefaultUniformShare,
                                     size_t maxSamples = 400000);
Image quantizeLabTrained(ConstImageView linear, const ConditionalCodebooks& codebooks,
                         int nthreads = 0);
Image quantizeSrgb(ConstImageView linear, int bitsPerChannel, int nthreads = 0);

}  // namespace appear
