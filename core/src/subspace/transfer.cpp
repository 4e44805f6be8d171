#include <appear/subspace/transfer.h>

#include <algorithm>

#include <appear/image/resize.h>
#include <appear/image/sample.h>
#include <appear/subspace/canvas.h>
#include <appear/subspace/subspace_render.h>
#include <appear/util/check.h>
#include <appear/util/error.h>

namespace appear {

Image transferEdit(const Subspace& s, const Image& query, const Flow& toQuery,
                   const std::vector<float>& guidance, const TransferParams& params, int nthreads,
                   const std::vector<float>* change) {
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
    Flow toSourceN, toReferenceN;  // edited -> query, edited -> reference (canvas grid)
    if (change && params.applyShape) {
        // Only the change moves the query: Δ on the reference grid carried into the query's own
        // frame (U(p) = Δ(p + fromQuery(p))), so an empty change is the identity exactly and the
        // query's alignment, which the subspace's samples smooth, never reshapes it.
        const Flow delta = vectorDeformation(s, *change, N, nthreads);
        const Flow fromQuery = invertFlow(toQuery, 30, nthreads);
        Flow U(N, N);
        for (int y = 0; y < N; ++y)
            for (int x = 0; x < N; ++x) {
                float d[2];
                sampleBilinear(delta.field.view(), x + 0.5 + fromQuery.dx(x, y),
                               y + 0.5 + fromQuery.dy(x, y), d);
                U.set(x, y, d[0], d[1]);
            }
        toSourceN = invertFlow(U, 30, nthreads);
        toReferenceN = composeFlows(toSourceN, fromQuery, nthreads);
    } else {
        const Flow D = params.applyShape ? vectorDeformation(s, guidance, N, nthreads)
                                         : toQuery;  // reference -> edited
        toReferenceN = invertFlow(D, 30, nthreads);  // edited -> reference
        // edited -> query: through the reference. Without a shape edit it is the identity.
        toSourceN = params.applyShape ? composeFlows(toReferenceN, toQuery, nthreads) : Flow(N, N);
    }
    const Flow toSource = resizeFlow(toSourceN, F, F, nthreads);
    const Flow toReference = resizeFlow(toReferenceN, F, F, nthreads);
    Image source = warpByFlow(query.view(), toSource, nthreads);
    // What the edit pulls from beyond the canvas is nothing, not the canvas's edge stretched
    // into streaks (an instance that touches its frame, moved inwards).
    for (int y = 0; y < F; ++y)
        for (int x = 0; x < F; ++x) {
            const double sx = x + 0.5 + toSource.dx(x, y), sy = y + 0.5 + toSource.dy(x, y);
            if (sx < 0 || sy < 0 || sx > F || sy > F)
                for (int c = 0; c < 4; ++c) source.at(x, y, c) = c < 3 ? s.background[c] : 0.0f;
        }
    if (!params.applyColour) return source;
    if (change) {
        // The colour change itself, added to the query's own colours where it is opaque: an
        // empty change leaves them exactly; the detail is the query's, so nothing is fitted.
        // Linear RGB, clamped at 0 (a darkening may not go below black).
        const Image delta = warpByFlow(
            resize(vectorColour(s, *change).view(), F, F, nthreads).view(), toReference, nthreads);
        for (int y = 0; y < F; ++y)
            for (int x = 0; x < F; ++x) {
                float* p = source.pixel(x, y);
                if (!(p[3] > 0)) continue;
                for (int c = 0; c < 3; ++c) p[c] = std::max(0.0f, p[c] + delta.at(x, y, c));
            }
        return source;
    }
    const Image colour = resize(vectorColour(s, guidance).view(), F, F, nthreads);
    const Image target = warpByFlow(colour.view(), toReference, nthreads);
    return rigidColourTransfer(source.view(), target.view(), params.colour, nthreads);
}

Image transferToImage(const Subspace& s, ConstImageView image, const Flow& toQuery,
                      const std::vector<float>& guidance, const TransferParams& params,
                      int nthreads, const std::vector<float>* change) {
    CanvasParams full = s.canvasParams();
    full.size = std::max(
        {image.width, image.height, 8});  // the transfer works at the image's own resolution
    const Image edited = transferEdit(s, toCanvas(image, full, nthreads), toQuery, guidance, params,
                                      nthreads, change);
    const CanvasRegion r = canvasRegion(image.width, image.height, full.size);
    return Image::copyOf(edited.view().region(r.x, r.y, r.width, r.height));
}

}  // namespace appear
