// GIF89a: one palette for the whole video (gif_palette.hpp), known only once every frame is
// drawn, so the frames wait, deflated as differences from the frame before, until finish(); then each is dithered (Floyd–Steinberg),
// only its changed rectangle stored (unchanged pixels transparent over the frame before), and
// LZW-coded as the GIF89a specification (W3C, 1990) lays out.
#include "video/gif_palette.hpp"
#include "video/rgba_writer.hpp"

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"

#include <zlib.h>

#include <algorithm>

#include <fmt/format.h>

namespace kyvadlo::video {

namespace {

constexpr std::size_t colours = 255;            // the palette; index 255 is transparent
constexpr std::uint8_t transparent = 255;

// LZW codes of 8-bit indices into GIF sub-blocks (minimum code size 8, codes up to 12 bits, a
// clear code when the table is full).
class lzw {
public:
    explicit lzw(std::string& out) : out_(out), child_(std::size_t(4096) * 256) {}

    void encode(const std::vector<std::uint8_t>& px) {
        out_ += char(8);
        acc_ = 0;
        nbits_ = 0;
        reset();
        put(clear_);
        int node = px[0];
        for (std::size_t i = 1; i < px.size(); ++i) {
            const std::uint8_t c = px[i];
            auto& next = child_[std::size_t(node) * 256 + c];
            if (next) {
                node = next;
                continue;
            }
            put(node);
            if (codes_ < 4096) {
                if (codes_ == 1 << bits_) ++bits_;
                next = std::uint16_t(codes_++);
            } else {
                put(clear_);
                reset();
            }
            node = c;
        }
        put(node);
        put(clear_ + 1);  // end of information
        if (nbits_) block(std::uint8_t(acc_));
        if (!pending_.empty()) flush_block();
        out_ += char(0);
    }

private:
    void reset() {
        std::fill(child_.begin(), child_.end(), std::uint16_t(0));
        codes_ = clear_ + 2;
        bits_ = 9;
    }
    void put(int code) {
        acc_ |= std::uint32_t(code) << nbits_;
        nbits_ += bits_;
        while (nbits_ >= 8) {
            block(std::uint8_t(acc_ & 0xff));
            acc_ >>= 8;
            nbits_ -= 8;
        }
    }
    void block(std::uint8_t b) {
        pending_ += char(b);
        if (pending_.size() == 255) flush_block();
    }
    void flush_block() {
        out_ += char(pending_.size());
        out_ += pending_;
        pending_.clear();
    }

    static constexpr int clear_ = 256;
    std::string& out_;
    std::vector<std::uint16_t> child_;  // code of (prefix code, index); 0: none (no code is 0 past the roots)
    std::string pending_;
    std::uint32_t acc_ = 0;
    int nbits_ = 0, codes_ = 0, bits_ = 9;
};

void put16(std::string& s, int v) {
    s += char(v & 0xff);
    s += char(v >> 8 & 0xff);
}

class gif_writer final : public rgba_writer {
public:
    gif_writer(std::string path, const rgba_options& o) : path_(std::move(path)), o_(o) {
        if (o.width < 1 || o.height < 1 || o.width > 65535 || o.height > 65535)
            throw usage_error(fmt::format("gif: frame size {}x{}: allowed: 1 to 65535 pixels a side", o.width, o.height));
        // GIF delays are hundredths of a second, and players hold a delay under 2 of them longer.
        if (double(o.fps_num) / o.fps_den > 50)
            throw usage_error(fmt::format("gif: {:g} frames/s: allowed: at most 50 frames/s in a GIF (its delays are 1/100 s, and players "
                                          "slow shorter ones down); give [video] fps or --set video.fps", double(o.fps_num) / o.fps_den));
    }

    void write(const std::uint8_t* rgba) override {
        const std::size_t n = std::size_t(o_.width) * std::size_t(o_.height);
        counts_.add(rgba, n);
        // Held as the difference from the frame before (mostly zeros: most pixels stay), deflated.
        std::vector<std::uint8_t> rgb(3 * n);
        last_.resize(3 * n, 0);
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t c = 0; c < 3; ++c) {
                rgb[3 * i + c] = std::uint8_t(rgba[4 * i + c] ^ last_[3 * i + c]);
                last_[3 * i + c] = rgba[4 * i + c];
            }
        uLongf size = compressBound(uLong(rgb.size()));
        std::string z(size, '\0');
        if (compress2(reinterpret_cast<Bytef*>(z.data()), &size, rgb.data(), uLong(rgb.size()), 1) != Z_OK) throw error("gif: out of memory");
        frames_.emplace_back(z.data(), size);  // a copy of its own size: resize() would keep compressBound's capacity
    }

