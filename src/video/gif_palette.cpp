#include "video/gif_palette.hpp"

#include <algorithm>
#include <limits>

namespace kyvadlo::video {

colour_counts::colour_counts() : count_(std::size_t(1) << 24, 0) {}

void colour_counts::add(const std::uint8_t* rgba, std::size_t pixels) {
    for (std::size_t i = 0; i < pixels; ++i, rgba += 4) {
        auto& c = count_[std::size_t(rgba[0]) << 16 | std::size_t(rgba[1]) << 8 | rgba[2]];
        if (c != std::numeric_limits<std::uint32_t>::max()) ++c;
    }
}

namespace {

struct entry {
    std::uint32_t colour;
    double weight;
};

int channel(std::uint32_t c, int k) { return int(c >> (16 - 8 * k) & 0xff); }

struct box {
    std::size_t begin, end;  // into the entries
    double weight = 0;
    int longest = 0, range = 0;  // the channel of widest spread, and its spread
};

void measure(box& b, const std::vector<entry>& e) {
    int lo[3] = {255, 255, 255}, hi[3] = {0, 0, 0};
    b.weight = 0;
    for (std::size_t i = b.begin; i < b.end; ++i) {
        b.weight += e[i].weight;
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], channel(e[i].colour, k));
            hi[k] = std::max(hi[k], channel(e[i].colour, k));
        }
    }
    b.longest = 0;
    b.range = hi[0] - lo[0];
    for (int k = 1; k < 3; ++k)
        if (hi[k] - lo[k] > b.range) b.range = hi[k] - lo[k], b.longest = k;
}

}  // namespace

std::vector<rgb> colour_counts::median_cut(std::size_t size) const {
    std::vector<entry> e;
    for (std::size_t c = 0; c < count_.size(); ++c)
        if (count_[c]) e.push_back({std::uint32_t(c), double(count_[c])});
    std::vector<rgb> out;
    if (e.empty()) return out;
    std::vector<box> boxes{{0, e.size()}};
    measure(boxes[0], e);
    while (boxes.size() < size) {
        // The box of most pixels times spread: many pixels of one colour need no split, a few
        // of widely different colours (thin lines, text) do.
        std::size_t pick = boxes.size();
        double best = 0;
        for (std::size_t i = 0; i < boxes.size(); ++i) {
            const double score = boxes[i].weight * boxes[i].range;
            if (boxes[i].end - boxes[i].begin > 1 && score > best) best = score, pick = i;
        }
        if (pick == boxes.size()) break;
        box b = boxes[pick];
        const int k = b.longest;
        std::sort(e.begin() + long(b.begin), e.begin() + long(b.end), [k](const entry& x, const entry& y) {
            return channel(x.colour, k) != channel(y.colour, k) ? channel(x.colour, k) < channel(y.colour, k) : x.colour < y.colour;
        });
        // At the weighted median, never leaving either half empty.
        double acc = 0;
        std::size_t cut = b.begin + 1;
        for (std::size_t i = b.begin; i + 1 < b.end; ++i) {
            acc += e[i].weight;
            cut = i + 1;
            if (acc >= 0.5 * b.weight) break;
        }
        box lo{b.begin, cut}, hi{cut, b.end};
        measure(lo, e);
        measure(hi, e);
        boxes[pick] = lo;
        boxes.push_back(hi);
    }
    for (const auto& b : boxes) {
        double sum[3] = {0, 0, 0};
        std::size_t top = b.begin;
        for (std::size_t i = b.begin; i < b.end; ++i) {
            for (int k = 0; k < 3; ++k) sum[k] += e[i].weight * channel(e[i].colour, k);
            if (e[i].weight > e[top].weight || (e[i].weight == e[top].weight && e[i].colour < e[top].colour)) top = i;
        }
        if (2 * e[top].weight >= b.weight)
            out.push_back({std::uint8_t(channel(e[top].colour, 0)), std::uint8_t(channel(e[top].colour, 1)), std::uint8_t(channel(e[top].colour, 2))});
        else
            out.push_back({std::uint8_t(sum[0] / b.weight + 0.5), std::uint8_t(sum[1] / b.weight + 0.5), std::uint8_t(sum[2] / b.weight + 0.5)});
    }
    return out;
}

nearest_colour::nearest_colour(std::vector<rgb> palette) : palette_(std::move(palette)), memo_(std::size_t(1) << 24, 0xffff) {}

std::uint8_t nearest_colour::operator()(int r, int g, int b) {
    auto& m = memo_[std::size_t(r) << 16 | std::size_t(g) << 8 | std::size_t(b)];
    if (m != 0xffff) return std::uint8_t(m);
    // Squared distance weighted as the eye weighs the channels (2, 4, 3), ties to the lower index.
    long best = std::numeric_limits<long>::max();
    std::size_t pick = 0;
    for (std::size_t i = 0; i < palette_.size(); ++i) {
        const long dr = r - palette_[i][0], dg = g - palette_[i][1], db = b - palette_[i][2];
        const long d = 2 * dr * dr + 4 * dg * dg + 3 * db * db;
        if (d < best) best = d, pick = i;
    }
    m = std::uint16_t(pick);
    return std::uint8_t(pick);
}

}  // namespace kyvadlo::video
