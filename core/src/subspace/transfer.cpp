#include <appear/subspace/transfer.h>

#include <algorithm>

#include <appear/image/resize.h>
#include <appear/subspace/canvas.h>
#include <appear/subspace/subspace_render.h>
#include <appear/util/check.h>
#include <appear/util/error.h>

namespace appear {

Image transferEdit(const Subspace& s, const Image& query, const Flow& toQuery,
                   const std::vector<float>& guidance, const TransferParams& params, int nthreads) {
    params.colour.validate();
    const int F = query.width();
    APPEAR_CHECK_EQ(query.height(), F);  // a square RGBA canvas
    APPEAR_CHECK_EQ(query.channels(), 4);
    APPEAR_CHECK_GE(F, 8);
    APPEAR_CHECK_EQ(toQuery.width(), s.canvasSize);  // the alignment lies on the canvas
    APPEAR_CHECK_EQ(toQuery.height(), s.canvasSize);
    // The flows are smooth (the deformation is a bicubic upsampling of resolution² samples), so
    // they are inverted and composed on the subspace's canvas grid and upsampled to F once: the
    // inversion is 30 bilinear passes, (F / canvasSize)² times cheaper there.
    const int N = s.canvasSize;
    const Flow D = params.applyShape ? vectorDeformation(s, guidance, N, nthreads)
                                     : toQuery;             // reference -> edited
    const Flow toReferenceN = invertFlow(D, 30, nthreads);  // edited -> reference
    // edited -> query: through the reference. Without a shape edit it is the identity exactly.
    const Flow toSource =
        params.applyShape
            ? resizeFlow(composeFlows(toReferenceN, toQuery, nthreads), F, F, nthreads)
            : Flow(F, F);
    const Flow toReference = resizeFlow(toReferenceN, F, F, nthreads);
    Image source = warpByFlow(query.view(), toSource, nthreads);
    if (!params.applyColour) return source;
    const Image colour = resize(vectorColour(s, guidance).view(), F, F, nthreads);
    const Image target = warpByFlow(colour.view(), toReference, nthreads);
    return rigidColourTransfer(source.view(), target.view(), params.colour, nthreads);
}

Image transferToImage(const Subspace& s, ConstImageView image, const Flow& toQuery,
                      const std::vector<float>& guidance, const TransferParams& params,
                      int nthreads) {
    CanvasParams full = s.canvasParams();
    full.size = std::max(
        {image.width, image.height, 8});  // the transfer works at the image's own resolution
    const Image edited =
        transferEdit(s, toCanvas(image, full, nthreads), toQuery, guidance, params, nthreads);
    const CanvasRegion r = canvasRegion(image.width, image.height, full.size);
    return Image::copyOf(edited.view().region(r.x, r.y, r.width, r.height));
}

}  // namespace appear
