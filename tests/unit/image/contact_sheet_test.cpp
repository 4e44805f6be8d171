#include <appear/image/contact_sheet.h>

#include <gtest/gtest.h>

#include <appear/util/error.h>

namespace appear {
namespace {

TEST(ContactSheet, TilesSitInAGridWithTheirSwatchesOnATransparentBackground) {
    // Three tiles of 4x3 and 2x2 pixels in two columns, gap 2, swatch strips 1 pixel high: cells
    // are 4 wide and 3 + 1 + 1 high.
    const Image red(4, 3, 3, 0.5f), small(2, 2, 4, 1.0f);
    const std::vector<SheetTile> tiles = {{red.view(), std::array{1.0f, 0.0f, 0.0f}},
                                          {small.view(), std::nullopt},
                                          {red.view(), std::nullopt}};
    const Image sheet = contactSheet(tiles, 2, 2, 1);
    EXPECT_EQ(sheet.width(), 2 * 4 + 3 * 2);
    EXPECT_EQ(sheet.height(), 2 * 5 + 3 * 2);
    EXPECT_EQ(sheet.channels(), 4);
    EXPECT_EQ(sheet.at(0, 0, 3), 0.0f);  // the gap is transparent
    EXPECT_EQ(sheet.at(2, 2, 0), 0.5f);  // the first tile, opaque
    EXPECT_EQ(sheet.at(2, 2, 3), 1.0f);
    EXPECT_EQ(sheet.at(2, 2 + 3 + 1, 0), 1.0f);  // its swatch, under it after half a gap
    EXPECT_EQ(sheet.at(2, 2 + 3 + 1, 1), 0.0f);
    EXPECT_EQ(sheet.at(8, 2, 3), 1.0f);          // the second tile at the second column
    EXPECT_EQ(sheet.at(8, 2 + 3 + 1, 3), 0.0f);  // no swatch under it
    EXPECT_EQ(sheet.at(2, 2 + 5 + 2, 0), 0.5f);  // the third tile on the second row
    EXPECT_THROW(contactSheet({}, 1), InputError);
}

}  // namespace
}  // namespace appear
