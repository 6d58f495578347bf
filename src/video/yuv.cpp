#include "video/yuv.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define KYVADLO_HAVE_AVX2_PATH 1
#endif

namespace kyvadlo::video {

namespace {

// BT.709, limited range, coefficients scaled by 2^15:
//   Y  = 16  + 219/255 (Kr R + Kg G + Kb B)
//   Cb = 128 + 224/255 (B - Y') / 1.8556,  Cr = 128 + 224/255 (R - Y') / 1.5748
// The chroma rows sum to 0, so greys have Cb = Cr = 128 exactly; white gives Y = 235.
constexpr int yr = 5983, yg = 20127, yb = 2032;
constexpr int ur = -3298, ug = -11094, ub = 14392;
constexpr int vr = 14392, vg = -13072, vb = -1320;

inline std::uint8_t luma(std::uint32_t p) {
    const int b = int(p & 255), g = int((p >> 8) & 255), r = int((p >> 16) & 255);
    return std::uint8_t(16 + ((yb * b + yr * r + yg * g + 16384) >> 15));
}

// Columns [i0, w) of one row pair, one pixel at a time.
void rows_portable(const std::uint32_t* r0, const std::uint32_t* r1, int i0, int w, std::uint8_t* y0, std::uint8_t* y1,
                   std::uint8_t* u, std::uint8_t* v) {
    for (int i = i0; i < w; ++i) {
        y0[i] = luma(r0[i]);
        y1[i] = luma(r1[i]);
    }
    for (int i = i0 / 2; i < w / 2; ++i) {
        int b = 0, g = 0, r = 0;
        for (const std::uint32_t p : {r0[2 * i], r0[2 * i + 1], r1[2 * i], r1[2 * i + 1]}) {
            b += int(p & 255);
            g += int((p >> 8) & 255);
            r += int((p >> 16) & 255);
        }
        // The sums are 4x the block's mean: one shift of 17 = 15 + 2 takes both out.
        u[i] = std::uint8_t(128 + ((ub * b + ur * r + ug * g + 65536) >> 17));
        v[i] = std::uint8_t(128 + ((vb * b + vr * r + vg * g + 65536) >> 17));
    }
}

#ifdef KYVADLO_HAVE_AVX2_PATH
#define KYVADLO_AVX2 __attribute__((target("avx2"), always_inline)) inline

// Eight pixels' luma from their (B, R) and (G, A) 16-bit pairs: vpmaddwd multiplies and sums
// each pair in 32 bits, the same integers as luma() in another order.
KYVADLO_AVX2 __m256i luma8(__m256i br, __m256i ga) {
    const __m256i s = _mm256_add_epi32(_mm256_madd_epi16(br, _mm256_set1_epi32((yr << 16) | yb)),
                                       _mm256_madd_epi16(ga, _mm256_set1_epi32(yg)));
    return _mm256_add_epi32(_mm256_srai_epi32(_mm256_add_epi32(s, _mm256_set1_epi32(16384)), 15), _mm256_set1_epi32(16));
}

// Bytes 0..31 in order from two packs of four 8-lane vectors (packs work within 128-bit lanes).
KYVADLO_AVX2 __m256i in_order(__m256i packed) { return _mm256_permutevar8x32_epi32(packed, _mm256_setr_epi32(0, 4, 1, 5, 2, 6, 3, 7)); }

KYVADLO_AVX2 void luma32(const __m256i br[4], const __m256i ga[4], std::uint8_t* out) {
    const __m256i a = _mm256_packs_epi32(luma8(br[0], ga[0]), luma8(br[1], ga[1]));
    const __m256i b = _mm256_packs_epi32(luma8(br[2], ga[2]), luma8(br[3], ga[3]));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out), in_order(_mm256_packus_epi16(a, b)));
}

// 16 chroma samples from the row pair's summed (B, R) and (G, A) of 32 columns.
KYVADLO_AVX2 void chroma16(const __m256i br[4], const __m256i ga[4], __m256i k_br, __m256i k_g, std::uint8_t* out) {
    __m256i px[4];
    for (int q = 0; q < 4; ++q) px[q] = _mm256_add_epi32(_mm256_madd_epi16(br[q], k_br), _mm256_madd_epi16(ga[q], k_g));
    // Neighbouring columns summed: [A01 A23 B01 B23 | A45 A67 B45 B67], reordered to [A.. | B..].
    const __m256i round = _mm256_set1_epi32(65536), off = _mm256_set1_epi32(128);
    __m256i h0 = _mm256_permute4x64_epi64(_mm256_hadd_epi32(px[0], px[1]), 0xD8);
    __m256i h1 = _mm256_permute4x64_epi64(_mm256_hadd_epi32(px[2], px[3]), 0xD8);
    h0 = _mm256_add_epi32(_mm256_srai_epi32(_mm256_add_epi32(h0, round), 17), off);
    h1 = _mm256_add_epi32(_mm256_srai_epi32(_mm256_add_epi32(h1, round), 17), off);
    const __m256i w16 = _mm256_packs_epi32(h0, h1);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out), _mm256_castsi256_si128(in_order(_mm256_packus_epi16(w16, w16))));
}

