#pragma once

// Aligning a new image of the class (a query to edit) to the subspace's reference, through the
// class's alignment graph (thesis §6.3.3: "by constructing the alignment graph and accumulating
// multiple alignments along the shortest path").

#include <vector>

#include <appear/image/image.h>
#include <appear/subspace/collection_alignment.h>
#include <appear/subspace/edit.h>
#include <appear/subspace/flow.h>
#include <appear/subspace/subspace.h>

namespace appear {

// What a subspace keeps of its class so that a query can join the graph: every build image's
// working canvas (RGBA, the subspace's canvas size) and the class's alignment (the graph, each
// image's flows to and from the reference, SSIM, kept).
struct TrainingSet {
    std::vector<Image> canvases;
    CollectionAlignment alignment;

    bool empty() const { return canvases.empty(); }
    // Sizes consistent with one another and with the subspace; throws InputError.
    void validate(const Subspace& subspace) const;
};

struct QueryAlignment {
    Flow toQuery;  // backward: on the reference's grid, into the query (canvas pixels)
    std::vector<int>
        path;  // training images from the query's neighbour to the reference ({reference}: direct)
    double pathLength = 0;  // the query's shortest-path length to the reference in the graph
};

// The query joins the graph with an edge d(query, t) + ε to every kept training image t; its
// shortest path to the reference runs through the t minimising d(query, t) + ε + pathLength(t).
// The query is aligned pairwise to that t only, and the result composed with t's stored backward
// flow: one new alignment, whatever the path's length. Without a training set (or with
// params.indirect false) the query is aligned directly to the reference. queryCanvas: RGBA on
// the subspace's canvas.
QueryAlignment alignQuery(const Subspace& subspace, const TrainingSet* training,
                          const Image& queryCanvas, const CollectionParams& params = {},
                          int nthreads = 0);

// Manual alignment (§6.3.3 allows it where the automatic one fails): pairs of a point of the query
// (`from`, its canvas pixels) and the same point on the reference (`to`, the reference canvas's
// pixels). The flow is the rigid MLS deformation through them (Schaefer et al. 2006): exact at the
// pairs, as rigid as possible between; one pair is a translation. The path is empty. Throws
// InputError for no pairs or a point that is not finite.
QueryAlignment alignQueryByPoints(const Subspace& subspace,
                                  const std::vector<PointMove>& queryToReference, int nthreads = 0);

}  // namespace appear
