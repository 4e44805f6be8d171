// libFuzzer target: the .cmf, histogram, .apc, .subspace and stroke-JSON readers must either
// return a valid value or throw InputError for any bytes; never crash, hang, read out of bounds or
// hit undefined behaviour. The first byte picks the reader (mod 5: 0 .cmf, 1 histogram JSON,
// 2 .apc, 3 .subspace, 4 strokes JSON).

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include <appear/files/chroma_file.h>
#include <appear/files/cmf_format.h>
#include <appear/files/histogram_file.h>
#include <appear/files/strokes_json.h>
#include <appear/files/subspace_file.h>
#include <appear/util/error.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size == 0) return 0;
    const std::string bytes(reinterpret_cast<const char*>(data + 1), size - 1);
    try {
        if (data[0] % 5 == 4) {
            // Whatever parses paints finite pixels.
            const appear::Image img =
                appear::paintStrokes(32, 32, appear::files::parseStrokesJson(bytes, "fuzz"));
            for (float v : img.values())
                if (!std::isfinite(v)) __builtin_trap();
        } else if (data[0] % 5 == 3) {
            const appear::files::SubspaceFile f = appear::files::decodeSubspaceFile(bytes, "fuzz");
            // Whatever parses reconstructs finite vectors and re-encodes.
            for (float v :
                 appear::reconstruct(f.subspace, std::vector<float>(f.subspace.basis.size(), 1.0f)))
                if (!std::isfinite(v)) __builtin_trap();
            (void)appear::files::encodeSubspaceFile(f);
            if (!f.training.empty()) f.training.validate(f.subspace);
        } else if (data[0] % 5 == 2) {
            const appear::files::ChromaFile f = appear::files::decodeChromaFile(bytes, "fuzz");
            // Whatever parses decodes to finite pixels and re-encodes.
            const appear::Image img =
                appear::decodeChroma(f.codes, appear::ChromaCoordinates(f.manifold), 1);
            for (float v : img.values())
                if (!std::isfinite(v)) __builtin_trap();
            (void)appear::files::encodeChromaFile(f);
        } else if (data[0] % 5 == 0) {
            const appear::Manifold m = appear::files::decodeCmf(bytes, "fuzz");
            // Whatever parses is a usable manifold: finite everywhere, and re-encodes.
            const appear::Rgb c = m.evaluate(0.5, 0.5);
            if (!std::isfinite(c.r + c.g + c.b)) __builtin_trap();
            (void)appear::files::encodeCmf(m);
        } else {
            const appear::files::HistogramFile f = appear::files::decodeHistogram(bytes, "fuzz");
            (void)appear::files::encodeHistogram(f);
        }
    } catch (const appear::InputError&) {
    }
    return 0;
}
