// Animations: every frame described from the simulation's states at exactly the frame times,
// drawn by several workers, handed in order through a bounded queue to the video stage.
#pragma once

#include "scene/scene.hpp"
#include "video/encoder.hpp"
#include "video/rgba_writer.hpp"

#include <functional>
#include <string>
#include <vector>

namespace kyvadlo::scene {

struct animate_request {
    std::string out_dir = "output";
    int workers = 0;            // rendering threads; 0: as many as help, up to one per core
    std::string format;         // mp4 | webm | gif | webp | png; empty: the scene's
    std::string quality;        // draft | final; empty: the scene's crf and preset
    // Called from the encoding thread every 10 frames and at the last: frames done, of total,
    // seconds since the render began; empty: none.
    std::function<void(long long done, long long total, double seconds)> progress;
    // A shard: only frames [first_frame, end_frame) (end_frame < 0: to the last), encoded
    // losslessly (x264 at CRF 0) when `lossless`, into `file_name` (empty: NAME.FORMAT).
    long long first_frame = 0, end_frame = -1;
    bool lossless = false;
    std::string file_name;
};

struct animate_report {
    std::string path;           // the video, or the folder of PNG frames
    long long frames = 0;
    int workers = 0;            // rendering threads used in the end
    double sim_seconds = 0;     // computing the trajectories (once, at the frame times)
    double seconds = 0;         // the whole render
    std::size_t bytes = 0;
    std::vector<std::string> warnings;  // what did not come out as the scene asked (FILE:LINE:COLUMN: ...)
};

animate_report render_animation(const scene& sc, const animate_request& req);

// The encoder's settings for a request (scene, quality, lossless), and the output format.
video::encoder_options encoder_settings(const scene& sc, const animate_request& req, std::string& format);

// GIF and animated WebP, written from the drawn pixels (video/rgba_writer.hpp), not through libav.
bool is_image_animation(const std::string& format);
video::rgba_options image_animation_settings(const scene& sc, const animate_request& req, const std::string& format);

// The first `count` frames, rendered and converted (for the encoder-only benchmark).
std::vector<video::yuv_frame> render_frames(const scene& sc, long long count);

// Only the trajectories of every frame, computed as a render computes them (for reports).
void compute_animation_states(const scene& sc);

// Chosen frames of an animation as PNG bytes, drawn at `scale` pixels per frame pixel (key
// frames for image-regression tests); the trajectories are computed once for all of them.
std::vector<std::string> render_animation_frames(const scene& sc, const std::vector<long long>& frames, double scale);

// Frame k as plain data, the layers every worker draws, with the style its text is drawn in
// (the scene's, text scaled to video_text_height); for tests of the layout.
struct frame_description {
    render::figure figure;
    render::style style;
};
frame_description describe_frame(const scene& sc, long long k);

}  // namespace kyvadlo::scene
