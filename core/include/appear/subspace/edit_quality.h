#pragma once

// How close one edit came to its task's known answer (docs/subspace.md, "Edit quality"), in the
// measures a user would check: the colour against the target, the colour under the strokes,
// colours the class never shows, the shape, and the pixels outside the instance.

#include <cstdint>

#include <appear/image/image.h>
#include <appear/manifold/projection.h>
#include <appear/subspace/edit_tasks.h>

namespace appear {

struct EditQualityParams {
    double implausibleBeyond = 10;    // ΔE00 from the class's colour manifold
    float background[3] = {1, 1, 1};  // behind both images when their colours are compared
};

struct EditQuality {
    // Mean CIEDE2000 to the target over the pixels either image covers (alpha >= 0.5), both
    // composited over the background: a missing or extra part counts as background against
    // colour.
    double deltaE = 0;
    // Colour tasks: mean CIEDE2000 between the result and the stroke colour over the stroke
    // pixels (NaN for shape tasks).
    double strokeDeltaE = 0;
    // The share of the result's instance pixels farther than implausibleBeyond from the class's
    // colour manifold.
    double implausible = 0;
    double alphaIoU = 1;  // of the result's alpha >= 0.5 against the target's
    // Colour tasks: pixels where the start is transparent (alpha 0) whose RGBA the edit changed
    // in any bit (-1 for shape tasks, which move the outline on purpose).
    int64_t outsideChanged = 0;
};

// result: RGBA of the task's size. Throws InputError for another size or no alpha.
EditQuality measureEdit(const EditTask& task, ConstImageView result,
                        const ManifoldProjector& classColours,
                        const EditQualityParams& params = {});

// The share of an image's instance pixels (alpha >= 0.5) farther than `beyond` ΔE00 from the
// manifold (the held-out targets' own value is the protocol's floor).
double implausibleShare(ConstImageView rgba, const ManifoldProjector& classColours, double beyond);

}  // namespace appear
