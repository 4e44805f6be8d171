#include <appear/subspace/query_alignment.h>

#include <cmath>
#include <limits>

#include <appear/subspace/baselines.h>
#include <appear/subspace/canvas.h>
#include <appear/util/check.h>
#include <appear/util/error.h>

namespace appear {

void TrainingSet::validate(const Subspace& s) const {
    const size_t n = canvases.size();
    const CollectionAlignment& a = alignment;
    if (a.graph.size() != int(n) || a.backward.size() != n || a.forward.size() != n ||
        a.ssim.size() != n || a.kept.size() != n)
        throw InputError(
            "training set: the canvases, the graph, the flows, SSIM and kept flags must all count "
            "the same images");
    for (size_t i = 0; i < n; ++i) {
        const Image& c = canvases[i];
        if (c.width() != s.canvasSize || c.height() != s.canvasSize || c.channels() != 4)
            throw InputError("training set: image " + std::to_string(i) +
                             " is not an RGBA canvas of the subspace's size");
        for (const Flow* f : {&a.backward[i], &a.forward[i]})
            if (f->width() != s.canvasSize || f->height() != s.canvasSize)
                throw InputError("training set: a flow of image " + std::to_string(i) +
                                 " is not on the subspace's canvas");
    }
}

QueryAlignment alignQuery(const Subspace& s, const TrainingSet* training, const Image& query,
                          const CollectionParams& params, int nthreads) {
    params.validate();
    APPEAR_CHECK_EQ(query.width(), s.canvasSize);  // the query is put on the canvas first
    APPEAR_CHECK_EQ(query.height(), s.canvasSize);
    APPEAR_CHECK_EQ(query.channels(), 4);
    const CanvasParams cp = s.canvasParams();
    const Image q = canvasLab(query.view(), cp, nthreads);
    QueryAlignment out;
    if (training == nullptr || training->empty() || !params.indirect) {
        // a = the query, b = the reference: ba lies on the reference's grid and points into the
        // query.
        out.toQuery = alignPair(q.view(), canvasLab(s.reference.view(), cp, nthreads).view(),
                                params.pair, nthreads)
                          .ba;
        out.path = {training ? training->alignment.graph.reference : 0};
        return out;
    }
    training->validate(s);
    const CollectionAlignment& a = training->alignment;
    const Image qSmall = distanceImage(q, params, nthreads);
    const int pool = poolingPixels(params);
    int best = a.graph.reference;
    double bestLength = std::numeric_limits<double>::infinity();
    std::vector<Image> labs(training->canvases.size());
    for (size_t t = 0; t < training->canvases.size(); ++t) {
        if (!a.kept[t]) continue;
        labs[t] = canvasLab(training->canvases[t].view(), cp, nthreads);
        const double length =
            minPooledDistance(qSmall.view(), distanceImage(labs[t], params, nthreads).view(), pool,
                              nthreads) +
            params.epsilon + a.graph.pathLength[t];
        if (length < bestLength) bestLength = length, best = int(t);
    }
    if (labs[size_t(best)].empty())
        labs[size_t(best)] = canvasLab(training->canvases[size_t(best)].view(), cp, nthreads);
    // ba: on the neighbour's grid, into the query; after the neighbour's own backward flow it runs
    // from the reference's grid into the query.
    const Flow toQuery = alignPair(q.view(), labs[size_t(best)].view(), params.pair, nthreads).ba;
    out.toQuery = best == a.graph.reference
                      ? toQuery
                      : composeFlows(a.backward[size_t(best)], toQuery, nthreads);
    out.path = a.graph.pathToReference(best);
    out.pathLength = bestLength;
    return out;
}

QueryAlignment alignQueryByPoints(const Subspace& s, const std::vector<PointMove>& pairs,
                                  int nthreads) {
    if (pairs.empty()) throw InputError("query alignment: no point pairs given");
    for (const PointMove& p : pairs)
        if (!std::isfinite(p.fromX) || !std::isfinite(p.fromY) || !std::isfinite(p.toX) ||
            !std::isfinite(p.toY))
            throw InputError("query alignment: a point is not finite");
    // rigidMlsFlow's flow lies on the grid of the moves' targets and points to their sources: on
    // the reference's grid, into the query.
    QueryAlignment out;
    out.toQuery = rigidMlsFlow(s.canvasSize, s.canvasSize, pairs, nthreads);
    return out;
}

}  // namespace appear
