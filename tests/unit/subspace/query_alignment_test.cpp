// A new image aligned to the class's reference through the class's graph (thesis §6.3.3), and the
// alignment settings read back from a subspace's record.
#include <appear/subspace/query_alignment.h>

#include <cmath>

#include <gtest/gtest.h>

#include <appear/subspace/canvas.h>
#include <appear/util/error.h>
#include "fixtures/alignment_ground_truth.h"

#include "textured_lab.h"

namespace appear {
namespace {

constexpr int kSize = 64;

CollectionParams smallParams() {
    CollectionParams p;
    p.pair.searchRadius = 0.2;
    p.distanceSize = 32;
    return p;
}

// A family of 6 deformed, recoloured versions of a textured ellipse; members 1..4 are the class.
struct Class {
    SyntheticCollection family;
    std::vector<Image> canvases;
    CollectionAlignment alignment;
    Subspace subspace;

    Image rgba(int k) const { return memberCanvas(family, k, 2); }
    Class() {
        Image base = test::texturedRgba(kSize, 5);
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) {
                const double u = (x + 0.5) / kSize - 0.5, v = (y + 0.5) / kSize - 0.5;
                base.at(x, y, 3) = u * u / 0.16 + v * v / 0.1 < 1 ? 1.0f : 0.0f;
            }
        SyntheticCollectionParams sp;
        sp.images = 6, sp.deformation = 0.25, sp.hueTurn = 1.2;
        family = makeSyntheticCollection(toCanvas(base.view(), CanvasParams{kSize}).view(), sp, 2);
        std::vector<Image> labs;
        for (int k = 1; k <= 4; ++k)
            canvases.push_back(rgba(k)), labs.push_back(family.labs[size_t(k)]);
        alignment = alignCollection(labs, smallParams(), 2);
        const float white[3] = {1, 1, 1};
        SubspaceParams p;
        p.resolution = 8;
        subspace = buildSubspace(canvases, alignment, p, white, 2);
    }
};

const Class& theClass() {
    static const Class c;
    return c;
}

TEST(QueryAlignment, AQueryLikeATrainingImageTakesItsPathAndGetsItsFlow) {
    const Class& c = theClass();
    const TrainingSet training{c.canvases, c.alignment};
    const AlignmentGraph& g = c.alignment.graph;
    for (int t = 0; t < 4; ++t) {
        const QueryAlignment q =
            alignQuery(c.subspace, &training, c.canvases[size_t(t)], smallParams(), 2);
        // A hop to t itself would add ε at no distance, so the query joins t's path after t: it is
        // aligned to t's parent exactly as t was, and gets t's backward flow.
        const int via = t == g.reference ? t : g.parent[size_t(t)];
        EXPECT_EQ(q.path, g.pathToReference(via)) << t;
        EXPECT_NEAR(q.pathLength,
                    t == g.reference ? smallParams().epsilon : g.pathLength[size_t(t)],
                    1e-4);  // the canvases went through RGB and back
        EXPECT_LT(meanEndPointError(q.toQuery, c.alignment.backward[size_t(t)]), 1e-3) << t;
    }
}

TEST(QueryAlignment, TheRouteIsTheShortestPathThroughTheGraph) {
    const Class& c = theClass();
    const TrainingSet training{c.canvases, c.alignment};
    const CollectionParams p = smallParams();
    for (int k : {0, 5}) {
        const Image query = c.rgba(k);
        const QueryAlignment q = alignQuery(c.subspace, &training, query, p, 2);
        // The same choice by hand: min over t of d(query, t) + ε + pathLength(t).
        const Image small = distanceImage(canvasLab(query.view()), p, 2);
        double best = INFINITY;
        int via = -1;
        for (int t = 0; t < 4; ++t) {
            const double l =
                minPooledDistance(
                    small.view(),
                    distanceImage(canvasLab(c.canvases[size_t(t)].view()), p, 2).view(),
                    poolingPixels(p), 2) +
                p.epsilon + c.alignment.graph.pathLength[size_t(t)];
            if (l < best) best = l, via = t;
        }
        EXPECT_EQ(q.path.front(), via) << k;
        EXPECT_NEAR(q.pathLength, best, 1e-9);
        EXPECT_EQ(countNonFinite(q.toQuery.field.view()), 0);
        // Better than not aligning at all, against the true flow.
        const int ref = 1 + c.alignment.graph.reference;
        const Flow truth =
            trueFlow(c.family.deformation[size_t(ref)], c.family.deformation[size_t(k)], 2);
        EXPECT_LT(meanEndPointError(q.toQuery, truth, c.family.object[size_t(ref)]),
                  meanEndPointError(Flow(kSize, kSize), truth, c.family.object[size_t(ref)]));
    }
}

TEST(QueryAlignment, WithoutATrainingSetTheQueryIsAlignedDirectly) {
    const Class& c = theClass();
    const QueryAlignment q = alignQuery(c.subspace, nullptr, c.rgba(0), smallParams(), 2);
    EXPECT_EQ(q.path.size(), 1u);
    CollectionParams direct = smallParams();
    direct.indirect = false;
    const TrainingSet training{c.canvases, c.alignment};
    const QueryAlignment d = alignQuery(c.subspace, &training, c.rgba(0), direct, 2);
    EXPECT_EQ(d.path, std::vector<int>{c.alignment.graph.reference});
    EXPECT_LT(meanEndPointError(q.toQuery, d.toQuery), 1e-6);
}

TEST(QueryAlignment, InconsistentTrainingSetsAndQueriesAreRefused) {
    const Class& c = theClass();
    TrainingSet bad{c.canvases, c.alignment};
    bad.canvases.pop_back();
    EXPECT_THROW(alignQuery(c.subspace, &bad, c.rgba(0), smallParams(), 2), InputError);
    bad = TrainingSet{c.canvases, c.alignment};
    bad.alignment.forward[1] = Flow(8, 8);
    EXPECT_THROW(alignQuery(c.subspace, &bad, c.rgba(0), smallParams(), 2), InputError);
    EXPECT_THROW(alignQuery(c.subspace, nullptr, Image(32, 32, 4), smallParams(), 2),
                 InvariantError);
}

TEST(QueryAlignment, PointPairsGiveAnExactRigidAlignment) {
    const Class& c = theClass();
    // The query is the reference shifted by (5, -3): its points lie there.
    const std::vector<PointMove> pairs = {{25, 17, 20, 20}, {45, 37, 40, 40}};
    const QueryAlignment q = alignQueryByPoints(c.subspace, pairs, 2);
    EXPECT_TRUE(q.path.empty());
    for (int y = 0; y < kSize; y += 7)
        for (int x = 0; x < kSize; x += 7) {
            EXPECT_NEAR(q.toQuery.dx(x, y), 5.0f, 1e-3)
                << x << "," << y;  // a translation everywhere
            EXPECT_NEAR(q.toQuery.dy(x, y), -3.0f, 1e-3);
        }
    EXPECT_THROW(alignQueryByPoints(c.subspace, {}, 2), InputError);
    EXPECT_THROW(alignQueryByPoints(c.subspace, {{NAN, 1, 2, 3}}, 2), InputError);
}

TEST(CollectionParamsText, RoundTripsAndRefusesWhatItDoesNotKnow) {
    CollectionParams p;
    p.pair.levels = 2, p.pair.searchRadius = 0.25, p.pair.useAgreement = false, p.distanceSize = 48,
    p.epsilon = 0.3, p.indirect = false;
    const CollectionParams q = CollectionParams::fromString(p.toString());
    EXPECT_EQ(q.toString(), p.toString());
    EXPECT_EQ(q.pair.levels, 2);
    EXPECT_FALSE(q.pair.useAgreement);
    EXPECT_FALSE(q.indirect);
    EXPECT_EQ(CollectionParams::fromString("").toString(), CollectionParams{}.toString());
    EXPECT_THROW(CollectionParams::fromString("r=0.3 colour=2"), InputError);
    EXPECT_THROW(CollectionParams::fromString("levels=2.5"), InputError);
    EXPECT_THROW(CollectionParams::fromString("levels=x"), InputError);
    EXPECT_THROW(CollectionParams::fromString("levels=0"),
                 InputError);  // parses, does not validate
}

}  // namespace
}  // namespace appear