    void finish() override {
        nearest_colour nearest(counts_.median_cut(colours));
        std::string out = "GIF89a";
        put16(out, o_.width);
        put16(out, o_.height);
        out += char(0xf7);  // a global table of 256 colours
        out += char(0);
        out += char(0);
        for (std::size_t i = 0; i < 256; ++i)
            for (int k = 0; k < 3; ++k) out += char(i < nearest.palette().size() ? nearest.palette()[i][std::size_t(k)] : 0);
        // Loops forever (the NETSCAPE2.0 extension).
        out += std::string("\x21\xff\x0bNETSCAPE2.0\x03\x01\x00\x00\x00", 19);
        const int w = o_.width, h = o_.height;
        const std::size_t n = std::size_t(w) * std::size_t(h);
        std::vector<std::uint8_t> rgb(3 * n, 0), delta(3 * n), idx(n), shown(n), part;
        std::vector<std::uint8_t>().swap(last_);
        lzw coder(out);
        for (std::size_t f = 0; f < frames_.size(); ++f) {
            throw_if_interrupted();
            uLongf size = uLongf(delta.size());
            if (uncompress(delta.data(), &size, reinterpret_cast<const Bytef*>(frames_[f].data()), uLong(frames_[f].size())) != Z_OK)
                throw error("gif: a held frame did not inflate");
            std::string().swap(frames_[f]);
            for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] ^= delta[i];
            dither(rgb, idx, nearest);
            // The rectangle that changed, the rest of it transparent over the frame shown.
            int x0 = w, y0 = h, x1 = -1, y1 = -1;
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x)
                    if (f == 0 || idx[std::size_t(y) * std::size_t(w) + std::size_t(x)] != shown[std::size_t(y) * std::size_t(w) + std::size_t(x)])
                        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
            if (x1 < 0) x0 = x1 = y0 = y1 = 0;  // nothing changed: one transparent pixel holds the frame's time
            part.clear();
            for (int y = y0; y <= y1; ++y)
                for (int x = x0; x <= x1; ++x) {
                    const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
                    part.push_back(f > 0 && idx[i] == shown[i] ? transparent : idx[i]);
                }
            shown.swap(idx);  // idx is dithered afresh for the next frame
            const long long delay = frame_start(static_cast<long long>(f) + 1, o_.fps_num, o_.fps_den, 100) - frame_start(static_cast<long long>(f), o_.fps_num, o_.fps_den, 100);
            out += std::string("\x21\xf9\x04\x05", 4);  // left in place, with a transparent index
            put16(out, int(delay));
            out += char(transparent);
            out += char(0);
            out += char(0x2c);
            put16(out, x0);
            put16(out, y0);
            put16(out, x1 - x0 + 1);
            put16(out, y1 - y0 + 1);
            out += char(0);
            coder.encode(part);
        }
        out += char(0x3b);
        write_file_atomic(path_, out);
        size_ = static_cast<long long>(out.size());
    }

    long long bytes_written() const override { return size_; }

private:
    // Floyd–Steinberg error diffusion (7, 3, 5, 1 sixteenths), left to right on every row.
    void dither(const std::vector<std::uint8_t>& rgb, std::vector<std::uint8_t>& idx, nearest_colour& nearest) const {
        const int w = o_.width, h = o_.height;
        std::vector<int> cur(3 * std::size_t(w + 2), 0), next(cur.size(), 0);
        const auto& pal = nearest.palette();
        for (int y = 0; y < h; ++y) {
            std::fill(next.begin(), next.end(), 0);
            for (int x = 0; x < w; ++x) {
                const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
                int v[3];
                for (int k = 0; k < 3; ++k) v[k] = std::clamp(int(rgb[3 * i + std::size_t(k)]) + cur[3 * std::size_t(x + 1) + std::size_t(k)] / 16, 0, 255);
                const std::uint8_t p = nearest(v[0], v[1], v[2]);
                idx[i] = p;
                for (int k = 0; k < 3; ++k) {
                    const int e = v[k] - pal[p][std::size_t(k)];
                    cur[3 * std::size_t(x + 2) + std::size_t(k)] += 7 * e;
                    next[3 * std::size_t(x) + std::size_t(k)] += 3 * e;
                    next[3 * std::size_t(x + 1) + std::size_t(k)] += 5 * e;
                    next[3 * std::size_t(x + 2) + std::size_t(k)] += e;
                }
            }
            cur.swap(next);
        }
    }

    std::string path_;
    rgba_options o_;
    colour_counts counts_;
    std::vector<std::string> frames_;  // deflated RGB, each XOR the frame before
    std::vector<std::uint8_t> last_;   // the last frame written, RGB
    long long size_ = 0;
};

}  // namespace

std::unique_ptr<rgba_writer> make_gif_writer(const std::string& path, const rgba_options& o) { return std::make_unique<gif_writer>(path, o); }

}  // namespace kyvadlo::video
