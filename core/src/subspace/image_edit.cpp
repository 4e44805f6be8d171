#include <appear/subspace/image_edit.h>

#include <string>

#include <appear/subspace/canvas.h>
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
    const EditTarget target = editTarget(
        s, canvas, r.alignment.toQuery,
        e.strokes.empty() ? Image() : toCanvas(e.strokes.view(), s.canvasParams(), nthreads),
        movesOnCanvas(e.moves, image.width, image.height, s.canvasSize), e.edit, nthreads);
    r.coordinates = solveEdit(s, target, e.edit);
    r.guidance = reconstruct(s, r.coordinates);
    r.solveSeconds = solve.seconds();
    Timer transfer;
    r.edited = transferToImage(s, image, r.alignment.toQuery, r.guidance, e.transfer, nthreads);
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
