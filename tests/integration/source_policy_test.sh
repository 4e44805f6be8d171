# Source policies a reviewer would otherwise check by hand: grep the tree, fail with the places.
source "$(dirname "$0")/lib.sh"
: "${APPEAR_SOURCE:?APPEAR_SOURCE must point at the source tree}"
cd "$APPEAR_SOURCE"

# Seeded results must be portable: std:: distributions are implementation-defined, so every
# random draw goes through util/rng (PCG32).
hits=$(grep -rnE '#include <random>|std::(mt19937|minstd_rand|default_random_engine|uniform_(real|int)_distribution|normal_distribution)' \
  core ocio plugins vtk 2>/dev/null || true)
[[ -z "$hits" ]] || fail "std:: random engines or distributions (use appear/util/rng.h): $hits"
pass "every random draw goes through util/rng"

# Core has no host types and no I/O.
hits=$(grep -rnE '#include <(OpenImageIO|OpenColorIO|OpenMesh|vtk)|#include <(fstream|iostream|cstdio)>|std::(cout|cerr|printf)|\bexit\(' core || true)
[[ -z "$hits" ]] || fail "host headers, I/O or exit in core: $hits"
pass "core includes no host SDK and does no I/O"
