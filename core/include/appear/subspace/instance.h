#pragma once

// Editing an instance of the class that a mask marks in a larger photograph (thesis §6.3.3): cut
// it out, edit it like any image of the class, and paste it back in place of the original or as
// an additional element (a clone).

#include <span>

#include <appear/image/image.h>
#include <appear/subspace/image_edit.h>

namespace appear {

struct PixelBox {
    int x = 0, y = 0, width = 0, height = 0;
    bool empty() const { return width <= 0 || height <= 0; }
};

// The box around the pixels whose coverage (one value per pixel of a width x height photo) is
// above 1/255, grown by `margin` of its size on every side, so that a shape edit has room, and
// clipped to the photo. Throws InputError when no pixel is covered.
PixelBox instanceBox(std::span<const float> coverage, int width, int height, double margin = 0.1);

// The instance: the box's pixels as RGBA with alpha = coverage × the photo's own alpha (when it
// has one). Coverage is clamped to [0, 1]; NaN counts as 0.
Image cutInstance(ConstImageView photo, std::span<const float> coverage, const PixelBox& box);

// The edit's points shifted by (dx, dy): the moves' both ends and the image's side of the
// correspondences (the reference's side stays on its canvas). Strokes are left as they are.
void translateEdit(ImageEdit& edit, double dx, double dy);

// An edit given in the photo's pixels (strokes of the photo's size, moves and the query side of
// correspondences in its coordinates) as the same edit of the instance cut out at `box`.
ImageEdit editOfInstance(const ImageEdit& photoEdit, const PixelBox& box);

enum class PasteMode {
    InPlace,  // the original instance replaced: its pixels (and 2 pixels around them, where an
              // anti-aliased edge mixes it into the background) are first filled from around them
              // (fillHoles), so where the edit no longer covers, background shows, not the old
              // shape
    Clone,    // the photo untouched, the edit composited over it displaced by (dx, dy)
};

// The photo (RGB or RGBA; the result has its channels) with `edited` (RGBA of the box's size)
// composited over it at the box, shifted by (dx, dy) for a clone. Whatever falls outside the
// photo is cut. coverage: as given to cutInstance; a clone does not need it (empty allowed).
Image pasteInstance(ConstImageView photo, std::span<const float> coverage, const PixelBox& box,
                    const Image& edited, PasteMode mode, int dx = 0, int dy = 0, int nthreads = 0);

// Both steps for a host, with or without a mask. An empty mask means the image is the instance
// (its alpha its coverage): the cut is the image as RGBA, and placing in place returns the edit
// itself (RGBA, its alpha moved with its shape) while a clone goes over the image. With a mask the
// instance is cut out at instanceBox and the edit pasted back.
struct InstanceCut {
    Image instance;  // RGBA
    ImageEdit edit;  // the edit in the instance's pixels
    PixelBox box;    // where it lies in the photo
};
InstanceCut cutOut(ConstImageView photo, std::span<const float> mask, const ImageEdit& photoEdit,
                   double margin = 0.1);
Image placeEdited(ConstImageView photo, std::span<const float> mask, const InstanceCut& cut,
                  const Image& edited, PasteMode mode, int dx = 0, int dy = 0, int nthreads = 0);

}  // namespace appear
