// Writes what each OIIO image filter makes of fixed synthetic inputs (a warm class on a grey
// card, a textured ellipse class), one EXR per filter, for golden_test.sh to compare with the
// committed golden images in tests/golden/ at the OpenImageIO test suite's thresholds.
// Usage: appear_golden_filters OUTDIR

#include <cstdio>
#include <string>

#include <OpenImageIO/imagebufalgo.h>

#include <appear/oiio/manifold_filters.h>
#include <appear/oiio/subspace_filters.h>
#include <appear/oiio/white_balance.h>

#include "ellipse_class.h"
#include "warm_ramp.h"

using namespace appear;

namespace {

// A warm class object (alpha 1) on a grey card (alpha 0.25: not the class), 64 x 48, shaded.
OIIO::ImageBuf warmPhoto() {
    OIIO::ImageBuf img(OIIO::ImageSpec(64, 48, 4, OIIO::TypeDesc::FLOAT));
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 64; ++x) {
            const bool object = (x - 32) * (x - 32) / 576.0 + (y - 24) * (y - 24) / 324.0 < 1;
            const Rgb c =
                object ? test::warmRampColour(x / 64.0, 0.45 + 0.01 * y) : Rgb{0.3, 0.3, 0.3};
            const float px[4] = {float(c.r), float(c.g), float(c.b), object ? 1.0f : 0.25f};
            img.setpixel(x, y, px);
        }
    return img;
}

bool write(const OIIO::ImageBuf& img, const std::string& dir, const char* name) {
    if (img.has_error() || !img.write(dir + "/" + name, OIIO::TypeDesc::FLOAT)) {
        std::fprintf(stderr, "golden: %s: %s\n", name, img.geterror().c_str());
        return false;
    }
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: appear_golden_filters OUTDIR\n");
        return 2;
    }
    const std::string dir = argv[1];
    const Manifold manifold = test::warmRampManifold();
    const ChromaCoordinates coords(manifold);
    const OIIO::ImageBuf photo = warmPhoto();
    bool ok = true;

    // White balance: the photo under a known magenta cast (across the warm class, which takes it
    // off its manifold), balanced on the class (alpha as its mask).
    const OIIO::ImageBuf cast = OIIO::ImageBufAlgo::mul(photo, {1.15f, 0.85f, 1.15f, 1.0f});
    const OnManifoldClass cls(manifold, OnManifoldParams{}, 2);
    const OIIO::ImageBuf alpha = OIIO::ImageBufAlgo::channels(photo, 1, {3});
    WhiteBalanceResult wb;
    ok &= write(oiio::whiteBalance(cast, {{&cls, &alpha}}, WhiteBalanceParams{}, &wb, {}, 2), dir,
                "white_balance.exr");
    std::printf("white balance: %s, illuminant %.3f %.3f %.3f (cast 1.15 0.85 1.15)\n",
                wb.method.c_str(), wb.illuminant.r, wb.illuminant.g, wb.illuminant.b);

    ChromaBits bits;
    bits.t[0] = 4, bits.residual[0] = 2;
    ok &= write(oiio::chromaRoundTrip(photo, coords, bits, {}, 2), dir, "chroma_round_trip.exr");
    ok &= write(oiio::recolourRegion(photo, coords, 0.85, &alpha, {}, 2), dir, "recolour.exr");
    ok &= write(oiio::stylize(photo, coords, 3, nullptr, 2, {}, 2), dir, "stylize.exr");

    // Subspace: the ellipse class's third member edited by the subspace's first suggestion.
    const files::SubspaceFile& ellipses = test::ellipseClass();
    const Image& member = ellipses.training.canvases[2];
    OIIO::ImageBuf src(
        OIIO::ImageSpec(member.width(), member.height(), member.channels(), OIIO::TypeDesc::FLOAT));
    src.set_pixels(src.roi(), OIIO::TypeDesc::FLOAT, member.data());
    std::vector<OIIO::ImageBuf> ideas;
    std::string error;
    if (!oiio::subspaceSuggestions(ideas, error, src, ellipses, SuggestionParams{},
                                   TransferParams{}, {}, nullptr, {}, 2) ||
        ideas.empty()) {
        std::fprintf(stderr, "golden: subspace suggestions: %s\n", error.c_str());
        return 1;
    }
    ok &= write(ideas[0], dir, "subspace_suggestion.exr");
    return ok ? 0 : 1;
}
