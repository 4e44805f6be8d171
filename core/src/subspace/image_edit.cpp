#include <appear/subspace/image_edit.h>

#include <string>

#include <appear/subspace/canvas.h>
#include <appear/util/error.h>
#include <appear/util/timer.h>

namespace appear {

ImageEditResult editImage(const Subspace& s, const TrainingSet* training, ConstImageView image, const ImageEdit& e,
                          const CollectionParams& alignment, int nthreads) {
    requireChannels(image, 3, "subspace edit: the image");
    if (!e.strokes.empty()) {
        if (e.strokes.width() != image.width || e.strokes.height() != image.height)
            throw InputError("subspace edit: the strokes are " + std::to_string(e.strokes.width()) + "x" + std::to_string(e.strokes.height()) +
                             " but the image is " + std::to_string(image.width) + "x" + std::to_string(image.height));
        if (e.strokes.channels() != 4) throw InputError("subspace edit: the strokes need an alpha channel (transparent where there is no stroke)");
    }
    ImageEditResult r;
    const Image canvas = toCanvas(image, s.canvasParams(), nthreads);
    Timer timer;
    r.alignment = alignQuery(s, training, canvas, alignment, nthreads);
    r.alignSeconds = timer.seconds();
    Timer solve;
    const EditTarget target = editTarget(s, canvas, r.alignment.toQuery,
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

ImageSuggestions suggestForImage(const Subspace& s, const TrainingSet* training, ConstImageView image, const SuggestionParams& params,
                                 const TransferParams& transfer, const CollectionParams& alignment, int nthreads) {
    requireChannels(image, 3, "subspace suggest: the image");
    params.validate();
    ImageSuggestions r;
    const Image canvas = toCanvas(image, s.canvasParams(), nthreads);
    r.alignment = alignQuery(s, training, canvas, alignment, nthreads);
    const std::vector<float> x = solveEdit(s, editTarget(s, canvas, r.alignment.toQuery, Image(), {}, EditParams{}, nthreads), EditParams{});
    r.suggestions = suggest(s, x, params);
    for (const Suggestion& sg : r.suggestions)
        r.pictures.push_back(transferToImage(s, image, r.alignment.toQuery, reconstruct(s, sg.coordinates), transfer, nthreads));
    return r;
}

}  // namespace appear
