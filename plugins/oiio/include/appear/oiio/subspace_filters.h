#pragma once

// Subspace edits and suggestions (thesis ch. 6) as OpenImageIO filters, in ImageBufAlgo's style:
// `bool f(ImageBuf& dst, const ImageBuf& src, ..., ROI roi = {}, int nthreads = 0)` with errors
// on dst and false, plus the value-returning form. Pixels are linear RGB or RGBA (straight
// alpha). The science is core/subspace.
//
// Without a mask, src (its ROI) is the instance, its alpha its coverage, and dst is the edited
// instance as RGBA: its alpha moves with its shape. With a mask (a larger photograph, the
// instance marked; thesis §6.3.3), the instance is cut out, edited and pasted back in place of
// the original or as a clone, and dst has src's channels.

#include <vector>

#include <OpenImageIO/imagebuf.h>

#include <appear/files/subspace_file.h>
#include <appear/subspace/image_edit.h>
#include <appear/subspace/instance.h>
#include <appear/subspace/suggest.h>

namespace appear::oiio {

struct SubspaceEditRequest {
    const OIIO::ImageBuf* strokes =
        nullptr;                   // RGBA of src's size, opaque where painted (null: none)
    std::vector<PointMove> moves;  // in src's pixel coordinates
    EditParams edit;
    TransferParams transfer;
};

struct InstancePlacement {
    const OIIO::ImageBuf* mask =
        nullptr;  // one channel of src's size, the instance's coverage (null: src is the instance)
    PasteMode mode = PasteMode::InPlace;
    int dx = 0, dy = 0;   // a clone's displacement, pixels
    double margin = 0.1;  // room around the instance for shape edits, of its size
    // Manual alignment: src's point -> the reference canvas's (none: automatic).
    std::vector<PointMove> correspondences;
};

// What an edit reports beside its image.
struct SubspaceEditReport {
    ImageEditResult edit;  // the alignment path, coordinates, guidance and timings
    PixelBox instance;     // where the instance was cut from, in the ROI's pixels
};

// `report` (optional) receives the alignment path, the coordinates, the timings, the plausible
// instance the subspace found (its guidance) and where the instance was.
bool subspaceEdit(OIIO::ImageBuf& dst, const OIIO::ImageBuf& src,
                  const files::SubspaceFile& subspace, const SubspaceEditRequest& request,
                  const InstancePlacement& placement = {}, SubspaceEditReport* report = nullptr,
                  OIIO::ROI roi = {}, int nthreads = 0);
OIIO::ImageBuf subspaceEdit(const OIIO::ImageBuf& src, const files::SubspaceFile& subspace,
                            const SubspaceEditRequest& request,
                            const InstancePlacement& placement = {}, OIIO::ROI roi = {},
                            int nthreads = 0);

// The common approach the thesis compares with, on the same instance and placed the same way:
// the strokes spread edge-aware by the domain transform, the moves as a rigid MLS deformation
// (no subspace; request.edit and .transfer are not used).
bool baselineEdit(OIIO::ImageBuf& dst, const OIIO::ImageBuf& src,
                  const SubspaceEditRequest& request, const InstancePlacement& placement = {},
                  OIIO::ROI roi = {}, int nthreads = 0);

// One image per suggestion, each like subspaceEdit's dst. `report` (optional) receives the
// directions, steps and alignment path (its pictures are left empty). On failure `dst` is empty
// and the message is in `error`.
bool subspaceSuggestions(std::vector<OIIO::ImageBuf>& dst, std::string& error,
                         const OIIO::ImageBuf& src, const files::SubspaceFile& subspace,
                         const SuggestionParams& params, const TransferParams& transfer,
                         const InstancePlacement& placement = {},
                         ImageSuggestions* report = nullptr, OIIO::ROI roi = {}, int nthreads = 0);

}  // namespace appear::oiio
