#include "render/coverage.hpp"

#include <algorithm>
#include <cmath>

namespace kyvadlo::render {

bool overlaps(const rect& a, const rect& b) {
    return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

namespace {
bool inside(const point& p, const rect& r) { return p.x >= r.x && p.x <= r.x + r.w && p.y >= r.y && p.y <= r.y + r.h; }
}  // namespace

coverage covered(const rect& box, const page_marks& marks) {
    coverage c;
    c.samples = std::size_t(std::count_if(marks.samples.begin(), marks.samples.end(), [&](const point& p) { return inside(p, box); }));
    c.texts = std::size_t(std::count_if(marks.texts.begin(), marks.texts.end(), [&](const rect& t) { return overlaps(t, box); }));
    return c;
}

std::size_t least_covered(const std::vector<rect>& candidates, const page_marks& marks) {
    std::size_t best = 0;
    coverage least;
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        const coverage c = covered(candidates[i], marks);
        if (i == 0 || c.texts < least.texts || (c.texts == least.texts && c.samples < least.samples)) {
            best = i;
            least = c;
        }
    }
    return best;
}

void add_samples(const std::vector<point>& pl, const rect& clip, std::vector<point>& out) {
    // A point at every whole pt of arc length from each piece's start: a dense polyline and a
    // sparse one of the same path give the same samples, about one a pt.
    bool open = false;
    point last{};
    double left = 0;  // arc length to the next sample
    for (const point& p : pl) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
            open = false;
            continue;
        }
        if (!open) {
            if (inside(p, clip)) out.push_back(p);
            open = true;
            last = p;
            left = 1;
            continue;
        }
        const double len = std::hypot(p.x - last.x, p.y - last.y);
        // A jump far off the page (a wrap, a point out of range) is not sampled along.
        if (!(len < 1e5)) {
            left = 1;
            last = p;
            continue;
        }
        for (double d = left; d <= len; d += 1) {
            const point q{last.x + (p.x - last.x) * d / len, last.y + (p.y - last.y) * d / len};
            if (inside(q, clip)) out.push_back(q);
            left = d + 1;
        }
        left -= len;
        last = p;
    }
}

}  // namespace kyvadlo::render
