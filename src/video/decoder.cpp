#include "video/decoder.hpp"

#include "core/error.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/log.h>
}

#include <fmt/format.h>

namespace kyvadlo::video {

namespace {

// The file read is input (a shard's part): what libav cannot read in it is the input's fault.
void check(int ret, const std::string& what) {
    if (ret >= 0) return;
    if (ret == AVERROR(ENOMEM)) throw error(fmt::format("video: {}: out of memory", what));
    char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
    av_strerror(ret, buf, sizeof buf);
    throw usage_error(fmt::format("video: {}: {}", what, buf));
}

struct reader {
    AVFormatContext* fmt = nullptr;
    AVCodecContext* ctx = nullptr;
    AVPacket* pkt = nullptr;
    AVFrame* frame = nullptr;
    ~reader() {
        if (frame) av_frame_free(&frame);
        if (pkt) av_packet_free(&pkt);
        if (ctx) avcodec_free_context(&ctx);
        if (fmt) avformat_close_input(&fmt);
    }
};

}  // namespace

long long read_frames(const std::string& path, const std::function<void(yuv_frame&)>& on_frame) {
    reader r;
    // libav's own lines about a damaged file would reach the terminal unquoted; its errors still
    // come back as return codes, which say it once.
    av_log_set_level(AV_LOG_QUIET);
    check(avformat_open_input(&r.fmt, path.c_str(), nullptr, nullptr), fmt::format("opening '{}'", path));
    check(avformat_find_stream_info(r.fmt, nullptr), fmt::format("reading '{}'", path));
    const int si = av_find_best_stream(r.fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
    check(si, fmt::format("finding a video stream in '{}'", path));
    const AVCodec* codec = avcodec_find_decoder(r.fmt->streams[si]->codecpar->codec_id);
    if (!codec) throw usage_error(fmt::format("video: '{}': no decoder for its codec", path));
    r.ctx = avcodec_alloc_context3(codec);
    r.pkt = av_packet_alloc();
    r.frame = av_frame_alloc();
    if (!r.ctx || !r.pkt || !r.frame) throw error("video: out of memory");
    check(avcodec_parameters_to_context(r.ctx, r.fmt->streams[si]->codecpar), "copying the codec parameters");
    r.ctx->thread_count = 1;  // frames in order, nothing to gain for our small files
    check(avcodec_open2(r.ctx, codec, nullptr), fmt::format("opening the decoder for '{}'", path));
    long long n = 0;
    yuv_frame f;
    auto take = [&] {
        for (;;) {
            const int ret = avcodec_receive_frame(r.ctx, r.frame);
            if (ret == AVERROR(EAGAIN) || ret == AVERROR_EOF) return;
            check(ret, fmt::format("decoding '{}'", path));
            if (r.frame->format != AV_PIX_FMT_YUV420P)
                throw usage_error(fmt::format("video: '{}': frame {} is not yuv420p", path, n));
            const int w = r.frame->width, h = r.frame->height;
            f.width = w;
            f.height = h;
            f.y.resize(std::size_t(w) * std::size_t(h));
            f.u.resize(std::size_t(w / 2) * std::size_t(h / 2));
            f.v.resize(f.u.size());
            for (int j = 0; j < h; ++j)
                std::copy_n(r.frame->data[0] + std::ptrdiff_t(j) * r.frame->linesize[0], w, f.y.data() + std::size_t(j) * std::size_t(w));
            for (int j = 0; j < h / 2; ++j) {
                std::copy_n(r.frame->data[1] + std::ptrdiff_t(j) * r.frame->linesize[1], w / 2, f.u.data() + std::size_t(j) * std::size_t(w / 2));
                std::copy_n(r.frame->data[2] + std::ptrdiff_t(j) * r.frame->linesize[2], w / 2, f.v.data() + std::size_t(j) * std::size_t(w / 2));
            }
            on_frame(f);
            ++n;
        }
    };
    while (true) {
        const int ret = av_read_frame(r.fmt, r.pkt);
        if (ret == AVERROR_EOF) break;
        check(ret, fmt::format("reading '{}'", path));
        if (r.pkt->stream_index == si) check(avcodec_send_packet(r.ctx, r.pkt), fmt::format("decoding '{}'", path));
        av_packet_unref(r.pkt);
        take();
    }
    check(avcodec_send_packet(r.ctx, nullptr), fmt::format("decoding '{}'", path));
    take();
    return n;
}

}  // namespace kyvadlo::video
