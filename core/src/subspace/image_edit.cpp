#include <appear/subspace/image_edit.h>

#include <string>

#include <appear/image/sample.h>
#include <appear/subspace/baselines.h>
#include <appear/subspace/canvas.h>
#include <appear/subspace/colourisation.h>
#include <appear/subspace/stroke_residual.h>
#include <appear/subspace/subspace_render.h>
#include <appear/util/error.h>
#include <appear/util/timer.h>

namespace appear {
namespace {

// The automatic alignment, or the manual one when points are given (the image's points moved onto
// its canvas; the reference's are canvas pixels already).
QueryAlignment alignImage(const Subspace& s, const TrainingSet* training, const Image& canvas,
                          ConstImageView image, const std::vector<PointMove>& correspondences,
                          const CollectionParams& alignment, int nthreads) {
    if (correspondences.empty()) return alignQuery(s, training, canvas, alignment, nthreads);
    std::vector<PointMove> onCanvas =
        movesOnCanvas(correspondences, image.width, image.height, s.canvasSize);
    for (size_t i = 0; i < onCanvas.size(); ++i)
        onCanvas[i].toX = correspondences[i].toX, onCanvas[i].toY = correspondences[i].toY;
    return alignQueryByPoints(s, onCanvas, nthreads);
}

// Where each move's source lies once the transfer has run (canvas pixels): through the query's
// inverse alignment onto the reference, then along the applied deformation, or (a change) moved
// by the change found there.
std::vector<PointMove> remainingMoves(const Subspace& s, const PreparedQuery& q,
                                      const std::vector<float>& shape, bool isChange,
                                      const std::vector<PointMove>& canvasMoves, int nthreads) {
    const Flow D = vectorDeformation(s, shape, s.canvasSize, nthreads);
    std::vector<PointMove> out;
    for (const PointMove& m : canvasMoves) {
        float g[2], d[2];
        sampleBilinear(q.fromQuery.field.view(), m.fromX, m.fromY, g);
        const double rx = m.fromX + g[0], ry = m.fromY + g[1];
        sampleBilinear(D.field.view(), rx, ry, d);
        if (isChange)
            out.push_back({m.fromX + d[0], m.fromY + d[1], m.toX, m.toY});
        else
            out.push_back({rx + d[0], ry + d[1], m.toX, m.toY});
    }
    return out;
}

// Canvas pixels back to the image's own (the inverse of movesOnCanvas).
std::vector<PointMove> movesOnImage(const std::vector<PointMove>& moves, int width, int height,
                                    int canvasSize) {
    const CanvasRegion r = canvasRegion(width, height, canvasSize);
    const double k = double(std::max(width, 1)) / std::max(r.width, 1);
    std::vector<PointMove> out;
    for (const PointMove& m : moves)
        out.push_back(
            {(m.fromX - r.x) * k, (m.fromY - r.y) * k, (m.toX - r.x) * k, (m.toY - r.y) * k});
    return out;
}

// A colour-only edit leaves the outline alone: the image's alpha everywhere and its pixels where
// it is transparent come back bit for bit (the canvas round trip would otherwise change them).
void keepOutline(Image& edited, ConstImageView image) {
    for (int y = 0; y < edited.height(); ++y)
        for (int x = 0; x < edited.width(); ++x) {
            const float a = image.channels > 3 ? image.pixel(x, y)[3] : 1.0f;
            if (a == 0)
                for (int c = 0; c < 3; ++c) edited.at(x, y, c) = image.pixel(x, y)[c];
            edited.at(x, y, 3) = a;
        }
}

}  // namespace

ImageEditResult editImage(const Subspace& s, const TrainingSet* training, ConstImageView image,
                          const ImageEdit& e, const CollectionParams& alignment, int nthreads) {
    requireChannels(image, 3, "subspace edit: the image");
    if (!e.strokes.empty()) {
        if (e.strokes.width() != image.width || e.strokes.height() != image.height)
            throw InputError("subspace edit: the strokes are " + std::to_string(e.strokes.width()) +
                             "x" + std::to_string(e.strokes.height()) + " but the image is " +
                             std::to_string(image.width) + "x" + std::to_string(image.height));
        if (e.strokes.channels() != 4)
            throw InputError(
                "subspace edit: the strokes need an alpha channel (transparent where there is no "
                "stroke)");
    }
    ImageEditResult r;
    const Image canvas = toCanvas(image, s.canvasParams(), nthreads);
    Timer timer;
    r.alignment = alignImage(s, training, canvas, image, e.correspondences, alignment, nthreads);
    r.alignSeconds = timer.seconds();
    Timer solve;
    const PreparedQuery query = prepareQuery(s, canvas, r.alignment.toQuery, nthreads);
    const std::vector<PointMove> canvasMoves =
        movesOnCanvas(e.moves, image.width, image.height, s.canvasSize);
    const EditTarget target = editTarget(
        s, query,
        e.strokes.empty() ? Image() : toCanvas(e.strokes.view(), s.canvasParams(), nthreads),
        canvasMoves, e.edit, nthreads);
    std::vector<float> change;
    if (e.edit.keepResidual) {
        const std::vector<float> x0 =
            solveEdit(s, editTarget(s, query, Image(), {}, e.edit, nthreads), e.edit);
        r.coordinates = solveEdit(s, target, e.edit, &x0);
        r.guidance = reconstruct(s, r.coordinates);
        const std::vector<float> own = reconstruct(s, x0);
        change.resize(own.size());
        for (size_t i = 0; i < own.size(); ++i) change[i] = r.guidance[i] - own[i];
        r.applied = editedVector(s, query, r.guidance, own);
    } else {
        r.coordinates = solveEdit(s, target, e.edit);
        r.guidance = reconstruct(s, r.coordinates);
        r.applied = r.guidance;
    }
    r.solveSeconds = solve.seconds();
    Timer transfer;
    r.edited = transferToImage(s, image, r.alignment.toQuery, r.applied, e.transfer, nthreads,
                               e.edit.keepResidual ? &change : nullptr);
    if (!e.transfer.applyShape) keepOutline(r.edited, image);
    if (e.edit.honourConstraints) {
        if (!e.strokes.empty() && e.transfer.applyColour)
            r.edited = e.edit.strokeSpread == EditParams::StrokeSpread::Affinity
                           ? propagateResidualLevin(r.edited.view(), e.strokes.view(), nthreads)
                           : spreadStrokeResidual(r.edited.view(), e.strokes.view(), {}, nthreads);
        if (!e.moves.empty() && e.transfer.applyShape) {
            const std::vector<PointMove> rest =
                movesOnImage(remainingMoves(s, query, e.edit.keepResidual ? change : r.applied,
                                            e.edit.keepResidual, canvasMoves, nthreads),
                             image.width, image.height, s.canvasSize);
            r.edited = warpRgbaByFlow(
                r.edited.view(), rigidMlsFlow(image.width, image.height, rest, nthreads), nthreads);
        }
    }
    r.transferSeconds = transfer.seconds();
    return r;
}

ImageSuggestions suggestForImage(const Subspace& s, const TrainingSet* training,
                                 ConstImageView image, const SuggestionParams& params,
                                 const TransferParams& transfer, const CollectionParams& alignment,
                                 int nthreads, const std::vector<PointMove>& correspondences) {
    requireChannels(image, 3, "subspace suggest: the image");
    params.validate();
    ImageSuggestions r;
    const Image canvas = toCanvas(image, s.canvasParams(), nthreads);
    r.alignment = alignImage(s, training, canvas, image, correspondences, alignment, nthreads);
    const std::vector<float> x = solveEdit(
        s, editTarget(s, canvas, r.alignment.toQuery, Image(), {}, EditParams{}, nthreads),
        EditParams{});
    r.suggestions = suggest(s, x, params);
    for (const Suggestion& sg : r.suggestions)
        r.pictures.push_back(transferToImage(s, image, r.alignment.toQuery,
                                             reconstruct(s, sg.coordinates), transfer, nthreads));
    return r;
}

}  // namespace appear
