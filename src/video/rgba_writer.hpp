// The video stage for image animations: RGBA frames into an animated WebP (libwebp's
// animation encoder) or a GIF (one palette for the whole video, dithered). Unlike the libav
// encoder these take the drawn pixels themselves, not yuv420p: a GIF's palette and a lossless
// WebP keep the colours as drawn.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

namespace kyvadlo::video {

enum class image_animation { gif, webp_lossy, webp_lossless };

struct rgba_options {
    int width = 1280, height = 720;  // pixels
    int fps_num = 30, fps_den = 1;   // exact rational frame rate
    image_animation format = image_animation::webp_lossy;
    float webp_quality = 90;         // lossy WebP: 0-100
};

// Frames in order (tightly packed RGBA, opaque); finish() writes the file atomically
// (core/atomic_file). Destroyed before finish(), it writes nothing. The bytes depend on the
// frames alone: one thread encodes, in frame order.
class rgba_writer {
public:
    virtual ~rgba_writer() = default;
    virtual void write(const std::uint8_t* rgba) = 0;
    virtual void finish() = 0;
    virtual long long bytes_written() const = 0;
};

std::unique_ptr<rgba_writer> make_webp_writer(const std::string& path, const rgba_options& o);
std::unique_ptr<rgba_writer> make_gif_writer(const std::string& path, const rgba_options& o);

// Reads an animated WebP back: each frame composed as a player shows it, RGBA, tightly packed,
// in order; returns how many. Throws kyvadlo::usage_error for a file that is not one.
long long read_webp_frames(const std::string& path, const std::function<void(const std::uint8_t* rgba, int width, int height)>& on_frame);

// Frame k's start in whole units of 1/`per_second` s (milliseconds for WebP, centiseconds for
// GIF), rounded: the frame times stay exact on average whatever the rate.
long long frame_start(long long k, int fps_num, int fps_den, int per_second);

}  // namespace kyvadlo::video
