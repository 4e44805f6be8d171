#pragma once

// The edit-quality protocol over a class (docs/subspace.md, "Edit quality"; thesis §6.3): every
// member in turn is held out, the class's subspace and colour manifold are built from the
// others, tasks with known answers are made from the held-out member (edit_tasks.h), and the
// subspace edit and the common approaches are run on each and measured (edit_quality.h). Colour
// tasks compare the subspace edit (colour applied, shape kept) with an edge-aware spread of the
// strokes (the domain transform) and a colourisation (Levin et al.); shape and warp tasks compare
// it (shape applied, colour kept) with a rigid MLS deformation; all with doing nothing.

#include <string>
#include <vector>

#include <appear/image/image.h>
#include <appear/manifold/histogram.h>
#include <appear/manifold/reduce.h>
#include <appear/subspace/canvas.h>
#include <appear/subspace/collection_alignment.h>
#include <appear/subspace/edit.h>
#include <appear/subspace/edit_quality.h>
#include <appear/subspace/edit_tasks.h>
#include <appear/subspace/subspace.h>
#include <appear/subspace/transfer.h>
#include <appear/util/progress.h>

namespace appear {

inline constexpr const char* kSubspaceEditMethod = "subspace edit";
inline constexpr const char* kDomainTransformMethod = "domain transform";
inline constexpr const char* kColourisationMethod = "colourisation (Levin)";
inline constexpr const char* kRigidMlsMethod = "rigid MLS";
inline constexpr const char* kNoEditMethod = "no edit";

struct EditEvaluationParams {
    EditTaskParams tasks;
    EditParams edit;
    RigidColourParams colourTransfer;
    CanvasParams canvas;
    CollectionParams alignment;
    SubspaceParams subspace;
    EditQualityParams quality;
    // The class's colour manifold that plausibility is judged by: a 2D SOM patch in CIELAB over
    // the densest `density.keepFraction` of the members' colour histogram.
    ReductionParams classColours = patchReduction();
    DensityParams density;
    int64_t colourSamples = 400000;
    static ReductionParams patchReduction() {
        ReductionParams r;
        r.dim = 2;
        return r;
    }
    void validate() const;
};

struct EditRecord {
    size_t member = 0;
    EditTaskKind kind = EditTaskKind::Colour;
    std::string task, method;
    EditQuality quality;
    // Subspace edits of colour tasks: the RMS displacement (over the instance) between the
    // guidance's shape and the query's own, over the class's own RMS deformation about its mean:
    // what the strokes would do to the shape if it were applied (NaN otherwise).
    double deformation = NAN;
    double seconds = 0;
};

// Medians over the tasks of one kind for one method (means for the shares).
struct EditSummary {
    EditTaskKind kind = EditTaskKind::Colour;
    std::string method;
    int tasks = 0;
    double deltaE = 0, deltaEP90 = 0, strokeDeltaE = NAN, implausible = 0, alphaIoU = 1;
    double deformation = NAN;
    int64_t outsideChanged = 0;  // summed over the tasks (-1: not measured)
    int wins = 0;  // tasks where this method is nearest the target (ΔE00) of its kind's methods
};

// The hardest task of a kind for the subspace edit (largest ΔE00), as pictures: the start, the
// target, the strokes or moves drawn on the start, and every method's result.
struct EditWorstCase {
    EditTaskKind kind = EditTaskKind::Colour;
    size_t member = 0;
    std::string task;
    std::vector<std::pair<std::string, Image>> pictures;  // caption, RGBA
};

struct EditEvaluation {
    std::vector<EditRecord> records;
    std::vector<EditSummary> summary;  // colour methods, then shape, then warp methods
    double targetImplausible = 0;      // the held-out members' own share (mean): the floor
    std::vector<EditWorstCase> worst;
    int members = 0;
};

// members: the class's images, RGBA (linear), alpha marking the instance, at their own sizes;
// at least 3 (two to build from with one held out). Throws InputError otherwise.
EditEvaluation evaluateEdits(const std::vector<Image>& members, const EditEvaluationParams& params,
                             int nthreads = 0, const ProgressCallback& progress = {});

}  // namespace appear
