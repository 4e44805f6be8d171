#include <appear/image/compose.h>

#include <gtest/gtest.h>

#include <appear/util/error.h>

namespace appear {
namespace {

TEST(Compose, FillRectIsClippedToTheImage) {
    Image img(4, 3, 2);
    const float v[2] = {0.25f, 0.75f};
    fillRect(img, 2, 1, 5, 5, v);  // runs past the right and bottom edges
    int filled = 0;
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 4; ++x) {
            const bool in = x >= 2 && y >= 1;
            EXPECT_FLOAT_EQ(img.at(x, y, 1), in ? 0.75f : 0.0f) << x << "," << y;
            filled += in;
        }
    EXPECT_EQ(filled, 4);
    fillRect(img, -10, -10, 3, 3, v);  // wholly outside: nothing
    EXPECT_FLOAT_EQ(img.at(0, 0, 0), 0.0f);
}

TEST(Compose, PasteRgbaTakesAlphaOrOpaqueAndGreyThrice) {
    Image dst(3, 3, 4);
    Image rgb(2, 2, 3, 0.5f), grey(1, 1, 1, 0.2f), rgba(1, 1, 4, 0.9f);
    pasteRgba(dst, rgb, 2, 2);  // only its top-left pixel lands inside
    EXPECT_FLOAT_EQ(dst.at(2, 2, 0), 0.5f);
    EXPECT_FLOAT_EQ(dst.at(2, 2, 3), 1.0f);
    EXPECT_FLOAT_EQ(dst.at(1, 1, 3), 0.0f);
    pasteRgba(dst, grey, 0, 0);
    EXPECT_FLOAT_EQ(dst.at(0, 0, 2), 0.2f);
    pasteRgba(dst, rgba, 1, 0);
    EXPECT_FLOAT_EQ(dst.at(1, 0, 3), 0.9f);
    Image three(2, 2, 3);
    EXPECT_THROW(pasteRgba(three, rgb, 0, 0), InputError);
}

TEST(Compose, FlattenOverCompositesStraightAlphaOnTheBackground) {
    Image rgba(2, 1, 4, 0.0f);
    rgba.at(0, 0, 0) = 1, rgba.at(0, 0, 3) = 1;      // opaque red
    rgba.at(1, 0, 0) = 1, rgba.at(1, 0, 3) = 0.25f;  // a quarter red over the background
    const float grey[3] = {0.5f, 0.5f, 0.5f};
    const Image out = flattenOver(rgba, grey, 0.35f);
    EXPECT_EQ(out.at(0, 0, 0), 1.0f);
    EXPECT_EQ(out.at(0, 0, 1), 0.0f);
    EXPECT_FLOAT_EQ(out.at(1, 0, 0), 0.25f + 0.5f * 0.75f);
    EXPECT_FLOAT_EQ(out.at(1, 0, 2), 0.5f * 0.75f);
    EXPECT_EQ(out.at(1, 0, 3), 0.35f);
    EXPECT_THROW(flattenOver(Image(1, 1, 3), grey), InputError);
}

}  // namespace
}  // namespace appear
