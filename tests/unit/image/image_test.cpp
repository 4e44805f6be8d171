#include <appear/image/image.h>

#include <cmath>

#include <gtest/gtest.h>

#include <appear/util/error.h>

namespace appear {
namespace {

TEST(Image, LayoutIsInterleavedAndViewsShareMemory) {
    Image img(4, 3, 4, 0.5f);
    EXPECT_EQ(img.values().size(), 48u);
    img.at(2, 1, 3) = 7.0f;
    EXPECT_EQ(img.data()[(1 * 4 + 2) * 4 + 3], 7.0f);
    ImageView v = img.view();
    EXPECT_EQ(v.at(2, 1, 3), 7.0f);
    v.at(0, 0, 0) = 3.0f;
    EXPECT_EQ(img.at(0, 0, 0), 3.0f);
}

TEST(Image, RegionViewsAddressTheParent) {
    Image img(10, 10, 1);
    for (int y = 0; y < 10; ++y)
        for (int x = 0; x < 10; ++x) img.at(x, y, 0) = float(10 * y + x);
    const ConstImageView r = img.constView().region(3, 4, 2, 2);
    EXPECT_EQ(r.at(0, 0, 0), 43.0f);
    EXPECT_EQ(r.at(1, 1, 0), 54.0f);
    const Image copy = Image::copyOf(r);
    EXPECT_EQ(copy.width(), 2);
    EXPECT_EQ(copy.at(1, 0, 0), 44.0f);
}

TEST(Image, BadShapesAreInputErrors) {
    EXPECT_THROW(Image(-1, 2, 3), InputError);
    EXPECT_THROW(Image(2, 2, 0), InputError);
    EXPECT_NO_THROW(Image(0, 0, 3));
    Image a(2, 2, 3), b(3, 2, 3), empty;
    EXPECT_THROW(requireSameSize(a, b, "test"), InputError);
    EXPECT_THROW(requireChannels(empty, 1, "test"), InputError);
}

TEST(Image, CountsNonFiniteValues) {
    Image img(3, 3, 3, 0.0f);
    img.at(1, 1, 2) = NAN;
    img.at(2, 0, 0) = INFINITY;
    EXPECT_EQ(countNonFinite(img), 2);
}

TEST(Image, AnUninitialisedImageHasItsShapeAndTheConstructorsChecks) {
    // For decoders that write every value: the shape is as asked, writes land where a filled
    // image's would, and the shape checks are the constructor's.
    Image img = Image::uninitialised(3, 2, 4);
    EXPECT_EQ(img.pixelCount(), 6);
    EXPECT_EQ(img.channels(), 4);
    ASSERT_EQ(img.values().size(), 24u);
    for (float& v : img.values()) v = 0.25f;
    img.at(2, 1, 3) = 1.0f;
    EXPECT_EQ(img.values()[23], 1.0f);
    EXPECT_THROW(Image::uninitialised(-1, 2, 3), InputError);
    EXPECT_THROW(Image::uninitialised(2, 2, 0), InputError);
    EXPECT_TRUE(Image::uninitialised(0, 0, 3).empty());
}

}  // namespace
}  // namespace appear
