#pragma once

#include <appear/image/image.h>

namespace appear {

// Global Reinhard tone mapping for previews of HDR images: each colour channel c becomes
// e c / (1 + e c) with e = exposure / (log-average luminance), so the scene's key lands at
// 0.5/(1+0.5) and every value stays in [0, 1). Alpha is untouched. Negative values clamp to 0.
void reinhardTonemap(ImageView image, double exposure = 0.18, int nthreads = 0);

}  // namespace appear
