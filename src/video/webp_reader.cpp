// Animated WebP read back through libwebp's WebPAnimDecoder (for joining shards, and tests).
#include "video/rgba_writer.hpp"

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/interrupt.hpp"

#include <webp/demux.h>


#include <fmt/format.h>

namespace kyvadlo::video {

long long read_webp_frames(const std::string& path, const std::function<void(const std::uint8_t* rgba, int width, int height)>& on_frame) {
    // A shard's part: 4 GiB at most, which a WebP's 32-bit sizes allow anyway.
    const std::string bytes = read_input_file(path, std::size_t(1) << 32, "an animated WebP");
    WebPData data{reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()};
    WebPAnimDecoderOptions o;
    if (!WebPAnimDecoderOptionsInit(&o)) throw error("webp: this libwebp's animation decoder does not match its headers");
    o.color_mode = MODE_RGBA;
    o.use_threads = 0;
    WebPAnimDecoder* dec = WebPAnimDecoderNew(&data, &o);
    if (!dec) throw usage_error(fmt::format("{}: not an animated WebP libwebp can read", path));
    WebPAnimInfo info;
    long long n = 0;
    try {
        if (!WebPAnimDecoderGetInfo(dec, &info)) throw usage_error(fmt::format("{}: not an animated WebP libwebp can read", path));
        while (WebPAnimDecoderHasMoreFrames(dec)) {
            throw_if_interrupted();
            std::uint8_t* rgba = nullptr;
            int timestamp = 0;
            if (!WebPAnimDecoderGetNext(dec, &rgba, &timestamp)) throw usage_error(fmt::format("{}: frame {} cannot be decoded", path, n));
            on_frame(rgba, int(info.canvas_width), int(info.canvas_height));
            ++n;
        }
    } catch (...) {
        WebPAnimDecoderDelete(dec);
        throw;
    }
    WebPAnimDecoderDelete(dec);
    return n;
}

}  // namespace kyvadlo::video
