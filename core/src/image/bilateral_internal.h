#pragma once

// The two bilateral implementations behind bilateralFilter(); private to core/image.

#include <appear/image/bilateral.h>

namespace appear::detail {

void bilateralExact(ConstImageView src, ConstImageView guide, ImageView dst,
                    const BilateralParams& params, int nthreads);
void bilateralLattice(ConstImageView src, ConstImageView guide, ImageView dst,
                      const BilateralParams& params, int nthreads);

}  // namespace appear::detail
