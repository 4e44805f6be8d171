#pragma once

#include <vector>

#include <appear/image/image.h>
#include <appear/subspace/colour_transfer.h>
#include <appear/subspace/flow.h>
#include <appear/subspace/subspace.h>

namespace appear {

// Transfer of a subspace guidance back to the query (thesis §6.3.1): the guidance's deformation
// (reference -> edited instance) and colour are upsampled bicubically to the query canvas's
// resolution; the deformation is made relative to the query's own shape (edited grid -> reference
// -> query: the inverse of the new deformation composed with the query's alignment), the query is
// warped by it once, and its colours are carried to the guidance's by the locally rigid colour
// transfer, so the query's detail survives. applyShape / applyColour = false keep the query's
// shape or colour (shape and colour edited independently).
struct TransferParams {
    bool applyShape = true, applyColour = true;
    RigidColourParams colour;
};

// query: the query on a canvas of any size F (toCanvas at full resolution); toQuery: its
// alignment on the subspace's canvas grid (canvasSize², canvas pixels), resized to F here.
// Returns the edited canvas (RGBA, F²).
// change: null, or the edit as a change of the query (EditParams::keepResidual): reconstruct(x) −
// reconstruct(x₀). Then the query is moved by the change's deformation alone, carried into its
// frame through its alignment, and the change's colour is added to the query's own (linear
// RGB, clamped at 0) where it is opaque: an empty change leaves the query exactly as it is, and
// its detail needs no locally rigid transfer. `guidance` is then unused.
Image transferEdit(const Subspace& subspace, const Image& query, const Flow& toQuery,
                   const std::vector<float>& guidance, const TransferParams& params = {},
                   int nthreads = 0, const std::vector<float>* change = nullptr);

// The same for a query image at its own size (any, 3 or 4 channels): put on a canvas at its own
// resolution, edited there, and cut back to its frame (RGBA, the image's size).
Image transferToImage(const Subspace& subspace, ConstImageView image, const Flow& toQuery,
                      const std::vector<float>& guidance, const TransferParams& params = {},
                      int nthreads = 0, const std::vector<float>* change = nullptr);

}  // namespace appear
