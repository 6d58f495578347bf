// fontconfig's configuration, loaded once before the first text is laid out.
#pragma once

namespace kyvadlo::render {

// Loads the configuration that fontconfig would (FONTCONFIG_FILE, else the system's fonts.conf)
// and makes it fontconfig's current one, without what FcInit adds for fc-conflist: a parse of
// every file in fontconfig's conf.avail folder, enabled or not (about 20 M instructions, two
// thirds of a small figure's text set-up). Where that configuration cannot be used as it is (no
// file, or no <cachedir>), fontconfig is left to FcInit, which adds its fallbacks. Thread-safe;
// only the first call does anything.
void load_font_config();

}  // namespace kyvadlo::render
