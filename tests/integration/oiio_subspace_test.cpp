// The OIIO subspace filters in ImageBufAlgo style: a whole image is the instance (RGBA out), an
// instance masked in a larger photograph is pasted back (the photo's channels, the rest
// untouched), the ROI is honoured, and bad input is an error on dst, never an exception.
#include <appear/oiio/subspace_filters.h>

#include <cmath>

#include <gtest/gtest.h>

#include <OpenImageIO/imagebufalgo.h>

#include "ellipse_class.h"

namespace appear::oiio {
namespace {

constexpr int kSize = test::kEllipseClassSize;
const files::SubspaceFile& theClass() {
    return test::ellipseClass();
}

OIIO::ImageBuf toBuf(const Image& img) {
    OIIO::ImageBuf b(
        OIIO::ImageSpec(img.width(), img.height(), img.channels(), OIIO::TypeDesc::FLOAT));
    b.set_pixels(b.roi(), OIIO::TypeDesc::FLOAT, img.data());
    return b;
}

// The class's second member pasted into a 160x100 grey photo at (50, 20), and its mask.
struct Photo {
    OIIO::ImageBuf photo, mask;
    Photo() {
        const Image& inst = theClass().training.canvases[1];
        Image p(160, 100, 3, 0.3f), m(160, 100, 1, 0.0f);
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) {
                const float a = inst.at(x, y, 3);
                for (int k = 0; k < 3; ++k)
                    p.at(50 + x, 20 + y, k) = a * inst.at(x, y, k) + (1 - a) * 0.3f;
                m.at(50 + x, 20 + y, 0) = a;
            }
        photo = toBuf(p), mask = toBuf(m);
    }
};

SubspaceEditRequest redStroke(int w, int h, int x0, int y0) {
    static OIIO::ImageBuf strokes;
    Image s(w, h, 4, 0.0f);
    for (int y = y0; y < y0 + 12; ++y)
        for (int x = x0; x < x0 + 24; ++x) s.at(x, y, 0) = 1, s.at(x, y, 3) = 1;
    strokes = toBuf(s);
    SubspaceEditRequest r;
    r.strokes = &strokes;
    return r;
}

TEST(OiioSubspaceFilters, AWholeImageIsTheInstanceAndComesBackAsRgba) {
    const OIIO::ImageBuf src = toBuf(theClass().training.canvases[2]);
    const OIIO::ImageBuf out = subspaceEdit(src, theClass(), redStroke(kSize, kSize, 20, 26));
    ASSERT_FALSE(out.has_error()) << out.geterror();
    EXPECT_EQ(out.nchannels(), 4);
    EXPECT_EQ(out.spec().width, kSize);
    const auto stats = OIIO::ImageBufAlgo::computePixelStats(out);
    for (int c = 0; c < 4; ++c)
        EXPECT_EQ(stats.nancount[size_t(c)] + stats.infcount[size_t(c)], 0u);
    EXPECT_GT(OIIO::ImageBufAlgo::compare(out, src, 0.02f, 1.0f).maxerror,
              0.02);  // the stroke changed something
}

TEST(OiioSubspaceFilters, AMaskedInstanceIsPastedBackAndTheRestIsUntouched) {
    const Photo p;
    InstancePlacement place;
    place.mask = &p.mask;
    SubspaceEditReport report;
    OIIO::ImageBuf out;
    ASSERT_TRUE(subspaceEdit(out, p.photo, theClass(), redStroke(160, 100, 70, 46), place, &report))
        << out.geterror();
    EXPECT_EQ(out.nchannels(), 3);
    EXPECT_EQ(out.spec().width, 160);
    EXPECT_FALSE(report.edit.alignment.path.empty());
    EXPECT_FALSE(report.instance.empty());  // the box the instance was cut from, inside the photo
    EXPECT_LE(report.instance.x + report.instance.width, 160);
    float a[3], b[3];
    for (auto [x, y] : {std::pair{2, 2}, std::pair{150, 90}, std::pair{140, 10}}) {
        out.getpixel(x, y, a), p.photo.getpixel(x, y, b);
        for (int k = 0; k < 3; ++k) EXPECT_EQ(a[k], b[k]) << x << "," << y;
    }
    // A clone: the original stays, a copy appears 70 pixels to the right.
    place.mode = PasteMode::Clone, place.dx = 70;
    const OIIO::ImageBuf two = subspaceEdit(p.photo, theClass(), SubspaceEditRequest{}, place);
    ASSERT_FALSE(two.has_error()) << two.geterror();
    two.getpixel(82, 52, a), p.photo.getpixel(82, 52, b);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(a[k], b[k]);
    two.getpixel(152, 52, a);
    EXPECT_GT(std::abs(a[0] - 0.3f) + std::abs(a[1] - 0.3f), 0.05f);
}

TEST(OiioSubspaceFilters, TheBaselineEditsTheSameInstanceAndLeavesTheRest) {
    // The common approach on the masked instance: the red stroke reddens it, the rest of the
    // photograph stays as it was, and the result has the photograph's size and channels.
    const Photo p;
    InstancePlacement place;
    place.mask = &p.mask;
    OIIO::ImageBuf out;
    ASSERT_TRUE(baselineEdit(out, p.photo, redStroke(160, 100, 70, 46), place)) << out.geterror();
    EXPECT_EQ(out.nchannels(), 3);
    EXPECT_EQ(out.spec().width, 160);
    float a[3], b[3];
    for (auto [x, y] : {std::pair{2, 2}, std::pair{150, 90}, std::pair{140, 10}}) {
        out.getpixel(x, y, a), p.photo.getpixel(x, y, b);
        for (int k = 0; k < 3; ++k) EXPECT_EQ(a[k], b[k]) << x << "," << y;
    }
    out.getpixel(80, 51, a), p.photo.getpixel(80, 51, b);
    EXPECT_GT(a[0] - a[1], b[0] - b[1] + 0.05f);  // redder under the stroke
}

TEST(OiioSubspaceFilters, TheRoiIsTheRegionWorkedOn) {
    const Photo p;
    InstancePlacement place;
    place.mask = &p.mask;
    const OIIO::ROI roi(40, 124, 10, 94);
    const OIIO::ImageBuf out = subspaceEdit(p.photo, theClass(), SubspaceEditRequest{}, place, roi);
    ASSERT_FALSE(out.has_error()) << out.geterror();
    EXPECT_EQ(out.roi().xbegin, 40);
    EXPECT_EQ(out.spec().width, 84);
    std::vector<OIIO::ImageBuf> ideas;
    std::string error;
    ASSERT_TRUE(subspaceSuggestions(ideas, error, p.photo, theClass(), SuggestionParams{},
                                    TransferParams{}, place))
        << error;
    ASSERT_FALSE(ideas.empty());
    for (const OIIO::ImageBuf& i : ideas) {
        EXPECT_EQ(i.nchannels(), 3);
        EXPECT_EQ(i.spec().width, 160);
    }
}

TEST(OiioSubspaceFilters, BadInputIsAnErrorOnDst) {
    const Photo p;
    InstancePlacement place;
    const OIIO::ImageBuf small(OIIO::ImageSpec(10, 10, 1, OIIO::TypeDesc::FLOAT));
    place.mask = &small;
    OIIO::ImageBuf out;
    EXPECT_FALSE(subspaceEdit(out, p.photo, theClass(), SubspaceEditRequest{}, place));
    EXPECT_NE(out.geterror().find("mask"), std::string::npos);
    const OIIO::ImageBuf black(OIIO::ImageSpec(160, 100, 1, OIIO::TypeDesc::FLOAT));
    place.mask = &black;
    OIIO::ImageBuf out2;
    EXPECT_FALSE(subspaceEdit(out2, p.photo, theClass(), SubspaceEditRequest{}, place));
    EXPECT_NE(out2.geterror().find("marks no pixel"), std::string::npos);
    SubspaceEditRequest noAlpha;
    const OIIO::ImageBuf rgb(OIIO::ImageSpec(160, 100, 3, OIIO::TypeDesc::FLOAT));
    noAlpha.strokes = &rgb;
    OIIO::ImageBuf out3;
    EXPECT_FALSE(subspaceEdit(out3, p.photo, theClass(), noAlpha));
    EXPECT_NE(out3.geterror().find("alpha"), std::string::npos);
    const OIIO::ImageBuf grey(OIIO::ImageSpec(8, 8, 1, OIIO::TypeDesc::FLOAT));
    OIIO::ImageBuf out4;
    EXPECT_FALSE(subspaceEdit(out4, grey, theClass(), SubspaceEditRequest{}));
    EXPECT_FALSE(out4.geterror().empty());
}

}  // namespace
}  // namespace appear::oiio
