// White balance an image with appear's OpenImageIO filter (on-manifold, one class over the whole
// image), then apply a manifold look through appear's OpenColorIO-style ManifoldTransform, all
// on OIIO ImageBufs. Usage: balance_and_look CLASS.cmf IN BALANCED_OUT LOOK_OUT STRENGTH
#include <cstdio>
#include <cstdlib>
#include <exception>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <appear/files/cmf_format.h>
#include <appear/ocio/ManifoldTransform.h>
#include <appear/oiio/white_balance.h>

namespace {

int fail(const char* what, const std::string& why) {
    std::fprintf(stderr, "balance_and_look: %s: %s\n", what, why.c_str());
    return 1;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 6) {
        std::fprintf(stderr,
                     "usage: balance_and_look CLASS.cmf IN BALANCED_OUT LOOK_OUT STRENGTH\n");
        return 2;
    }
    try {
        const appear::Manifold manifold = appear::files::readCmf(argv[1]);
        OIIO::ImageBuf src(argv[2]);
        if (!src.read(0, 0, true, OIIO::TypeDesc::FLOAT)) return fail(argv[2], src.geterror());

        // The filter, as ImageBufAlgo's are called: dst, src, parameters.
        const appear::OnManifoldClass lemon(manifold);
        const appear::oiio::ManifoldClasses classes{{&lemon, nullptr}};
        appear::WhiteBalanceResult result;
        OIIO::ImageBuf balanced;
        if (!appear::oiio::whiteBalance(balanced, src, classes, appear::WhiteBalanceParams{},
                                        &result))
            return fail("whiteBalance", balanced.geterror());
        std::printf("illuminant %.6f %.6f %.6f by %s\n", result.illuminant.r, result.illuminant.g,
                    result.illuminant.b, result.method.c_str());
        if (!balanced.write(argv[3], OIIO::TypeDesc::FLOAT))
            return fail(argv[3], balanced.geterror());

        // The transform, as an OCIO user runs a processor over packed float pixels.
        auto look = appear::ocio::ManifoldTransform::Create();
        look->setManifold(manifold);
        look->setStrength(std::atof(argv[5]));
        // `appear ocio apply`'s default: only colours within 10 CIEDE2000 of the class move (the
        // class's own default, 0, moves every colour).
        look->setRadius(10.0);
        const auto processor = look->getProcessor();
        OIIO::ImageBuf graded = balanced.copy(OIIO::TypeDesc::FLOAT);
        const OIIO::ImageSpec& spec = graded.spec();
        OCIO_NAMESPACE::PackedImageDesc desc(graded.localpixels(), spec.width, spec.height,
                                             spec.nchannels);
        processor->apply(desc);
        if (!graded.write(argv[4], OIIO::TypeDesc::FLOAT)) return fail(argv[4], graded.geterror());
    } catch (const std::exception& e) {
        return fail(argv[1], e.what());
    }
    return 0;
}
