// Test helper: open a video with libavformat, decode every frame with libavcodec, and hand each
// decoded frame to a callback; returns the stream for its metadata checks.
#pragma once

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include <doctest/doctest.h>

#include <functional>
#include <string>

namespace kyvadlo::test {

struct stream_info {
    double duration = 0;  // s
    std::string codec;
    int width = 0, height = 0;
    AVColorSpace space = AVCOL_SPC_UNSPECIFIED;
    AVColorPrimaries primaries = AVCOL_PRI_UNSPECIFIED;
};

inline stream_info read_video(const std::string& path, const std::function<void(const AVFrame&)>& on_frame) {
    stream_info info;
    AVFormatContext* fmt = nullptr;
    REQUIRE(avformat_open_input(&fmt, path.c_str(), nullptr, nullptr) == 0);
    REQUIRE(avformat_find_stream_info(fmt, nullptr) >= 0);
    const AVStream* st = fmt->streams[0];
    info.duration = double(st->duration) * av_q2d(st->time_base);
    const AVCodec* codec = avcodec_find_decoder(st->codecpar->codec_id);
    REQUIRE(codec != nullptr);
    info.codec = codec->name;
    info.width = st->codecpar->width;
    info.height = st->codecpar->height;
    info.space = st->codecpar->color_space;
    info.primaries = st->codecpar->color_primaries;
    AVCodecContext* ctx = avcodec_alloc_context3(codec);
    avcodec_parameters_to_context(ctx, st->codecpar);
    REQUIRE(avcodec_open2(ctx, codec, nullptr) == 0);
    AVPacket* pkt = av_packet_alloc();
    AVFrame* fr = av_frame_alloc();
    auto take = [&] {
        while (avcodec_receive_frame(ctx, fr) == 0) on_frame(*fr);
    };
    while (av_read_frame(fmt, pkt) >= 0) {
        avcodec_send_packet(ctx, pkt);
        av_packet_unref(pkt);
        take();
    }
    avcodec_send_packet(ctx, nullptr);
    take();
    av_frame_free(&fr);
    av_packet_free(&pkt);
    avcodec_free_context(&ctx);
    avformat_close_input(&fmt);
    return info;
}

}  // namespace kyvadlo::test
