// Animated WebP through libwebp's WebPAnimEncoder: each frame a picture in ARGB (no yuv420
// round trip for lossless), timestamps in milliseconds.
#include "video/rgba_writer.hpp"

#include "core/atomic_file.hpp"
#include "core/error.hpp"

#include <webp/encode.h>
#include <webp/mux.h>

#include <fmt/format.h>

namespace kyvadlo::video {

long long frame_start(long long k, int fps_num, int fps_den, int per_second) {
    // round(k * per_second * den / num) in integers.
    const long long num = fps_num, scaled = k * per_second * fps_den;
    return (2 * scaled + num) / (2 * num);
}

namespace {

class webp_writer final : public rgba_writer {
public:
    webp_writer(std::string path, const rgba_options& o) : path_(std::move(path)), o_(o) {
        if (o.width < 1 || o.height < 1 || o.width > WEBP_MAX_DIMENSION || o.height > WEBP_MAX_DIMENSION)
            throw usage_error(fmt::format("webp: frame size {}x{}: allowed: 1 to {} pixels a side", o.width, o.height, WEBP_MAX_DIMENSION));
        WebPAnimEncoderOptions ao;
        if (!WebPAnimEncoderOptionsInit(&ao)) throw error("webp: this libwebp's animation encoder does not match its headers");
        ao.anim_params.loop_count = 0;  // loops, as a slide's animation should
        ao.allow_mixed = 0;             // every frame in the one mode asked for
        enc_ = WebPAnimEncoderNew(o.width, o.height, &ao);
        if (!enc_) throw error("webp: out of memory");
        if (!WebPConfigInit(&config_)) throw error("webp: this libwebp does not match its headers");
        const bool lossless = o.format == image_animation::webp_lossless;
        config_.lossless = lossless ? 1 : 0;
        config_.quality = lossless ? 75.f : o.webp_quality;  // lossless: the effort; lossy: the quality
        config_.method = 4;
        config_.exact = 1;
        config_.thread_level = 0;  // one thread: the same bytes on any machine
        if (!WebPValidateConfig(&config_)) throw error("webp: invalid encoder configuration");
    }
    ~webp_writer() override {
        if (enc_) WebPAnimEncoderDelete(enc_);
    }

    void write(const std::uint8_t* rgba) override {
        WebPPicture pic;
        if (!WebPPictureInit(&pic)) throw error("webp: this libwebp does not match its headers");
        pic.use_argb = 1;
        pic.width = o_.width;
        pic.height = o_.height;
        if (!WebPPictureImportRGBA(&pic, rgba, 4 * o_.width)) throw error("webp: out of memory");
        const int ok = WebPAnimEncoderAdd(enc_, &pic, int(frame_start(frames_, o_.fps_num, o_.fps_den, 1000)), &config_);
        const auto code = pic.error_code;
        WebPPictureFree(&pic);
        if (!ok) throw error(fmt::format("webp: encoding frame {} of '{}': {} (error {})", frames_, path_, WebPAnimEncoderGetError(enc_), int(code)));
        ++frames_;
    }

    void finish() override {
        // The end of the last frame closes its duration.
        if (!WebPAnimEncoderAdd(enc_, nullptr, int(frame_start(frames_, o_.fps_num, o_.fps_den, 1000)), nullptr))
            throw error(fmt::format("webp: ending '{}': {}", path_, WebPAnimEncoderGetError(enc_)));
        WebPData data;
        WebPDataInit(&data);
        if (!WebPAnimEncoderAssemble(enc_, &data)) throw error(fmt::format("webp: assembling '{}': {}", path_, WebPAnimEncoderGetError(enc_)));
        try {
            write_file_atomic(path_, std::string_view(reinterpret_cast<const char*>(data.bytes), data.size));
        } catch (...) {
            WebPDataClear(&data);
            throw;
        }
        size_ = static_cast<long long>(data.size);
        WebPDataClear(&data);
    }

    long long bytes_written() const override { return size_; }

private:
    std::string path_;
    rgba_options o_;
    WebPAnimEncoder* enc_ = nullptr;
    WebPConfig config_{};
    long long frames_ = 0, size_ = 0;
};

}  // namespace

std::unique_ptr<rgba_writer> make_webp_writer(const std::string& path, const rgba_options& o) { return std::make_unique<webp_writer>(path, o); }

}  // namespace kyvadlo::video
