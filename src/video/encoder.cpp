#include "video/encoder.hpp"

#include "core/atomic_file.hpp"
#include "core/error.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
}

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <memory>

#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

namespace kyvadlo::video {

namespace {

void check(int ret, const char* what) {
    if (ret >= 0) return;
    char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
    av_strerror(ret, buf, sizeof buf);
    throw error(fmt::format("video: {}: {}", what, buf));
}

// A frame's planes while libav holds references to them: one for each plane's buffer and one for
// the writer; the last one gone deletes it (with the planes, where libav kept them past the
// writer's call).
struct lent_planes {
    std::atomic<int> refs{4};
    decltype(yuv_frame::y) y;
    decltype(yuv_frame::u) u, v;
};

void give_back(void* opaque, std::uint8_t*) {
    auto* l = static_cast<lent_planes*>(opaque);
    if (l->refs.fetch_sub(1) == 1) delete l;
}

// libav writes through the staged file's descriptor, never by name: it cannot be sent
// elsewhere by a link planted under the temporary name. MP4's +faststart reads the file back
// (through io_open, below) over the same descriptor.
struct fd_stream {
    int fd;
    std::int64_t pos = 0;
};

int fd_read(void* o, std::uint8_t* buf, int n) {
    auto* s = static_cast<fd_stream*>(o);
    for (;;) {
        const ssize_t r = ::pread(s->fd, buf, std::size_t(n), s->pos);
        if (r < 0 && errno == EINTR) continue;
        if (r < 0) return AVERROR(errno);
        if (r == 0) return AVERROR_EOF;
        s->pos += r;
        return int(r);
    }
}

int fd_write(void* o, std::uint8_t* buf, int n) {
    auto* s = static_cast<fd_stream*>(o);
    int done = 0;
    while (done < n) {
        const ssize_t w = ::pwrite(s->fd, buf + done, std::size_t(n - done), s->pos);
        if (w < 0 && errno == EINTR) continue;
        if (w < 0) return AVERROR(errno);
        done += int(w);
        s->pos += w;
    }
    return n;
}

std::int64_t fd_seek(void* o, std::int64_t off, int whence) {
    auto* s = static_cast<fd_stream*>(o);
    whence &= ~AVSEEK_FORCE;
    struct stat st{};
    if (whence == AVSEEK_SIZE || whence == SEEK_END) {
        if (::fstat(s->fd, &st) != 0) return AVERROR(errno);
        if (whence == AVSEEK_SIZE) return st.st_size;
    }
    const std::int64_t at = whence == SEEK_SET ? off : whence == SEEK_CUR ? s->pos + off : whence == SEEK_END ? st.st_size + off : -1;
    if (at < 0) return AVERROR(EINVAL);
    s->pos = at;
    return at;
}

AVIOContext* open_fd_io(int fd, bool write) {
    constexpr int size = 1 << 16;
    auto* buf = static_cast<std::uint8_t*>(av_malloc(size));
    if (!buf) return nullptr;
    auto* s = new fd_stream{fd};
    AVIOContext* pb = avio_alloc_context(buf, size, write ? 1 : 0, s, fd_read, write ? fd_write : nullptr, fd_seek);
    if (!pb) {
        av_free(buf);
        delete s;
    }
    return pb;
}

void close_fd_io(AVIOContext** pb) {
    if (!*pb) return;
    if ((*pb)->write_flag) avio_flush(*pb);
    delete static_cast<fd_stream*>((*pb)->opaque);
    av_freep(&(*pb)->buffer);
    avio_context_free(pb);
}

int reopen_for_reading(AVFormatContext* s, AVIOContext** pb, const char*, int flags, AVDictionary**) {
    if (flags & AVIO_FLAG_WRITE) return AVERROR(EPERM);  // only the one output file is written
    *pb = open_fd_io(static_cast<staged_file*>(s->opaque)->fd(), false);
    return *pb ? 0 : AVERROR(ENOMEM);
}

int close_reopened(AVFormatContext*, AVIOContext* pb) {
    close_fd_io(&pb);
    return 0;
}

}  // namespace

struct encoder::impl {
    std::string path;
    std::unique_ptr<staged_file> out;
    long long size = 0;
    AVFormatContext* fmt = nullptr;
    AVCodecContext* ctx = nullptr;
    AVStream* stream = nullptr;
    AVFrame* frame = nullptr;
    AVPacket* pkt = nullptr;
    long long next_pts = 0;
    bool finished = false;

