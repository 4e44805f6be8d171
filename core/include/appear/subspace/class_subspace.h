#pragma once

// A class's subspace from its canvases, in one call (`appear subspace build`): the canvases'
// CIELAB, the collection's alignment (graph, pairwise flows) and the PCA of colour and shape.

#include <vector>

#include <appear/image/image.h>
#include <appear/subspace/canvas.h>
#include <appear/subspace/collection_alignment.h>
#include <appear/subspace/subspace.h>
#include <appear/util/progress.h>

namespace appear {

struct ClassSubspace {
    CollectionAlignment alignment;
    Subspace subspace;
};

// canvases: toCanvas of the class's images (RGBA, canvas.size²). Throws InputError for fewer
// than 2 images or bad parameters.
ClassSubspace buildClassSubspace(const std::vector<Image>& canvases, const CanvasParams& canvas,
                                 const CollectionParams& alignment, const SubspaceParams& params,
                                 int nthreads = 0, const ProgressCallback& progress = {});

}  // namespace appear
