#include <appear/subspace/class_subspace.h>

#include <string>

#include <appear/util/error.h>

namespace appear {

ClassSubspace buildClassSubspace(const std::vector<Image>& canvases, const CanvasParams& canvas,
                                 const CollectionParams& alignment, const SubspaceParams& params,
                                 int nthreads, const ProgressCallback& progress) {
    if (canvases.size() < 2)
        throw InputError("a subspace needs at least 2 images of the class, got " +
                         std::to_string(canvases.size()));
    params.validate(), alignment.validate();
    std::vector<Image> labs;
    labs.reserve(canvases.size());
    for (const Image& c : canvases) labs.push_back(canvasLab(c.view(), canvas, nthreads));
    ClassSubspace out;
    out.alignment = alignCollection(labs, alignment, nthreads, progress);
    out.subspace = buildSubspace(canvases, out.alignment, params, canvas.background, nthreads);
    return out;
}

}  // namespace appear
