#include <appear/subspace/transfer.h>

#include <appear/image/resize.h>
#include <appear/subspace/subspace_render.h>
#include <appear/util/error.h>

namespace appear {

Image transferEdit(const Subspace& s, const Image& query, const Flow& toQuery, const std::vector<float>& guidance, const TransferParams& params,
                   int nthreads) {
    params.colour.validate();
    const int F = query.width();
    if (query.height() != F || query.channels() != 4 || F < 8) throw InputError("transfer: the query must be a square RGBA canvas");
    if (toQuery.width() != s.canvasSize || toQuery.height() != s.canvasSize) throw InputError("transfer: the alignment does not match the subspace's canvas");
    const Flow Q = resizeFlow(toQuery, F, F, nthreads);  // reference -> query, at F
    const Flow D = params.applyShape ? vectorDeformation(s, guidance, F, nthreads) : Q;  // reference -> edited
    const Flow toReference = invertFlow(D, 30, nthreads);  // edited -> reference
    // edited -> query: through the reference. Without a shape edit it is the identity exactly.
    const Flow toSource = params.applyShape ? composeFlows(toReference, Q, nthreads) : Flow(F, F);
    Image source = warpByFlow(query.view(), toSource, nthreads);
    if (!params.applyColour) return source;
    const Image colour = resize(vectorColour(s, guidance).view(), F, F, nthreads);
    const Image target = warpByFlow(colour.view(), toReference, nthreads);
    return rigidColourTransfer(source.view(), target.view(), params.colour, nthreads);
}

}  // namespace appear
