#include <appear/oiio/subspace_filters.h>

#include <appear/util/error.h>

#include "imagebuf_access.h"

namespace appear::oiio {

using detail::guarded;
using detail::resolve;

namespace {

// What the filters read from their buffers, in the ROI's own coordinates.
struct Inputs {
    Image photo;                  // RGB or RGBA
    std::vector<float> coverage;  // the mask, or the photo's alpha, or ones
    ImageEdit edit;
};

bool readInputs(Inputs& in, const OIIO::ImageBuf& src, const SubspaceEditRequest* request,
                const InstancePlacement& placement, OIIO::ROI roi, std::string& error) {
    if (!detail::readPixels(src, roi, in.photo, "subspace edit"))
        return error = src.geterror(), false;
    if (!detail::readChannel0(placement.mask, src, roi, in.coverage, "subspace edit: the mask"))
        return error = src.geterror(), false;
    if (request) {
        in.edit.edit = request->edit, in.edit.transfer = request->transfer,
        in.edit.moves = request->moves;
        in.edit.correspondences = request->correspondences;
        // Moves are given in src's coordinates; the ROI's pixels start at its corner.
        translateEdit(in.edit, -roi.xbegin, -roi.ybegin);
        if (request->strokes) {
            if (request->strokes->spec().width != src.spec().width ||
                request->strokes->spec().height != src.spec().height)
                return error = "subspace edit: the strokes " +
                               std::string(request->strokes->name()) +
                               " are not of the image's size",
                       false;
            if (request->strokes->nchannels() < 4)
                return error = "subspace edit: the strokes " +
                               std::string(request->strokes->name()) + " need an alpha channel",
                       false;
            if (!detail::readPixels(*request->strokes, roi, in.edit.strokes,
                                    "subspace edit: the strokes"))
                return error = request->strokes->geterror(), false;
        }
    }
    return true;
}

}  // namespace

bool subspaceEdit(OIIO::ImageBuf& dst, const OIIO::ImageBuf& src, const files::SubspaceFile& file,
                  const SubspaceEditRequest& request, const InstancePlacement& placement,
                  ImageEditResult* report, OIIO::ROI roi, int nthreads) {
    roi = resolve(src, roi);
    Inputs in;
    std::string error;
    Image out;
    ImageEditResult result;
    const bool ok =
        readInputs(in, src, &request, placement, roi, error) &&
        guarded(error, "subspace edit", [&] {
            const InstanceCut cut = cutOut(in.photo.view(), in.coverage, in.edit, placement.margin);
            const CollectionParams alignment = CollectionParams::fromString(file.record.alignment);
            result = editImage(file.subspace, &file.training, cut.instance.view(), cut.edit,
                               alignment, nthreads);
            out = placeEdited(in.photo.view(), in.coverage, cut, result.edited, placement.mode,
                              placement.dx, placement.dy, nthreads);
        });
    if (!ok) {
        dst.errorfmt("{}", error);
        return false;
    }
    if (report) *report = std::move(result);
    return detail::writePixels(dst, roi, out, "subspace edit");
}

OIIO::ImageBuf subspaceEdit(const OIIO::ImageBuf& src, const files::SubspaceFile& file,
                            const SubspaceEditRequest& request, const InstancePlacement& placement,
                            OIIO::ROI roi, int nthreads) {
    OIIO::ImageBuf dst;
    subspaceEdit(dst, src, file, request, placement, nullptr, roi, nthreads);
    return dst;
}

bool subspaceSuggestions(std::vector<OIIO::ImageBuf>& dst, std::string& error,
                         const OIIO::ImageBuf& src, const files::SubspaceFile& file,
                         const SuggestionParams& params, const TransferParams& transfer,
                         const InstancePlacement& placement, OIIO::ROI roi, int nthreads) {
    dst.clear();
    roi = resolve(src, roi);
    Inputs in;
    std::vector<Image> pictures;
    const bool ok =
        readInputs(in, src, nullptr, placement, roi, error) &&
        guarded(error, "subspace suggestions", [&] {
            const InstanceCut cut = cutOut(in.photo.view(), in.coverage, in.edit, placement.margin);
            const CollectionParams alignment = CollectionParams::fromString(file.record.alignment);
            for (const Image& p :
                 suggestForImage(file.subspace, &file.training, cut.instance.view(), params,
                                 transfer, alignment, nthreads)
                     .pictures)
                pictures.push_back(placeEdited(in.photo.view(), in.coverage, cut, p, placement.mode,
                                               placement.dx, placement.dy, nthreads));
        });
    if (!ok) return false;
    for (const Image& p : pictures) {
        OIIO::ImageBuf b;
        if (!detail::writePixels(b, roi, p, "subspace suggestions")) {
            error = b.geterror(), dst.clear();
            return false;
        }
        dst.push_back(std::move(b));
    }
    return true;
}

}  // namespace appear::oiio
