#include "permutohedral.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include <appear/util/check.h>
#include <appear/util/parallel.h>

namespace appear::detail {

namespace {

using Key = std::array<int32_t, PermutohedralLattice::kMaxDims>;

// Open-addressing hash from lattice keys (d coordinates; the (d+1)-th is minus their sum) to
// dense vertex indices.
class VertexTable {
  public:
    explicit VertexTable(int d, size_t expected) : m_d(d) { rehash(nextPow2(2 * expected + 16)); }

    // The vertex index of key, inserting it if absent.
    int32_t findOrInsert(const int32_t* key) {
        if (2 * (m_count + 1) > m_slots.size()) rehash(2 * m_slots.size());
        const size_t s = probe(key);
        if (m_slots[s] >= 0) return m_slots[s];
        m_slots[s] = int32_t(m_count);
        m_keys.insert(m_keys.end(), key, key + m_d);
        return int32_t(m_count++);
    }

    // The vertex index of key, or -1. Thread-safe once inserts are done.
    int32_t find(const int32_t* key) const { return m_slots[probe(key)]; }

    size_t size() const { return m_count; }
    const int32_t* key(size_t v) const { return &m_keys[v * size_t(m_d)]; }

  private:
    static size_t nextPow2(size_t n) {
        size_t p = 1;
        while (p < n) p <<= 1;
        return p;
    }
    // Keys are small and all congruent modulo d + 1, so a weak mix leaves the low bits (the
    // slot) structured and the probes long: combine with a 64-bit multiplier and finish with the
    // splitmix64 finaliser, which spreads every input bit over the low bits.
    size_t hash(const int32_t* key) const {
        uint64_t h = 0x9e3779b97f4a7c15ull;
        for (int i = 0; i < m_d; ++i)
            h = (h ^ uint64_t(uint32_t(key[i]))) * 0x100000001b3ull + 0x9e3779b97f4a7c15ull;
        h ^= h >> 30;
        h *= 0xbf58476d1ce4e5b9ull;
        h ^= h >> 27;
        h *= 0x94d049bb133111ebull;
        h ^= h >> 31;
        return size_t(h);
    }
    // The slot holding key, or the empty slot where it would go (linear probing).
    size_t probe(const int32_t* key) const {
        size_t s = hash(key) & (m_slots.size() - 1);
        for (;;) {
            const int32_t v = m_slots[s];
            if (v < 0 || std::memcmp(&m_keys[size_t(v) * size_t(m_d)], key,
                                     sizeof(int32_t) * size_t(m_d)) == 0)
                return s;
            s = (s + 1) & (m_slots.size() - 1);
        }
    }
    void rehash(size_t slots) {
        m_slots.assign(slots, -1);
        for (size_t v = 0; v < m_count; ++v) {
            size_t s = hash(key(v)) & (slots - 1);
            while (m_slots[s] >= 0) s = (s + 1) & (slots - 1);
            m_slots[s] = int32_t(v);
        }
    }

