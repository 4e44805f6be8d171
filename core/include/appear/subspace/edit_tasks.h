#pragma once

// Edit tasks with known answers, made from a real class member (the edit-quality protocol of
// docs/subspace.md, thesis §6.3: edits judged by their similarity to real held-out members).
// The member itself is the target; the start is the member recoloured (colour tasks) or warped
// (shape tasks) by a known transform, and the strokes or moves are sampled from the member, as a
// user who knows the answer would give them. The target is real, so it is plausible by
// definition, whatever the start looks like.

#include <cstdint>
#include <string>
#include <vector>

#include <appear/image/image.h>
#include <appear/subspace/edit.h>

namespace appear {

enum class EditTaskKind { Colour, Shape };
const char* toString(EditTaskKind kind);  // "colour" | "shape"

struct EditTask {
    EditTaskKind kind = EditTaskKind::Colour;
    std::string label;  // how the start was made, e.g. "hue +120"
    Image start, target;
    Image strokes;                 // colour tasks: RGBA, opaque on the stroke discs
    std::vector<PointMove> moves;  // shape tasks: start pixels to the target's
};

struct EditTaskParams {
    // Colour tasks: the member's CIELAB hue turned by each angle (degrees), lightness and chroma
    // kept; one task per angle.
    std::vector<double> hueRotations = {120, 240};
    // And one more colour task when another member is given: the member's CIELAB statistics
    // (mean and spread of L, a and b over the instance) replaced by the other's, the global
    // colour transfer of Reinhard et al. (2001). Unlike a hue turn it changes lightness, which a
    // colourisation keeps from the start.
    bool paletteTask = true;
    int strokes = 3;             // flat discs, each the member's mean colour under it
    double strokeRadius = 0.05;  // of the member's longer side
    // Shape tasks: one per member, the member warped by two Gaussian bumps of displacement
    // (amplitude and σ as fractions of its longer side) and `moves` moves sampled from it.
    int moves = 3;
    double warpAmplitude = 0.06, warpScale = 0.3;
    double padding = 0.15;  // transparent margin added around the member first, of its size
    uint64_t seed = 1;
    void validate() const;
};

// member: RGBA (linear) with its alpha marking the instance. The tasks' images are the member's
// size plus the padding. Discs and moves lie where the member (or the start) is opaque and are
// spread over it; a member too small to hold a disc gets fewer strokes. Throws InputError for a
// member without alpha or without opaque pixels.
// palette: another member (RGBA) for the palette task, or null.
std::vector<EditTask> makeEditTasks(ConstImageView member, const EditTaskParams& params,
                                    uint64_t memberIndex = 0, const Image* palette = nullptr);

}  // namespace appear
