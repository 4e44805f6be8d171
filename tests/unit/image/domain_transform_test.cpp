#include <gtest/gtest.h>

#include <appear/image/domain_transform.h>

using namespace appear;

TEST(DomainTransform, KeepsConstantsAndStopsAtEdges) {
    const int w = 64, h = 8;
    Image flat(w, h, 1, 0.5f), guide(w, h, 3, 0.2f), step(w, h, 1, 0.0f);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            if (x >= 32)
                guide.at(x, y, 0) = guide.at(x, y, 1) = guide.at(x, y, 2) = 0.9f;  // an edge
            if (x < 4) step.at(x, y, 0) = 1.0f;
        }
    const Image f = domainTransformFilter(flat.view(), guide.view());
    for (float v : f.values()) EXPECT_NEAR(v, 0.5f, 1e-5);
    const Image s = domainTransformFilter(step.view(), guide.view());
    const Image noEdge = domainTransformFilter(step.view(), Image(w, h, 3, 0.2f).view());
    // Across the edge much less spreads than without it.
    EXPECT_LT(s.at(40, 4, 0), 0.2f * noEdge.at(40, 4, 0));
    EXPECT_GT(s.at(20, 4, 0), noEdge.at(20, 4, 0));
}
