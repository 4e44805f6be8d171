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

namespace appear::oiio {

struct SubspaceEditRequest {
    const OIIO::ImageBuf* strokes =
        nullptr;                   // RGBA of src's size, opaque where painted (null: none)
    std::vector<PointMove> moves;  // in src's pixel coordinates
    std::vector<PointMove> correspondences;  // manual alignment: src's point -> the reference
                                             // canvas's (none: automatic)
    EditParams edit;
    TransferParams transfer;
};

struct InstancePlacement {
    const OIIO::ImageBuf* mask =
        nullptr;  // one channel of src's size, the instance's coverage (null: src is the instance)
    PasteMode mode = PasteMode::InPlace;
    int dx = 0, dy = 0;   // a clone's displacement, pixels
    double margin = 0.1;  // room around the instance for shape edits, of its size
};

// `report` (optional) receives the alignment path, the coordinates and the timings.
bool subspaceEdit(OIIO::ImageBuf& dst, const OIIO::ImageBuf& src,
                  const files::SubspaceFile& subspace, const SubspaceEditRequest& request,
                  const InstancePlacement& placement = {}, ImageEditResult* report = nullptr,
                  OIIO::ROI roi = {}, int nthreads = 0);
OIIO::ImageBuf subspaceEdit(const OIIO::ImageBuf& src, const files::SubspaceFile& subspace,
                            const SubspaceEditRequest& request,
                            const InstancePlacement& placement = {}, OIIO::ROI roi = {},
                            int nthreads = 0);

// One image per suggestion, each like subspaceEdit's dst. On failure `dst` is empty and the
// message is in `error`.
bool subspaceSuggestions(std::vector<OIIO::ImageBuf>& dst, std::string& error,
                         const OIIO::ImageBuf& src, const files::SubspaceFile& subspace,
                         const SuggestionParams& params, const TransferParams& transfer,
                         const InstancePlacement& placement = {}, OIIO::ROI roi = {},
                         int nthreads = 0);

}  // namespace appear::oiio
