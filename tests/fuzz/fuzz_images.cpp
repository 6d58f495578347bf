// libFuzzer target: any bytes as an image for `kyvadlo compare`. The first byte picks the
// reader (PNG, SVG, PDF), the rest is the file; vector formats are rasterised at 20 dpi under a
// limit of 10^5 pixels. A reader must return an image or throw kyvadlo::error; a crash, a
// sanitizer report, a hang, an exhausted memory limit or any other exception is a finding.
#include "compare/image.hpp"
#include "core/error.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1) return 0;
    static const char* const names[] = {"fuzz.png", "fuzz.svg", "fuzz.pdf"};
    const std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
    try {
        const auto img = kyvadlo::compare::decode_image(bytes, names[data[0] % 3], 20, 1e5);
        // An image that decodes has pixels, within the limit (never a 0 x 0 "match").
        if (img.width <= 0 || img.height <= 0 || double(img.width) * img.height > 1e5 ||
            img.rgb.size() != std::size_t(img.width) * img.height * 3)
            __builtin_trap();
    } catch (const kyvadlo::error&) {
    }
    return 0;
}