// Whole groups of 32 columns of a row pair; returns the first column left to do.
__attribute__((target("avx2"))) int rows_avx2(const std::uint32_t* r0, const std::uint32_t* r1, int w, std::uint8_t* y0,
                                              std::uint8_t* y1, std::uint8_t* u, std::uint8_t* v) {
    const __m256i low = _mm256_set1_epi32(0x00FF00FF);
    const __m256i ku_br = _mm256_set1_epi32(int(unsigned(ur) << 16) | ub), ku_g = _mm256_set1_epi32(ug & 0xFFFF);
    const __m256i kv_br = _mm256_set1_epi32((vr << 16) | (vb & 0xFFFF)), kv_g = _mm256_set1_epi32(vg & 0xFFFF);
    int i = 0;
    for (; i + 32 <= w; i += 32) {
        __m256i br0[4], ga0[4], br1[4], ga1[4], br[4], ga[4];
        for (int q = 0; q < 4; ++q) {
            const __m256i p0 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(r0 + i + 8 * q));
            const __m256i p1 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(r1 + i + 8 * q));
            br0[q] = _mm256_and_si256(p0, low);
            ga0[q] = _mm256_and_si256(_mm256_srli_epi32(p0, 8), low);
            br1[q] = _mm256_and_si256(p1, low);
            ga1[q] = _mm256_and_si256(_mm256_srli_epi32(p1, 8), low);
            br[q] = _mm256_add_epi16(br0[q], br1[q]);
            ga[q] = _mm256_add_epi16(ga0[q], ga1[q]);
        }
        luma32(br0, ga0, y0 + i);
        luma32(br1, ga1, y1 + i);
        chroma16(br, ga, ku_br, ku_g, u + i / 2);
        chroma16(br, ga, kv_br, kv_g, v + i / 2);
    }
    return i;
}
#endif

// Rows [j0, j1) and columns [i0, i1) of the frame, all even.
void convert_box(const std::uint8_t* bgra, int stride, int w, int j0, int j1, int i0, int i1, yuv_frame& out, bool vector_path) {
    for (int j = j0 / 2; j < j1 / 2; ++j) {
        // Rows as 32-bit pixels (Cairo's strides are multiples of 4), from column i0.
        const auto* r0 = reinterpret_cast<const std::uint32_t*>(bgra + std::size_t(2 * j) * std::size_t(stride)) + i0;
        const auto* r1 = reinterpret_cast<const std::uint32_t*>(bgra + std::size_t(2 * j + 1) * std::size_t(stride)) + i0;
        std::uint8_t* y0 = out.y.data() + std::size_t(2 * j) * std::size_t(w) + i0;
        std::uint8_t* u = out.u.data() + std::size_t(j) * std::size_t(w / 2) + i0 / 2;
        std::uint8_t* v = out.v.data() + std::size_t(j) * std::size_t(w / 2) + i0 / 2;
        int done = 0;
#ifdef KYVADLO_HAVE_AVX2_PATH
        if (vector_path) done = rows_avx2(r0, r1, i1 - i0, y0, y0 + w, u, v);
#else
        (void)vector_path;
#endif
        rows_portable(r0, r1, done, i1 - i0, y0, y0 + w, u, v);
    }
}

void convert(const std::uint8_t* bgra, int stride, int w, int h, yuv_frame& out, bool vector_path) {
    out.width = w;
    out.height = h;
    out.y.resize(std::size_t(w) * std::size_t(h));
    out.u.resize(std::size_t(w / 2) * std::size_t(h / 2));
    out.v.resize(out.u.size());
    convert_box(bgra, stride, w, 0, h, 0, w, out, vector_path);
}

bool cpu_has_avx2() {
#ifdef KYVADLO_HAVE_AVX2_PATH
    static const bool has = __builtin_cpu_supports("avx2");
    return has;
#else
    return false;
#endif
}

}  // namespace

void bgra_to_yuv420(const std::uint8_t* bgra, int stride, int w, int h, yuv_frame& out) {
    convert(bgra, stride, w, h, out, cpu_has_avx2());
}

void bgra_to_yuv420_boxes(const std::uint8_t* bgra, int stride, int w, int h, const std::vector<pixel_box>& boxes, yuv_frame& out) {
    if (out.width != w || out.height != h || out.y.size() != std::size_t(w) * std::size_t(h))
        throw std::logic_error("bgra_to_yuv420_boxes: the frame is not of this size");
    for (const auto& b : boxes) {
        // Even corners: chroma is the mean of 2x2 blocks.
        const int x0 = std::max(0, b.x0 & ~1), y0 = std::max(0, b.y0 & ~1);
        const int x1 = std::min(w & ~1, (b.x1 + 1) & ~1), y1 = std::min(h & ~1, (b.y1 + 1) & ~1);
        if (x1 > x0 && y1 > y0) convert_box(bgra, stride, w, y0, y1, x0, x1, out, cpu_has_avx2());
    }
}

void bgra_to_yuv420_portable(const std::uint8_t* bgra, int stride, int w, int h, yuv_frame& out) {
    convert(bgra, stride, w, h, out, false);
}

}  // namespace kyvadlo::video
