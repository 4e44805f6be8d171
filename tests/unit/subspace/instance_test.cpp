// An instance marked in a larger photograph (thesis §6.3.3): cut out, edited, pasted back in
// place or as a clone.
#include <appear/subspace/instance.h>

#include <cmath>

#include <gtest/gtest.h>

#include <appear/util/error.h>

namespace appear {
namespace {

// A 40x30 grey photo (0.2) with a bright square (0.9) at [10, 20) x [5, 15), marked by the mask.
struct Scene {
    Image photo = Image(40, 30, 3, 0.2f);
    std::vector<float> mask = std::vector<float>(40 * 30, 0.0f);
    Scene() {
        for (int y = 5; y < 15; ++y)
            for (int x = 10; x < 20; ++x) {
                for (int k = 0; k < 3; ++k) photo.at(x, y, k) = 0.9f;
                mask[size_t(y) * 40 + x] = 1.0f;
            }
    }
};

TEST(Instance, TheBoxHoldsTheMaskWithAMarginClippedToThePhoto) {
    const Scene s;
    const PixelBox b = instanceBox(s.mask, 40, 30, 0.1);
    EXPECT_EQ(b.x, 9);
    EXPECT_EQ(b.y, 4);
    EXPECT_EQ(b.width, 12);
    EXPECT_EQ(b.height, 12);
    const PixelBox wide = instanceBox(s.mask, 40, 30, 2.0);
    EXPECT_EQ(wide.x, 0);
    EXPECT_EQ(wide.y, 0);
    EXPECT_EQ(wide.width, 40);
    EXPECT_EQ(wide.height, 30);
    std::vector<float> none(40 * 30, 0.0f);
    none[7] = NAN, none[8] = 0.001f;  // NaN and coverage below 1/255 mark nothing
    EXPECT_THROW(instanceBox(none, 40, 30), InputError);
    EXPECT_THROW(instanceBox(s.mask, 40, 29), InvariantError);
}

TEST(Instance, TheCutTakesTheMaskTimesThePhotosAlphaAndTheEditFollows) {
    Scene s;
    s.mask[size_t(6) * 40 + 11] = 0.5f;
    Image rgba(40, 30, 4, 0.5f);  // the photo with alpha 0.5 everywhere
    const PixelBox b = instanceBox(s.mask, 40, 30, 0.1);
    const Image cut = cutInstance(rgba.view(), s.mask, b);
    EXPECT_EQ(cut.width(), 12);
    EXPECT_FLOAT_EQ(cut.at(11 - b.x, 6 - b.y, 3), 0.25f);
    EXPECT_FLOAT_EQ(cut.at(12 - b.x, 8 - b.y, 3), 0.5f);
    EXPECT_FLOAT_EQ(cut.at(0, 0, 3), 0.0f);

    ImageEdit e;
    e.moves = {{15, 10, 16, 12}};
    e.strokes = Image(40, 30, 4, 0.0f);
    e.strokes.at(14, 9, 3) = 1;
    const ImageEdit local = editOfInstance(e, b);
    EXPECT_DOUBLE_EQ(local.moves[0].fromX, 6);
    EXPECT_DOUBLE_EQ(local.moves[0].toY, 8);
    EXPECT_EQ(local.strokes.width(), 12);
    EXPECT_FLOAT_EQ(local.strokes.at(14 - b.x, 9 - b.y, 3), 1.0f);
}

TEST(Instance, InPlaceLeavesBackgroundWhereTheEditNoLongerCovers) {
    const Scene s;
    const PixelBox b = instanceBox(s.mask, 40, 30, 0.1);
    // The edit keeps only the left half of the square, painted red.
    Image edited(b.width, b.height, 4, 0.0f);
    for (int y = 5; y < 15; ++y)
        for (int x = 10; x < 15; ++x)
            edited.at(x - b.x, y - b.y, 0) = 1, edited.at(x - b.x, y - b.y, 3) = 1;
    const Image out = pasteInstance(s.photo.view(), s.mask, b, edited, PasteMode::InPlace);
    EXPECT_EQ(out.channels(), 3);
    EXPECT_FLOAT_EQ(out.at(12, 10, 0), 1.0f);
    EXPECT_FLOAT_EQ(out.at(12, 10, 1), 0.0f);
    for (int y = 5; y < 15; ++y)
        for (int x = 15; x < 20; ++x)
            EXPECT_NEAR(out.at(x, y, 1), 0.2f, 1e-4) << x << "," << y;  // no trace of the 0.9
    EXPECT_EQ(out.at(30, 25, 1), 0.2f);                                 // far away: untouched
}

TEST(Instance, AClonePastesADisplacedCopyAndClipsAtTheBorder) {
    const Scene s;
    const PixelBox b = instanceBox(s.mask, 40, 30, 0.1);
    const Image cut = cutInstance(s.photo.view(), s.mask, b);
    const Image out = pasteInstance(s.photo.view(), s.mask, b, cut, PasteMode::Clone, 15, 12);
    EXPECT_FLOAT_EQ(out.at(12, 10, 0), 0.9f);  // the original stays
    EXPECT_FLOAT_EQ(out.at(27, 22, 0), 0.9f);  // the copy, cut at the bottom border
    EXPECT_FLOAT_EQ(out.at(27, 16, 0), 0.2f);  // above the copy: the photo
    EXPECT_NO_THROW(pasteInstance(s.photo.view(), s.mask, b, cut, PasteMode::Clone, 1000, -1000));
    EXPECT_THROW(pasteInstance(s.photo.view(), s.mask, b, Image(3, 3, 4), PasteMode::Clone),
                 InputError);
}

TEST(Instance, WithoutAMaskTheImageIsTheInstance) {
    Image img(8, 6, 4, 0.5f);
    const InstanceCut cut = cutOut(img.view(), {}, ImageEdit{});
    EXPECT_EQ(cut.box.width, 8);
    EXPECT_EQ(cut.instance.channels(), 4);
    Image edited(8, 6, 4, 0.0f);
    edited.at(1, 1, 3) = 1;
    const Image same = placeEdited(img.view(), {}, cut, edited, PasteMode::InPlace);
    EXPECT_EQ(same.values(), edited.values());
    const Image clone = placeEdited(img.view(), {}, cut, edited, PasteMode::Clone, 2, 0);
    EXPECT_FLOAT_EQ(clone.at(3, 1, 3), 1.0f);  // the copy over the image
    EXPECT_FLOAT_EQ(clone.at(1, 1, 3), 0.5f);  // the image itself untouched
}

}  // namespace
}  // namespace appear
