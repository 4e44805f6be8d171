#include <appear/image/grid_cut.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/boykov_kolmogorov_max_flow.hpp>
#include <cmath>

#include <appear/util/error.h>

namespace appear {
namespace {

using Traits = boost::adjacency_list_traits<boost::vecS, boost::vecS, boost::directedS>;
struct VertexData {
    boost::default_color_type colour = boost::white_color;
    double distance = 0;
    Traits::edge_descriptor predecessor;
};
struct EdgeData {
    double capacity = 0, residual = 0;
    Traits::edge_descriptor reverse;
};
using BoostGraph =
    boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS, VertexData, EdgeData>;
using Edge = Traits::edge_descriptor;

bool validWeight(double w) {
    return std::isfinite(w) && w >= 0;
}

void checkArray(const std::vector<double>& v, size_t n, const char* what) {
    if (v.size() != n)
        throw InputError(std::string("grid cut: the ") + what + " differ in size from the grid");
    for (double w : v)
        if (!validWeight(w))
            throw InputError(std::string("grid cut: ") + what + " must be finite and >= 0");
}

}  // namespace

struct GridCut::Graph {
    BoostGraph g;
    size_t source = 0, sink = 0;
    std::vector<Edge> fromSource, toSink;  // per pixel, the terminal arcs solve() sets

    explicit Graph(size_t vertices) : g(vertices) {}

    // An arc a -> b of capacity ab and its reverse b -> a of capacity ba, each the other's
    // reverse (the max-flow needs every arc paired).
    Edge addArcPair(size_t a, size_t b, double ab, double ba) {
        const Edge forward = boost::add_edge(a, b, g).first;
        const Edge backward = boost::add_edge(b, a, g).first;
        g[forward].capacity = ab;
        g[backward].capacity = ba;
        g[forward].reverse = backward;
        g[backward].reverse = forward;
        return forward;
    }
};

GridCut::GridCut(const GridCutWeights& p) {
    if (p.width < 1 || p.height < 1) throw InputError("grid cut: the grid is empty");
    const int w = p.width, h = p.height;
    m_pixels = size_t(w) * size_t(h);
    for (const auto* v : {&p.right, &p.down, &p.downRight, &p.downLeft})
        checkArray(*v, m_pixels, "edge weights");
    m_graph = std::make_unique<Graph>(m_pixels + 2);
    Graph& g = *m_graph;
    g.source = m_pixels, g.sink = m_pixels + 1;
    g.fromSource.resize(m_pixels);
    g.toSink.resize(m_pixels);
    double total = 1;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const size_t i = size_t(y) * size_t(w) + size_t(x);
            // Cutting source -> i puts i on the sink side (background) and costs its background
            // cost; cutting i -> sink puts it on the source side (foreground).
            g.fromSource[i] = g.addArcPair(g.source, i, 0, 0);
            g.toSink[i] = g.addArcPair(i, g.sink, 0, 0);
            auto link = [&](int dx, int dy, double weight) {
                const int xx = x + dx, yy = y + dy;
                if (xx < 0 || xx >= w || yy >= h || weight <= 0) return;
                g.addArcPair(i, size_t(yy) * size_t(w) + size_t(xx), weight, weight);
                total += weight;
            };
            link(1, 0, p.right[i]);
            link(0, 1, p.down[i]);
            link(1, 1, p.downRight[i]);
            link(-1, 1, p.downLeft[i]);
        }
    // Twice the sum of every edge: cutting all of them is cheaper than paying it once.
    m_hardCost = 2 * total;
}

GridCut::~GridCut() = default;

std::vector<uint8_t> GridCut::solve(const std::vector<double>& costForeground,
                                    const std::vector<double>& costBackground) {
    checkArray(costForeground, m_pixels, "foreground costs");
    checkArray(costBackground, m_pixels, "background costs");
    BoostGraph& g = m_graph->g;
    for (size_t i = 0; i < m_pixels; ++i) {
        g[m_graph->fromSource[i]].capacity = costBackground[i];
        g[m_graph->toSink[i]].capacity = costForeground[i];
    }
    // The max-flow starts every residual from its capacity, so the graph serves every call.
    boost::boykov_kolmogorov_max_flow(
        g, boost::get(&EdgeData::capacity, g), boost::get(&EdgeData::residual, g),
        boost::get(&EdgeData::reverse, g), boost::get(&VertexData::predecessor, g),
        boost::get(&VertexData::colour, g), boost::get(&VertexData::distance, g),
        boost::get(boost::vertex_index, g), m_graph->source, m_graph->sink);
    // The search tree grown from the source is coloured black: those pixels are foreground.
    std::vector<uint8_t> label(m_pixels);
    for (size_t i = 0; i < m_pixels; ++i) label[i] = g[i].colour == boost::black_color ? 1 : 0;
    return label;
}

}  // namespace appear
