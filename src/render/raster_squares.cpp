#include "render/raster_squares.hpp"

#include "render/pixel_over.hpp"

// SSE2 is x86-64's baseline; elsewhere (aarch64, ...) small squares take the general path, which
// gives the same bytes.
#if defined(__SSE2__)
#include <emmintrin.h>
#define KYVADLO_SSE2_SQUARES 1
#endif

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace kyvadlo::render {

namespace {


// floor and ceil of x >= 0 (clipped to the surface) by truncation: floor and ceil are calls into
// libm on x86-64's baseline, twice a square each.
inline int floor_pos(double x) { return int(x); }
inline int ceil_pos(double x) {
    const int i = int(x);
    return i + (double(i) < x);
}

// Squares up to this many pixels wide keep their column coverage on the stack.
constexpr int small = 16;

#ifdef KYVADLO_SSE2_SQUARES
// A square of up to three pixels each way (the cloud's, 1.3 px at 1080p) from its top left pixel
// (i0, j0) at `px`: three rows of four pixels, those it does not reach at coverage 0, all in
// SSE2 (x86-64's baseline) with no branch on the square's size. Every step is the general
// path's (overlap, alpha times it, times the row's, plus a half, truncated; blend2 channel by
// channel in 16-bit lanes), so the bytes are the same; a pixel at coverage 0 comes out as it went
// in (d 255 + 128, divided by 255 rounded, is d), so the four are read and written whole.
inline void small_square(std::uint8_t* px, int stride, int i0, int j0, double x0, double x1, double y0, double y1, double alpha,
                         __m128i src) {
    const __m128d zero_d = _mm_setzero_pd(), one = _mm_set1_pd(1.0);
    auto overlaps = [&](double a0, double a1, __m128d at) {  // pixel_overlap() of the two pixels at `at`
        return _mm_max_pd(zero_d, _mm_sub_pd(_mm_min_pd(_mm_set1_pd(a1), _mm_add_pd(at, one)), _mm_max_pd(_mm_set1_pd(a0), at)));
    };
    const double fi = i0, fj = j0;
    const __m128d cx01 = _mm_mul_pd(_mm_set1_pd(alpha), overlaps(x0, x1, _mm_set_pd(fi + 1, fi)));
    const __m128d cx23 = _mm_mul_pd(_mm_set1_pd(alpha), overlaps(x0, x1, _mm_set_pd(fi + 3, fi + 2)));
    alignas(16) double cy[4];
    _mm_store_pd(cy, overlaps(y0, y1, _mm_set_pd(fj + 1, fj)));
    _mm_store_pd(cy + 2, overlaps(y0, y1, _mm_set_pd(fj + 3, fj + 2)));
    const __m128i zero = _mm_setzero_si128(), c255 = _mm_set1_epi16(255), c128 = _mm_set1_epi16(0x80);
    const __m128d half = _mm_set1_pd(0.5);
    auto blend = [&](__m128i d, __m128i a) {  // d keep + s a, divided by 255 rounded, lane by lane
        const __m128i keep = _mm_sub_epi16(c255, a);
        const __m128i t = _mm_add_epi16(_mm_add_epi16(_mm_mullo_epi16(d, keep), _mm_mullo_epi16(src, a)), c128);
        return _mm_srli_epi16(_mm_add_epi16(t, _mm_srli_epi16(t, 8)), 8);
    };
    for (int r = 0; r < 3; ++r, px += stride) {
        const __m128d row = _mm_set1_pd(cy[r]);
        const __m128i a01 = _mm_cvttpd_epi32(_mm_add_pd(_mm_mul_pd(cx01, row), half));
        const __m128i a23 = _mm_cvttpd_epi32(_mm_add_pd(_mm_mul_pd(cx23, row), half));
        const __m128i a16 = _mm_packs_epi32(_mm_unpacklo_epi64(a01, a23), zero);  // a0..a3 in 16-bit lanes
        const __m128i pairs = _mm_unpacklo_epi16(a16, a16);                       // a0 a0 a1 a1 a2 a2 a3 a3
        const __m128i d = _mm_loadu_si128(reinterpret_cast<const __m128i*>(px));
        const __m128i lo = blend(_mm_unpacklo_epi8(d, zero), _mm_unpacklo_epi32(pairs, pairs));
        const __m128i hi = blend(_mm_unpackhi_epi8(d, zero), _mm_unpackhi_epi32(pairs, pairs));
        _mm_storeu_si128(reinterpret_cast<__m128i*>(px), _mm_packus_epi16(lo, hi));
    }
}
#endif

// `simd`: small squares through small_square where the build has it.
bool draw_squares(cairo_t* cr, const std::vector<point>& centres, double size, color c, const rect& clip, tile_damage* damage,
                  bool simd) {
    cairo_matrix_t m;
    cairo_surface_t* s = direct_target(cr, m);
    if (!s) return false;

    const int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
    const int stride = cairo_image_surface_get_stride(s);
    // The clip in device pixels, within the surface.
    const double cx0 = std::max(0.0, m.xx * clip.x + m.x0), cx1 = std::min(double(w), m.xx * (clip.x + clip.w) + m.x0);
    const double cy0 = std::max(0.0, m.yy * clip.y + m.y0), cy1 = std::min(double(h), m.yy * (clip.y + clip.h) + m.y0);
    const double hx = 0.5 * size * m.xx, hy = 0.5 * size * m.yy;
    const double alpha = 255.0 * std::clamp(c.a, 0.0, 1.0);
    const std::uint32_t r8 = std::uint32_t(std::lround(255 * std::clamp(c.r, 0.0, 1.0)));
    const std::uint32_t g8 = std::uint32_t(std::lround(255 * std::clamp(c.g, 0.0, 1.0)));
    const std::uint32_t b8 = std::uint32_t(std::lround(255 * std::clamp(c.b, 0.0, 1.0)));
    const lane_color src{(r8 << 16) | b8, (255u << 16) | g8};  // the colour, opaque
#ifdef KYVADLO_SSE2_SQUARES
    // The same, one 16-bit lane a channel (B, G, R, A in memory order), for two pixels.
    const auto sb = short(b8), sg = short(g8), sr = short(r8), sa = short(255);
    const __m128i src4 = _mm_set_epi16(sa, sr, sg, sb, sa, sr, sg, sb);
#else
    simd = false;
#endif

    cairo_surface_flush(s);
    std::uint8_t* data = cairo_image_surface_get_data(s);
    int dx0 = w, dy0 = h, dx1 = 0, dy1 = 0;  // what was touched
    std::vector<double> wide;
    double narrow[small];
    for (const point& p : centres) {
        const double px = m.xx * p.x + m.x0, py = m.yy * p.y + m.y0;
        if (!(std::isfinite(px) && std::isfinite(py))) continue;
        const double x0 = std::max(cx0, px - hx), x1 = std::min(cx1, px + hx);
        const double y0 = std::max(cy0, py - hy), y1 = std::min(cy1, py + hy);
        if (!(x1 > x0 && y1 > y0)) continue;
        const int i0 = floor_pos(x0), i1 = ceil_pos(x1), j0 = floor_pos(y0), j1 = ceil_pos(y1);
        dx0 = std::min(dx0, i0);
        dy0 = std::min(dy0, j0);
        dx1 = std::max(dx1, i1);
        dy1 = std::max(dy1, j1);
#ifdef KYVADLO_SSE2_SQUARES
        if (simd && i1 - i0 <= 3 && j1 - j0 <= 3 && i0 + 4 <= w && j0 + 3 <= h) {
            // Squares of up to three pixels each way (the cloud's): always three rows of four,
            // the pixels they do not reach at coverage 0 - no branch on the square's own size.
            if (damage) damage->mark_small({i0, j0, i1, j1});
            small_square(data + std::size_t(j0) * std::size_t(stride) + std::size_t(4 * i0), stride, i0, j0, x0, x1, y0, y1, alpha, src4);
            continue;
        }
#endif
        if (damage) damage->mark({i0, j0, i1, j1});
        double* cover_x = narrow;
        if (i1 - i0 > small) {
            wide.resize(std::size_t(i1 - i0));
            cover_x = wide.data();
        }
        for (int i = i0; i < i1; ++i) cover_x[i - i0] = alpha * pixel_overlap(x0, x1, i);
        for (int j = j0; j < j1; ++j) {
            const double cy = pixel_overlap(y0, y1, j);
            auto* row = reinterpret_cast<std::uint32_t*>(data + std::size_t(j) * std::size_t(stride));
            for (int i = i0; i < i1; ++i) {
                const std::uint32_t a = std::uint32_t(cover_x[i - i0] * cy + 0.5);
                if (a == 0) continue;
                row[i] = over(row[i], src, a);
            }
        }
    }
    if (dx1 > dx0 && dy1 > dy0) cairo_surface_mark_dirty_rectangle(s, dx0, dy0, dx1 - dx0, dy1 - dy0);
    return true;
}

}  // namespace

bool raster_squares(cairo_t* cr, const std::vector<point>& centres, double size, color c, const rect& clip, tile_damage* damage) {
    return draw_squares(cr, centres, size, c, clip, damage, true);
}

bool raster_squares_portable(cairo_t* cr, const std::vector<point>& centres, double size, color c, const rect& clip,
                             tile_damage* damage) {
    return draw_squares(cr, centres, size, c, clip, damage, false);
}

}  // namespace kyvadlo::render
