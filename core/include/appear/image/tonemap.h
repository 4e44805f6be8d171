#pragma once

#include <appear/image/image.h>

namespace appear {

// Global Reinhard tone mapping for previews of HDR images: each colour channel c becomes
// e c / (1 + e c) with e = exposure / (log-average luminance), so the scene's key lands at
// 0.5/(1+0.5) and every value stays in [0, 1). Alpha is untouched. Negative values clamp to 0.
void reinhardTonemap(ImageView image, double exposure = 0.18, int nthreads = 0);

// A linear render for an 8-bit display, as Blender's "Standard" view shows one: every channel
// times 2^stops, clamped to [0, 1] (the sRGB encoding is the writer's). Renders are compared
// through this fixed mapping, never through an image-dependent one.
Image exposedForDisplay(ConstImageView linear, double stops = 0.0);

}  // namespace appear
