#pragma once

// The whole subspace edit of one image, as a host runs it (thesis §6.3.1–6.3.2): the image on the
// class's canvas, its alignment (through the class's graph when the training set is there), the
// target from strokes and moves, the solve, and the transfer back to the image's own resolution.

#include <vector>

#include <appear/image/image.h>
#include <appear/subspace/edit.h>
#include <appear/subspace/query_alignment.h>
#include <appear/subspace/suggest.h>
#include <appear/subspace/transfer.h>

namespace appear {

struct ImageEdit {
    Image strokes;                 // RGBA of the image's size, opaque where painted; empty: none
    std::vector<PointMove> moves;  // in the image's pixels
    // Manual alignment: the image's points (its pixels) and where each lies on the reference
    // canvas (its pixels). Given, they replace the automatic alignment (alignQueryByPoints).
    std::vector<PointMove> correspondences;
    EditParams edit;
    TransferParams transfer;
};

struct ImageEditResult {
    Image edited;  // RGBA of the image's size: the edit, with its alpha moved with its shape
    QueryAlignment alignment;
    std::vector<float> coordinates;  // the solve's x
    std::vector<float> guidance;     // reconstruct(x): the plausible instance found
    std::vector<float> applied;      // what the transfer applied (EditParams::keepResidual)
    double changeShare = 1;   // of the subspace's change applied (EditParams::validateChange)
    bool colourised = false;  // the strokes were better kept by colourising the image alone
    double alignSeconds = 0, solveSeconds = 0, transferSeconds = 0;
};

// image: linear RGB or RGBA (alpha = the instance's coverage). alignment: the settings the class
// was aligned with (CollectionParams::fromString of the file's record). Throws InputError for
// strokes of another size or without alpha.
ImageEditResult editImage(const Subspace& subspace, const TrainingSet* training,
                          ConstImageView image, const ImageEdit& edit,
                          const CollectionParams& alignment = {}, int nthreads = 0);

struct ImageSuggestions {
    std::vector<Suggestion> suggestions;
    std::vector<Image> pictures;  // RGBA of the image's size, one per suggestion
    QueryAlignment alignment;
};

// The image's own coordinates (its projection: no strokes, no moves), the suggestions around
// them, and each transferred to the image. correspondences: as in ImageEdit.
ImageSuggestions suggestForImage(const Subspace& subspace, const TrainingSet* training,
                                 ConstImageView image, const SuggestionParams& params,
                                 const TransferParams& transfer,
                                 const CollectionParams& alignment = {}, int nthreads = 0,
                                 const std::vector<PointMove>& correspondences = {});

}  // namespace appear
