// The video stage: BGRA frames into H.264/MP4 or VP9/WebM through libavformat and libavcodec,
// called directly. Knows nothing of Cairo: frames arrive as bytes.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "video/yuv.hpp"

namespace kyvadlo::video {

enum class container { mp4, webm };

struct encoder_options {
    int width = 1280, height = 720;  // pixels, both even
    int fps_num = 30, fps_den = 1;   // exact rational frame rate
    int crf = 20;                    // constant rate factor (x264: 0-51; VP9: 0-63)
    std::string preset = "veryfast"; // x264 preset
    container format = container::mp4;
    // Encoder threads: fixed (not the machine's core count) so that the same scene gives the
    // same bytes on any machine and for any number of rendering workers.
    int threads = 2;
};

// Writes frames in order to a temporary file beside `path` (core/atomic_file's staged_file:
// an unpredictable name, never a planted link); finish() flushes the encoder, writes the
// trailer (moov first for MP4: +faststart) and renames the file into place. An
// encoder destroyed before finish() removes its temporary file, so no half-written video that
// looks valid is ever left behind. libav failures throw kyvadlo::error with av_strerror's text.
class encoder {
public:
    encoder(const std::string& path, const encoder_options& opt);
    ~encoder();
    encoder(const encoder&) = delete;
    encoder& operator=(const encoder&) = delete;

    // The frame is lent to the encoder, not copied: libx264 and libvpx copy it in as it is sent,
    // so it comes back at once, as it was. Were libav to keep it, its planes would stay with
    // libav and `f` come back empty (converted afresh by whoever reuses it).
    void write(yuv_frame& f);
    void finish();
    long long bytes_written() const;  // the finished file's size

private:
    struct impl;
    std::unique_ptr<impl> p_;
};

}  // namespace kyvadlo::video
