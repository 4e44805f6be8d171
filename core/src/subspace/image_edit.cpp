#include <appear/subspace/image_edit.h>

#include <cmath>
#include <limits>
#include <string>

#include <appear/image/sample.h>
#include <appear/subspace/baselines.h>
#include <appear/subspace/canvas.h>
#include <appear/subspace/colourisation.h>
#include <appear/subspace/stroke_folds.h>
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

// share x (guidance - own): the part of the subspace's change an edit applies.
std::vector<float> scaledChange(const std::vector<float>& guidance, const std::vector<float>& own,
                                double share) {
    std::vector<float> change(own.size());
    for (size_t i = 0; i < own.size(); ++i) change[i] = float(share * (guidance[i] - own[i]));
    return change;
}

// The validation's candidate that colourises instead of editing through the subspace.
constexpr double kColourised = -1;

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

// What the strokes support (EditParams::validateChange): each stroke in turn is predicted from
// the others by every candidate, and the one with the smallest mean CIEDE2000 on the left-out
// strokes wins; ties keep the earlier. Candidates: the edit with all, half and none of the
// subspace's change (`pass`), and, for an image with alpha, Levin's colourisation of the image
// from the strokes alone (share -1).
template <class Pass>
double validatedChangeShare(ConstImageView image, const Image& strokes, Pass&& pass, int nthreads) {
    const std::vector<StrokeFold> folds = strokeFolds(strokes.view());
    if (folds.empty()) return 1;
    std::vector<double> candidates = {1.0, 0.5, 0.0};
    if (image.channels >= 4) candidates.push_back(kColourised);
    double best = 1, bestError = std::numeric_limits<double>::infinity();
    for (double share : candidates) {
        double error = 0;
        for (const StrokeFold& f : folds) {
            const Image predicted = share == kColourised
                                        ? colouriseLevin(image, f.others.view(), nthreads)
                                        : pass(f.others, share);
            error += strokeError(predicted.view(), strokes.view(), f.pixels);
        }
        if (error < bestError - 1e-9) best = share, bestError = error;
    }
    return best;
}

// The share of the subspace's shape change the moves support (EditParams::validateChange): each
// move in turn is left out, the subspace solved from the others, and the candidate share judged
// by how far from the left-out move's target its source ends: the change carries the source to
// where the transfer puts it, and rigid MLS of the other moves (as honourConstraints applies it)
// maps the target back onto the transferred image. Share 0 is rigid MLS alone.
struct ShapeValidation {
    const Subspace& s;
    const PreparedQuery& query;
    const std::vector<float>& x0;
    const std::vector<float>& own;
    const EditParams& edit;
    int width, height, nthreads;

    double share(const std::vector<PointMove>& canvasMoves) const {
        if (canvasMoves.size() < 2) return 1;
        double best = 1, bestError = std::numeric_limits<double>::infinity();
        std::vector<std::vector<float>> guidance;  // per left-out move, from the others
        for (size_t k = 0; k < canvasMoves.size(); ++k) {
            std::vector<PointMove> others = canvasMoves;
            others.erase(others.begin() + std::ptrdiff_t(k));
            guidance.push_back(reconstruct(
                s, solveEdit(s, editTarget(s, query, Image(), others, edit, nthreads), edit, &x0)));
        }
        for (double candidate : {1.0, 0.5, 0.0}) {
            double error = 0;
            for (size_t k = 0; k < canvasMoves.size(); ++k) {
                std::vector<PointMove> landed =
                    movesOnImage(remainingMoves(s, query, scaledChange(guidance[k], own, candidate),
                                                true, canvasMoves, nthreads),
                                 width, height, s.canvasSize);
                const PointMove held = landed[k];
                landed.erase(landed.begin() + std::ptrdiff_t(k));
                const auto [sx, sy] = rigidMlsSource(width, height, landed, held.toX, held.toY);
                error += std::hypot(sx - held.fromX, sy - held.fromY);
            }
            if (error < bestError - 1e-9) best = candidate, bestError = error;
        }
        return best;
    }
};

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
    const PreparedQuery query = prepareQuery(s, canvas, r.alignment.toQuery, nthreads);
    const std::vector<PointMove> canvasMoves =
        movesOnCanvas(e.moves, image.width, image.height, s.canvasSize);
    const bool colourStrokes = !e.strokes.empty() && e.transfer.applyColour;
    std::vector<float> x0, own;
    if (e.edit.keepResidual) {
        x0 = solveEdit(s, editTarget(s, query, Image(), {}, e.edit, nthreads), e.edit);
        own = reconstruct(s, x0);
    }
    // One pass of the edit for a stroke layer, applying `share` of the change it asks of the
    // subspace (keepResidual; the literal transfer applies the guidance whole).
    std::vector<float> change;
    auto pass = [&](const Image& strokes, double share) {
        const EditTarget target = editTarget(
            s, query,
            strokes.empty() ? Image() : toCanvas(strokes.view(), s.canvasParams(), nthreads),
            canvasMoves, e.edit, nthreads);
        if (e.edit.keepResidual) {
            r.coordinates = solveEdit(s, target, e.edit, &x0);
            r.guidance = reconstruct(s, r.coordinates);
            change = scaledChange(r.guidance, own, share);
            std::vector<float> guided(own.size());
            for (size_t i = 0; i < own.size(); ++i) guided[i] = own[i] + change[i];
            r.applied = editedVector(s, query, guided, own);
        } else {
            r.coordinates = solveEdit(s, target, e.edit);
            r.guidance = reconstruct(s, r.coordinates);
            r.applied = r.guidance;
        }
        Image edited = transferToImage(s, image, r.alignment.toQuery, r.applied, e.transfer,
                                       nthreads, e.edit.keepResidual ? &change : nullptr);
        if (!e.transfer.applyShape) keepOutline(edited, image);
        if (e.edit.honourConstraints && colourStrokes && !strokes.empty())
            edited = e.edit.strokeSpread == EditParams::StrokeSpread::Affinity
                         ? propagateResidualLevin(edited.view(), strokes.view(), nthreads)
                         : spreadStrokeResidual(edited.view(), strokes.view(), {}, nthreads);
        return edited;
    };
    Timer solve;
    double share = 1;
    const bool validate = e.edit.keepResidual && e.edit.honourConstraints && e.edit.validateChange;
    if (validate && colourStrokes && e.moves.empty())
        share = validatedChangeShare(image, e.strokes, pass, nthreads);
    if (validate && e.transfer.applyShape && !colourStrokes && canvasMoves.size() >= 2)
        share =
            ShapeValidation{s, query, x0, own, e.edit, image.width, image.height, nthreads}.share(
                canvasMoves);
    r.solveSeconds = solve.seconds();
    Timer transfer;
    r.colourised = share == kColourised;
    r.changeShare = r.colourised ? 0 : share;
    r.edited =
        r.colourised ? colouriseLevin(image, e.strokes.view(), nthreads) : pass(e.strokes, share);
    if (e.edit.honourConstraints && !e.moves.empty() && e.transfer.applyShape) {
        const std::vector<PointMove> rest =
            movesOnImage(remainingMoves(s, query, e.edit.keepResidual ? change : r.applied,
                                        e.edit.keepResidual, canvasMoves, nthreads),
                         image.width, image.height, s.canvasSize);
        r.edited = warpRgbaByFlow(
            r.edited.view(), rigidMlsFlow(image.width, image.height, rest, nthreads), nthreads);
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