    int m_d;
    size_t m_count = 0;
    std::vector<int32_t> m_slots;
    std::vector<int32_t> m_keys;
};

// The d+1 enclosing simplex vertices of one elevated point and its barycentric weights.
struct Simplex {
    std::array<Key, PermutohedralLattice::kMaxDims + 1> keys;
    std::array<float, PermutohedralLattice::kMaxDims + 2> weights;
};

void enclosingSimplex(const float* pos, int d, const float* scale, Simplex& out) {
    const int d1 = d + 1;
    float elevated[PermutohedralLattice::kMaxDims + 1];
    int greedy[PermutohedralLattice::kMaxDims + 1];
    int rank[PermutohedralLattice::kMaxDims + 1];
    // Elevate onto the hyperplane x . 1 = 0 of R^(d+1).
    float sum = 0;
    for (int i = d; i > 0; --i) {
        const float cf = pos[i - 1] * scale[i - 1];
        elevated[i] = sum - float(i) * cf;
        sum += cf;
    }
    elevated[0] = sum;
    // Nearest remainder-0 lattice point, then its coordinate ranks.
    int coordSum = 0;
    for (int i = 0; i <= d; ++i) {
        const float v = elevated[i] / float(d1);
        const int up = int(std::ceil(v)) * d1;
        const int down = int(std::floor(v)) * d1;
        greedy[i] = (float(up) - elevated[i] < elevated[i] - float(down)) ? up : down;
        coordSum += greedy[i];
        rank[i] = 0;
    }
    coordSum /= d1;
    for (int i = 0; i < d; ++i)
        for (int j = i + 1; j <= d; ++j) {
            if (elevated[i] - float(greedy[i]) < elevated[j] - float(greedy[j]))
                ++rank[i];
            else
                ++rank[j];
        }
    // Move the point back onto the plane if the rounding left it off.
    if (coordSum > 0) {
        for (int i = 0; i <= d; ++i) {
            if (rank[i] >= d1 - coordSum) {
                greedy[i] -= d1;
                rank[i] += coordSum - d1;
            } else {
                rank[i] += coordSum;
            }
        }
    } else if (coordSum < 0) {
        for (int i = 0; i <= d; ++i) {
            if (rank[i] < -coordSum) {
                greedy[i] += d1;
                rank[i] += d1 + coordSum;
            } else {
                rank[i] += coordSum;
            }
        }
    }
    std::fill(out.weights.begin(), out.weights.end(), 0.0f);
    for (int i = 0; i <= d; ++i) {
        const float delta = (elevated[i] - float(greedy[i])) / float(d1);
        out.weights[size_t(d - rank[i])] += delta;
        out.weights[size_t(d + 1 - rank[i])] -= delta;
    }
    out.weights[0] += 1.0f + out.weights[size_t(d1)];
    for (int r = 0; r <= d; ++r) {
        Key& k = out.keys[size_t(r)];
        for (int i = 0; i < d; ++i) {
            // Canonical simplex vertex r: coordinate r, or r - (d+1) for the top ranks.
            const int canonical = rank[i] <= d - r ? r : r - d1;
            k[size_t(i)] = int32_t(greedy[i] + canonical);
        }
    }
}

}  // namespace

void PermutohedralLattice::filter(const float* positions, int d, const float* values, int vd,
                                  int64_t n, float* out, int nthreads) {
    APPEAR_CHECK(d >= 1 && d <= kMaxDims);
    const int d1 = d + 1;
    const int stride = vd + 1;  // values plus the homogeneous weight
    float scale[kMaxDims];
    // Scales each axis so the lattice blur below has unit variance along it (Adams et al. §3).
    const float invStd = std::sqrt(2.0f / 3.0f) * float(d1);
    for (int i = 0; i < d; ++i) scale[i] = invStd / std::sqrt(float((i + 1) * (i + 2)));

    // Simplices in parallel over chunks (bounded memory), vertex ids serially (the table grows).
    constexpr int64_t kChunk = 1 << 15;
    std::vector<Simplex> simplices(size_t(std::min<int64_t>(n, kChunk)));
    std::vector<float> weights(size_t(n) * size_t(d1));
    std::vector<int32_t> vertexOf(size_t(n) * size_t(d1));
    VertexTable table(d, size_t(n) / 4 + 64);
    for (int64_t c0 = 0; c0 < n; c0 += kChunk) {
        const int64_t c1 = std::min(n, c0 + kChunk);
        parallelForRange(
            c0, c1,
            [&](int64_t b, int64_t e) {
                for (int64_t i = b; i < e; ++i)
                    enclosingSimplex(positions + i * d, d, scale, simplices[size_t(i - c0)]);
            },
            nthreads, 1024);
        for (int64_t i = c0; i < c1; ++i) {
            const Simplex& s = simplices[size_t(i - c0)];
            for (int r = 0; r < d1; ++r) {
                const size_t k = size_t(i) * size_t(d1) + size_t(r);
                vertexOf[k] = table.findOrInsert(s.keys[size_t(r)].data());
                weights[k] = s.weights[size_t(r)];
            }
        }
    }

    // Splat.
    const size_t m = table.size();
    std::vector<float> lattice(m * size_t(stride), 0.0f);
    for (int64_t i = 0; i < n; ++i) {
        const float* v = values + i * vd;
        for (int r = 0; r < d1; ++r) {
            const float w = weights[size_t(i) * size_t(d1) + size_t(r)];
            float* dst =
                &lattice[size_t(vertexOf[size_t(i) * size_t(d1) + size_t(r)]) * size_t(stride)];
            for (int c = 0; c < vd; ++c) dst[c] += w * v[c];
            dst[vd] += w;
        }
    }

    // Blur with [1 2 1] / 4 along each of the d+1 lattice directions.
    std::vector<float> next(lattice.size());
    for (int axis = 0; axis <= d; ++axis) {
        parallelForRange(
            0, int64_t(m),
            [&](int64_t b, int64_t e) {
                int32_t n1[kMaxDims], n2[kMaxDims];
                for (int64_t v = b; v < e; ++v) {
                    const int32_t* k = table.key(size_t(v));
                    for (int i = 0; i < d; ++i) {
                        n1[i] = int32_t(k[i] - 1);
                        n2[i] = int32_t(k[i] + 1);
                    }
                    if (axis < d) {
                        n1[axis] = int32_t(k[axis] + d);
                        n2[axis] = int32_t(k[axis] - d);
                    }
                    const int32_t a = table.find(n1), c = table.find(n2);
                    const float* self = &lattice[size_t(v) * size_t(stride)];
                    float* dst = &next[size_t(v) * size_t(stride)];
                    for (int j = 0; j < stride; ++j) {
                        const float left =
                            a >= 0 ? lattice[size_t(a) * size_t(stride) + size_t(j)] : 0.0f;
                        const float right =
                            c >= 0 ? lattice[size_t(c) * size_t(stride) + size_t(j)] : 0.0f;
                        dst[j] = 0.5f * self[j] + 0.25f * (left + right);
                    }
                }
            },
            nthreads, 2048);
        lattice.swap(next);
    }

    // Slice: barycentric interpolation, then normalise by the homogeneous weight.
    parallelForRange(
        0, n,
        [&](int64_t b, int64_t e) {
            std::vector<float> acc(static_cast<size_t>(stride));
            for (int64_t i = b; i < e; ++i) {
                std::fill(acc.begin(), acc.end(), 0.0f);
                for (int r = 0; r < d1; ++r) {
                    const float w = weights[size_t(i) * size_t(d1) + size_t(r)];
                    const float* src =
                        &lattice[size_t(vertexOf[size_t(i) * size_t(d1) + size_t(r)]) *
                                 size_t(stride)];
                    for (int j = 0; j < stride; ++j) acc[size_t(j)] += w * src[j];
                }
                // The point's own splat keeps the weight positive; the guard covers underflow.
                const float norm = acc[size_t(vd)] > 1e-20f ? 1.0f / acc[size_t(vd)] : 0.0f;
                for (int c = 0; c < vd; ++c) out[i * vd + c] = acc[size_t(c)] * norm;
            }
        },
        nthreads, 4096);
}

}  // namespace appear::detail
