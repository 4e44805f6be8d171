#include <appear/image/mask.h>

#include <cmath>

#include <limits>

#include <gtest/gtest.h>

#include <appear/util/error.h>

namespace appear {
namespace {

TEST(Mask, FromAChannelWithItsThresholdAndNaNLeftOut) {
    Image img(3, 2, 2);
    const float alpha[6] = {0.0f, 0.49f, 0.5f, 1.0f, NAN, 0.75f};
    for (int i = 0; i < 6; ++i) img.values()[size_t(2 * i + 1)] = alpha[i];
    EXPECT_EQ(maskFromChannel(img, 1), (Mask{0, 0, 1, 1, 0, 1}));
    EXPECT_EQ(maskFromChannel(img, 1, 0.8f), (Mask{0, 0, 0, 1, 0, 0}));
    const std::vector<float> values = channelValues(img, 1);
    EXPECT_FLOAT_EQ(values[3], 1.0f);
    EXPECT_TRUE(std::isnan(values[4]));
    EXPECT_THROW(maskFromChannel(img, 2), InputError);
    EXPECT_THROW(channelValues(img, -1), InputError);
}

TEST(Mask, IntersectionAndTheEmptyMaskThatSelectsAll) {
    const Mask a{1, 1, 0, 0}, b{1, 0, 1, 0};
    EXPECT_EQ(intersectMasks(a, b), (Mask{1, 0, 0, 0}));
    EXPECT_EQ(intersectMasks({}, b), b);
    EXPECT_EQ(intersectMasks(a, {}), a);
    EXPECT_THROW(intersectMasks(a, Mask{1, 0}), InputError);
    const Image m = maskImage(a, 2, 2);
    EXPECT_EQ(m.values(), (Image::Values{1, 1, 0, 0}));
    EXPECT_EQ(maskImage({}, 2, 1).values(), (Image::Values{1, 1}));
    EXPECT_THROW(maskImage(a, 3, 3), InvariantError);
}

TEST(Mask, ChannelBytesRoundClampAndComeBackAsAlpha) {
    Image img(4, 1, 4, 0.0f);
    const float alpha[4] = {-0.5f, 0.5f, 2.0f, std::numeric_limits<float>::quiet_NaN()};
    for (int x = 0; x < 4; ++x) img.at(x, 0, 3) = alpha[x], img.at(x, 0, 0) = float(x);
    const std::vector<uint8_t> bytes = channelBytes(img, 3);
    EXPECT_EQ(bytes, (std::vector<uint8_t>{0, 128, 255, 0}));
    const Image back = withAlphaBytes(img, bytes);
    ASSERT_EQ(back.channels(), 4);
    EXPECT_EQ(back.at(1, 0, 3), 128.0f / 255.0f);
    EXPECT_EQ(back.at(3, 0, 0), 3.0f);
    EXPECT_THROW(channelBytes(Image(2, 2, 3), 3), InputError);
    EXPECT_THROW(withAlphaBytes(img, {1, 2}), InvariantError);
}

}  // namespace
TEST(Mask, AChannelViewSeesOneChannelInPlaceAndRefusesAMissingOne) {
    Image rgba(3, 2, 4);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 3; ++x) rgba.at(x, y, 3) = float(10 * y + x);
    const ConstImageView alpha = channelView(rgba, 3);
    EXPECT_EQ(alpha.channels, 1);
    EXPECT_EQ(alpha.width, 3);
    EXPECT_EQ(alpha.at(2, 1, 0), 12.0f);
    EXPECT_EQ(alpha.pixel(1, 0), rgba.view().pixel(1, 0) + 3);  // no copy
    EXPECT_EQ(channelValues(alpha, 0), channelValues(rgba, 3));
    EXPECT_THROW(channelView(rgba, 4), InputError);
}

}  // namespace appear
