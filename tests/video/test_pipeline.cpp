// The worker pipeline without drawing: frames reach the consumer in order for any number of
// workers, and a frame's buffers come back to a worker with where their last frame was drawn
// (video::reused_frame), or empty where the consumer kept the planes.
#include "video/pipeline.hpp"

#include <doctest/doctest.h>

#include <atomic>
#include <vector>

using namespace kyvadlo;

TEST_CASE("pipeline: frames in order, and reused buffers come back with their own frame's bookkeeping") {
    for (const int workers : {1, 3}) {
        INFO(workers << " workers");
        std::atomic<int> reused{0}, fresh{0}, mismatched{0};
        video::pipeline_options po;
        po.first = 5;
        po.end = 125;
        po.first_workers = po.max_workers = workers;
        const auto make_worker = [&]() -> video::draw_frame {
            return [&](long long k, video::reused_frame& f) {
                // A 4x4 frame that says which frame it is, and where it was "drawn" (column k).
                if (f.picture.y.size() == 16) {
                    ++reused;
                    if (f.painted.size() != 1 || f.painted[0].x0 != f.picture.y[0]) ++mismatched;
                } else {
                    ++fresh;
                }
                f.picture.width = f.picture.height = 4;
                f.picture.y.assign(16, std::uint8_t(k));
                f.picture.u.assign(4, 128);
                f.picture.v.assign(4, 128);
                f.painted = {pixel_box{int(k), 0, int(k) + 1, 1}};
            };
        };
        std::vector<int> got;
        const int ran = video::run_pipeline(po, make_worker, [&](video::reused_frame& r) {
            auto& f = r.picture;
            got.push_back(f.y.at(0));
            // As the encoder does when libav keeps a frame: the planes go, the buffers start afresh.
            if (got.size() % 7 == 0) f.y = decltype(f.y)();
        });
        CHECK(ran == workers);
        REQUIRE(got.size() == 120);
        for (std::size_t i = 0; i < got.size(); ++i) CHECK(got[i] == int(5 + i));
        CHECK(mismatched == 0);
        CHECK(reused > 90);                           // buffers go round
        CHECK(fresh >= 120 / 7);                      // and those whose planes were kept start afresh
        CHECK(reused + fresh == 120);
    }
}
