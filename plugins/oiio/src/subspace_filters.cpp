#include <appear/oiio/subspace_filters.h>

#include <appear/subspace/baselines.h>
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

bool readStrokes(const OIIO::ImageBuf& strokes, const OIIO::ImageBuf& src, OIIO::ROI roi,
                 Image& out, std::string& error) {
    if (strokes.spec().width != src.spec().width || strokes.spec().height != src.spec().height)
        return error = "subspace edit: the strokes " + std::string(strokes.name()) +
                       " are not of the image's size",
               false;
    if (strokes.nchannels() < 4)
        return error = "subspace edit: the strokes " + std::string(strokes.name()) +
                       " need an alpha channel",
               false;
    if (!detail::readPixels(strokes, roi, out, "subspace edit: the strokes"))
        return error = strokes.geterror(), false;
    return true;
}

bool readInputs(Inputs& in, const OIIO::ImageBuf& src, const SubspaceEditRequest* request,
                const InstancePlacement& placement, OIIO::ROI roi, std::string& error) {
    if (!detail::readPixels(src, roi, in.photo, "subspace edit"))
        return error = src.geterror(), false;
    if (!detail::readChannel0(placement.mask, src, roi, in.coverage, "subspace edit: the mask"))
        return error = src.geterror(), false;
    in.edit.correspondences = placement.correspondences;
    if (request) {
        in.edit.edit = request->edit, in.edit.transfer = request->transfer,
        in.edit.moves = request->moves;
        if (request->strokes && !readStrokes(*request->strokes, src, roi, in.edit.strokes, error))
            return false;
    }
    // Moves and correspondences are given in src's coordinates; the ROI's pixels start at its
    // corner.
    translateEdit(in.edit, -roi.xbegin, -roi.ybegin);
    return true;
}

// The frame of the instance filters: read, cut the instance out, `edit` it (cut -> the edited
// instance), paste it back as placed, write dst over the ROI; errors on dst.
template <class Edit>
bool editInstance(OIIO::ImageBuf& dst, const OIIO::ImageBuf& src,
                  const SubspaceEditRequest& request, const InstancePlacement& placement,
                  OIIO::ROI roi, const char* what, int nthreads, const Edit& edit) {
    roi = resolve(src, roi);
    Inputs in;
    std::string error;
    Image out;
    const bool ok =
        readInputs(in, src, &request, placement, roi, error) && guarded(error, what, [&] {
            const InstanceCut cut = cutOut(in.photo.view(), in.coverage, in.edit, placement.margin);
            out = placeEdited(in.photo.view(), in.coverage, cut, edit(cut), placement.mode,
                              placement.dx, placement.dy, nthreads);
        });
    if (!ok) {
        dst.errorfmt("{}", error);
        return false;
    }
    return detail::writePixels(dst, roi, out, what);
}

}  // namespace

bool subspaceEdit(OIIO::ImageBuf& dst, const OIIO::ImageBuf& src, const files::SubspaceFile& file,
                  const SubspaceEditRequest& request, const InstancePlacement& placement,
                  SubspaceEditReport* report, OIIO::ROI roi, int nthreads) {
    SubspaceEditReport r;
    const bool ok = editInstance(
        dst, src, request, placement, roi, "subspace edit", nthreads, [&](const InstanceCut& cut) {
            const CollectionParams alignment = CollectionParams::fromString(file.record.alignment);
            r.edit = editImage(file.subspace, &file.training, cut.instance.view(), cut.edit,
                               alignment, nthreads);
            r.instance = cut.box;
            return r.edit.edited;
        });
    if (ok && report) *report = std::move(r);
    return ok;
}

OIIO::ImageBuf subspaceEdit(const OIIO::ImageBuf& src, const files::SubspaceFile& file,
                            const SubspaceEditRequest& request, const InstancePlacement& placement,
                            OIIO::ROI roi, int nthreads) {
    OIIO::ImageBuf dst;
    subspaceEdit(dst, src, file, request, placement, nullptr, roi, nthreads);
    return dst;
}

bool baselineEdit(OIIO::ImageBuf& dst, const OIIO::ImageBuf& src,
                  const SubspaceEditRequest& request, const InstancePlacement& placement,
                  OIIO::ROI roi, int nthreads) {
    return editInstance(dst, src, request, placement, roi, "baseline edit", nthreads,
                        [&](const InstanceCut& cut) {
                            return commonApproachEdit(cut.instance.view(), cut.edit.strokes,
                                                      cut.edit.moves, nthreads);
                        });
}

bool subspaceSuggestions(std::vector<OIIO::ImageBuf>& dst, std::string& error,
                         const OIIO::ImageBuf& src, const files::SubspaceFile& file,
                         const SuggestionParams& params, const TransferParams& transfer,
                         const InstancePlacement& placement, ImageSuggestions* report,
                         OIIO::ROI roi, int nthreads) {
    dst.clear();
    roi = resolve(src, roi);
    Inputs in;
    ImageSuggestions sg;
    std::vector<Image> pictures;
    const bool ok =
        readInputs(in, src, nullptr, placement, roi, error) &&
        guarded(error, "subspace suggestions", [&] {
            const InstanceCut cut = cutOut(in.photo.view(), in.coverage, in.edit, placement.margin);
            const CollectionParams alignment = CollectionParams::fromString(file.record.alignment);
            sg = suggestForImage(file.subspace, &file.training, cut.instance.view(), params,
                                 transfer, alignment, nthreads, cut.edit.correspondences);
            for (const Image& p : sg.pictures)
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
    if (report) *report = std::move(sg), report->pictures.clear();
    return true;
}

}  // namespace appear::oiio