    void drain() {
        for (;;) {
            const int ret = avcodec_receive_packet(ctx, pkt);
            if (ret == AVERROR(EAGAIN) || ret == AVERROR_EOF) return;
            check(ret, "receiving a packet from the encoder");
            pkt->duration = 1;  // one frame, in the codec's time base; without it MP4 loses the last frame
            av_packet_rescale_ts(pkt, ctx->time_base, stream->time_base);
            pkt->stream_index = stream->index;
            if (const int written = av_interleaved_write_frame(fmt, pkt); written < 0) {
                std::string what = "writing '";
                what += path;
                what += "'";
                check(written, what.c_str());
            }
        }
    }

    void release() {
        if (pkt) av_packet_free(&pkt);
        if (frame) av_frame_free(&frame);
        if (ctx) avcodec_free_context(&ctx);
        if (fmt) {
            close_fd_io(&fmt->pb);
            avformat_free_context(fmt);
            fmt = nullptr;
        }
    }
};

encoder::encoder(const std::string& path, const encoder_options& o) : p_(std::make_unique<impl>()) {
    av_log_set_level(AV_LOG_ERROR);  // libav's own errors still reach us through return codes
    if (o.width < 16 || o.height < 16 || o.width % 2 || o.height % 2)
        throw usage_error(fmt::format("video: frame size {}x{}: allowed: even width and height, at least 16", o.width, o.height));
    if (o.fps_num <= 0 || o.fps_den <= 0) throw usage_error("video: the frame rate must be positive");
    auto& p = *p_;
    p.path = path;
    const bool mp4 = o.format == container::mp4;
    try {
        p.out = std::make_unique<staged_file>(path);
        check(avformat_alloc_output_context2(&p.fmt, nullptr, mp4 ? "mp4" : "webm", path.c_str()), "creating the container");
        p.fmt->opaque = p.out.get();
        p.fmt->io_open = reopen_for_reading;
        p.fmt->io_close2 = close_reopened;
        p.fmt->flags |= AVFMT_FLAG_BITEXACT;  // no version strings or times: the same frames give the same bytes
        const AVCodec* codec = avcodec_find_encoder_by_name(mp4 ? "libx264" : "libvpx-vp9");
        if (!codec) throw error(fmt::format("video: the encoder {} is not available in this libavcodec", mp4 ? "libx264" : "libvpx-vp9"));
        p.stream = avformat_new_stream(p.fmt, nullptr);
        p.ctx = avcodec_alloc_context3(codec);
        if (!p.stream || !p.ctx) throw error("video: out of memory");
        p.ctx->width = o.width;
        p.ctx->height = o.height;
        p.ctx->time_base = AVRational{o.fps_den, o.fps_num};
        p.ctx->framerate = AVRational{o.fps_num, o.fps_den};
        p.ctx->pix_fmt = AV_PIX_FMT_YUV420P;
        p.ctx->gop_size = std::max(1, 2 * o.fps_num / o.fps_den);
        p.ctx->color_primaries = AVCOL_PRI_BT709;
        p.ctx->color_trc = AVCOL_TRC_BT709;
        p.ctx->colorspace = AVCOL_SPC_BT709;
        p.ctx->color_range = AVCOL_RANGE_MPEG;
        p.ctx->thread_count = o.threads;
        p.ctx->flags |= AV_CODEC_FLAG_BITEXACT;
        if (p.fmt->oformat->flags & AVFMT_GLOBALHEADER) p.ctx->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
        AVDictionary* copts = nullptr;
        av_dict_set(&copts, "crf", std::to_string(o.crf).c_str(), 0);
        if (mp4) {
            av_dict_set(&copts, "preset", o.preset.c_str(), 0);
            // Input frames x264 buffers ahead of its lookahead thread, 7 MB each at 1080p: by
            // default as many as 4; 2 keep that thread as busy for 14 MB less (fewer slow the
            // encode), and the bytes out are the same.
            av_dict_set(&copts, "x264-params", "sync-lookahead=2", 0);
        } else {
            av_dict_set(&copts, "b", "0", 0);
            av_dict_set(&copts, "deadline", "good", 0);
            av_dict_set(&copts, "cpu-used", "5", 0);
            av_dict_set(&copts, "row-mt", "1", 0);
        }
        const int open = avcodec_open2(p.ctx, codec, &copts);
        av_dict_free(&copts);
        check(open, "opening the encoder");
        check(avcodec_parameters_from_context(p.stream->codecpar, p.ctx), "copying the codec parameters");
        p.stream->time_base = p.ctx->time_base;
        p.stream->avg_frame_rate = p.ctx->framerate;
        p.fmt->pb = open_fd_io(p.out->fd(), true);
        if (!p.fmt->pb) throw error("video: out of memory");
        p.fmt->flags |= AVFMT_FLAG_CUSTOM_IO;
        AVDictionary* mux = nullptr;
        if (mp4) av_dict_set(&mux, "movflags", "+faststart", 0);
        const int hdr = avformat_write_header(p.fmt, &mux);
        av_dict_free(&mux);
        check(hdr, "writing the header");
        p.frame = av_frame_alloc();
        p.pkt = av_packet_alloc();
        if (!p.frame || !p.pkt) throw error("video: out of memory");
    } catch (...) {
        p.release();
        p.out.reset();  // removes the temporary file
        throw;
    }
}

encoder::~encoder() {
    if (p_) p_->release();  // then the staged file, uncommitted unless finished, is removed
}

void encoder::write(yuv_frame& f) {
    auto& p = *p_;
    const std::size_t luma = std::size_t(f.width) * std::size_t(f.height), chroma = luma / 4;
    if (f.width != p.ctx->width || f.height != p.ctx->height || f.y.size() != luma || f.u.size() != chroma || f.v.size() != chroma)
        throw error(fmt::format("video: a {}x{} frame for a {}x{} video", f.width, f.height, p.ctx->width, p.ctx->height));
    // The planes lent as reference-counted buffers that free nothing themselves (no copy: 3 MB a
    // 1080p frame, and the 3 MB frame libav would otherwise hold).
    auto* l = new lent_planes;
    std::uint8_t* planes[3] = {f.y.data(), f.u.data(), f.v.data()};
    const std::size_t sizes[3] = {luma, chroma, chroma};
    p.frame->format = AV_PIX_FMT_YUV420P;
    p.frame->width = f.width;
    p.frame->height = f.height;
    for (int i = 0; i < 3; ++i) {
        p.frame->buf[i] = av_buffer_create(planes[i], sizes[i], give_back, l, 0);
        if (!p.frame->buf[i]) {
            av_frame_unref(p.frame);                          // the planes lent so far
            for (int k = i; k < 4; ++k) give_back(l, nullptr);  // the others and the writer's
            throw error("video: out of memory");
        }
        p.frame->data[i] = planes[i];
        p.frame->linesize[i] = i == 0 ? f.width : f.width / 2;
    }
    p.frame->pts = p.next_pts++;
    const int sent = avcodec_send_frame(p.ctx, p.frame);
    av_frame_unref(p.frame);
    if (l->refs.load() > 1) {
        // libav kept a plane: it keeps all three; the caller's frame starts afresh.
        l->y = std::move(f.y);
        l->u = std::move(f.u);
        l->v = std::move(f.v);
        f.y = {};
        f.u = {};
        f.v = {};
    }
    give_back(l, nullptr);
    check(sent, "sending a frame to the encoder");
    p.drain();
}

void encoder::finish() {
    auto& p = *p_;
    check(avcodec_send_frame(p.ctx, nullptr), "flushing the encoder");
    p.drain();
    check(av_write_trailer(p.fmt), fmt::format("writing the end of '{}'", p.path).c_str());
    avio_flush(p.fmt->pb);
    check(p.fmt->pb->error, fmt::format("writing '{}'", p.path).c_str());
    close_fd_io(&p.fmt->pb);
    struct stat st{};
    if (::fstat(p.out->fd(), &st) == 0) p.size = st.st_size;
    p.out->commit();
    p.finished = true;
}

long long encoder::bytes_written() const { return p_->size; }

}  // namespace kyvadlo::video
