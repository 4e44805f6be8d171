#pragma once

// Edit tasks with known answers, made from a real class member (the edit-quality protocol of
// docs/subspace.md, thesis §6.3: edits judged by their similarity to real held-out members).
// The member itself is the target; the start is the member recoloured (colour tasks) or warped
// (shape tasks) by a known transform, and the strokes or moves are sampled from the member, as a
// user who knows the answer would give them. The target is real, so it is plausible by
// definition, whatever the start looks like. Moves come in two kinds of task: "class shape",
// where the start is the member with part of its own deformation from the class's reference
// undone (the known warp is the member's real one, which the class, built without it, has not
// seen), and "warp", two Gaussian bumps of displacement no class member shows.

#include <cstdint>
#include <string>
#include <vector>

#include <appear/image/image.h>
#include <appear/subspace/edit.h>
#include <appear/subspace/flow.h>

namespace appear {

// Shape: the start undoes part of the member's own deformation from the class's reference (a real
// shape the class has not seen); Warp: the start is the member under two Gaussian bumps of
// displacement (a synthetic shape no member shows). Both are edited back by moves.
enum class EditTaskKind { Colour, Shape, Warp };
const char* toString(EditTaskKind kind);  // "colour" | "shape" | "warp"

struct EditTask {
    EditTaskKind kind = EditTaskKind::Colour;
    std::string label;  // how the start was made, e.g. "hue +120"
    Image start, target;
    Image strokes;                 // colour tasks: RGBA, opaque on the stroke discs
    std::vector<PointMove> moves;  // shape and warp tasks: start pixels to the target's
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
    // Warp tasks: one per member, the member warped by two Gaussian bumps of displacement
    // (amplitude and σ as fractions of its longer side). Shape and warp tasks: `moves` moves
    // sampled from the start.
    int moves = 3;
    double warpAmplitude = 0.06, warpScale = 0.3;
    // The shape task ("class shape"): the share of the member's deformation from the class's
    // reference that its start undoes (0: the member itself, 1: the member on the reference's
    // outline).
    double classShapeShare = 0.5;
    double padding = 0.15;  // transparent margin added around the member first, of its size
    uint64_t seed = 1;
    void validate() const;
};

// The member with the transparent margin the tasks add around it (params.padding).
Image paddedMember(ConstImageView member, double padding);

// member: RGBA (linear) with its alpha marking the instance. The tasks' images are the member's
// size plus the padding. Discs and moves lie where the member (or the start) is opaque and are
// spread over it; a member too small to hold a disc gets fewer strokes. Throws InputError for a
// member without alpha or without opaque pixels.
// palette: another member (RGBA) for the palette task, or null.
// classShape: for the shape task ("class shape"), the start's pull into the member on the padded
// member's grid, start(x) = member(x + d(x)) (classShapeWarp), or null for no such task.
std::vector<EditTask> makeEditTasks(ConstImageView member, const EditTaskParams& params,
                                    uint64_t memberIndex = 0, const Image* palette = nullptr,
                                    const Flow* classShape = nullptr);

// The shape task's warp for a padded member (paddedMember) of a class the member is not
// in: f, the member's alignment to the class's reference (alignQuery: reference point p lies at
// p + f(p) in the member), scaled by 1 - share gives the start's outline, h = (1 - share) f;
// the start's pixel x is the reference point p = x + h⁻¹(x), taken from the member at
// p + f(p), so d = h⁻¹ then f (composeFlows), carried from the canvas to the member's pixels.
// toMember: f on the subspace's canvas grid (canvas pixels), for a member of width x height.
Flow classShapeWarp(const Flow& toMember, int width, int height, double share, int nthreads = 0);

}  // namespace appear
