#include <appear/subspace/alignment_pictures.h>

#include <algorithm>
#include <map>

#include <appear/image/colormap.h>
#include <appear/image/compose.h>
#include <appear/image/contact_sheet.h>
#include <appear/image/draw.h>
#include <appear/image/resize.h>
#include <appear/util/check.h>

namespace appear {

namespace {

// Each image's SSIM colour: 1 - SSIM through the report's false-colour map (dark: close to the
// reference), one RGB per image.
Image ssimColours(const CollectionAlignment& al) {
    Image badness(int(al.ssim.size()), 1, 1);
    for (size_t i = 0; i < al.ssim.size(); ++i) badness.at(int(i), 0, 0) = float(1.0 - al.ssim[i]);
    return falseColor(badness.view(), 0.0, 1.0, 1);
}

}  // namespace

Image alignmentSheet(const std::vector<Image>& canvases, const CollectionAlignment& al, int groups,
                     int threads) {
    APPEAR_CHECK_EQ(canvases.size(), al.ssim.size());  // one canvas per aligned image
    std::vector<Image> warped;
    for (size_t i = 0; i < canvases.size(); ++i) {
        warped.push_back(
            warpByFlow(canvases[size_t(al.graph.reference)].view(), al.forward[i], threads));
        warped.push_back(warpByFlow(canvases[i].view(), al.backward[i], threads));
    }
    const Image colours = ssimColours(al);
    std::vector<SheetTile> tiles;
    for (size_t i = 0; i < canvases.size(); ++i) {
        const float* c = colours.pixel(int(i), 0);
        tiles.push_back({canvases[i].view(), std::nullopt});
        tiles.push_back({warped[2 * i].view(), std::nullopt});
        tiles.push_back({warped[2 * i + 1].view(), std::array<float, 3>{c[0], c[1], c[2]}});
    }
    return contactSheet(tiles, 3 * groups);
}

Image alignmentGraphPicture(const std::vector<Image>& canvases, const CollectionAlignment& al,
                            int thumb, int threads) {
    const AlignmentGraph& g = al.graph;
    const int n = g.size();
    if (n == 0 || int(canvases.size()) != n) return Image();
    constexpr int frame = 4, gapX = 24, gapY = 56;
    const int cell = thumb + 2 * frame;
    // Rows by hops to the reference; within a row, children follow their parents' order.
    std::vector<int> depth(static_cast<size_t>(n));
    int rows = 0;
    for (int i = 0; i < n; ++i)
        rows = std::max(rows, depth[size_t(i)] = int(g.pathToReference(i).size()) - 1);
    ++rows;
    std::vector<std::vector<int>> row(static_cast<size_t>(rows));
    std::vector<int> slot(static_cast<size_t>(n), 0);
    row[0] = {g.reference};
    for (int d = 1; d < rows; ++d) {
        for (int i = 0; i < n; ++i)
            if (depth[size_t(i)] == d) row[size_t(d)].push_back(i);
        std::stable_sort(row[size_t(d)].begin(), row[size_t(d)].end(), [&](int a, int b) {
            return slot[size_t(g.parent[size_t(a)])] < slot[size_t(g.parent[size_t(b)])];
        });
        for (size_t k = 0; k < row[size_t(d)].size(); ++k) slot[size_t(row[size_t(d)][k])] = int(k);
    }
    // A wide row (a star-shaped graph) wraps onto lines of at most kPerLine images.
    constexpr size_t kPerLine = 10;
    std::vector<std::vector<int>> lines;
    for (const auto& r : row)
        for (size_t k = 0; k < r.size(); k += kPerLine)
            lines.emplace_back(r.begin() + long(k),
                               r.begin() + long(std::min(r.size(), k + kPerLine)));
    size_t widest = 1;
    for (const auto& l : lines) widest = std::max(widest, l.size());
    const int nLines = int(lines.size());
    const int width = int(widest) * cell + (int(widest) + 1) * gapX,
              height = nLines * cell + (nLines + 1) * gapY;
    // Cell corners, each line centred.
    std::vector<Point2> corner(static_cast<size_t>(n));
    for (int d = 0; d < nLines; ++d) {
        const auto& r = lines[size_t(d)];
        const double span = double(r.size()) * cell + double(r.size() - 1) * gapX,
                     x0 = (width - span) / 2;
        for (size_t k = 0; k < r.size(); ++k)
            corner[size_t(r[k])] = {x0 + double(k) * (cell + gapX),
                                    double(gapY + d * (cell + gapY))};
    }
    Image out(width, height, 4, 0.0f);
    double maxEdge = 0;
    for (int i = 0; i < n; ++i)
        if (i != g.reference)
            maxEdge = std::max(maxEdge, g.edge[size_t(i)][size_t(g.parent[size_t(i)])]);
    const float line[4] = {0.25f, 0.25f, 0.25f, 1.0f};
    for (int i = 0; i < n; ++i) {
        if (i == g.reference) continue;
        const Point2 a = corner[size_t(i)], b = corner[size_t(g.parent[size_t(i)])];
        const Point2 ends[2] = {{a.x + cell / 2.0, a.y}, {b.x + cell / 2.0, b.y + cell}};
        const double closeness =
            maxEdge > 0 ? 1.0 - g.edge[size_t(i)][size_t(g.parent[size_t(i)])] / maxEdge : 1.0;
        drawPolyline(out.view(), ends, 2.0 + 6.0 * closeness, line);
    }
    const Image colours = ssimColours(al);
    for (int i = 0; i < n; ++i) {
        const Image t = resize(asRgba(canvases[size_t(i)].view()).view(), thumb, thumb, threads);
        const int cx = int(corner[size_t(i)].x), cy = int(corner[size_t(i)].y);
        const float fade = al.kept[size_t(i)] ? 1.0f : 0.35f;
        // The frame in the image's SSIM colour, the thumbnail over white inside it.
        const float* c = colours.pixel(i, 0);
        const float frameColour[4] = {c[0], c[1], c[2], fade}, white[3] = {1, 1, 1};
        fillRect(out.view(), cx, cy, cell, cell, frameColour);
        pasteRgba(out.view(), flattenOver(t.view(), white, fade).view(), cx + frame, cy + frame);
    }
    return out;
}

}  // namespace appear
