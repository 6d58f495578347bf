// A scene file parsed once into plain, resolved data: every default, unit, language and style
// field settled. Later stages never read files or look up defaults.
#pragma once

#include "scene/limits.hpp"
#include "scene/timeline.hpp"

#include "core/error.hpp"
#include "core/units.hpp"
#include "render/figure.hpp"
#include "render/style.hpp"
#include "render/surface.hpp"
#include "sim/integrate.hpp"
#include "scene/panels/annotations.hpp"
#include "scene/panels/curve_style.hpp"
#include "sim/drive_steps.hpp"
#include "sim/params.hpp"

#include <array>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace kyvadlo::scene {

// A panel kind: its unit (scene/panels/panel_unit.hpp), listed in scene/panels/registry.cpp.
struct panel_unit;


// An animation's frames and encoding.
struct video_spec {
    int width = 1280, height = 720;  // pixels, even
    int fps_num = 30, fps_den = 1;   // frames per second, exact
    long long frames = 0;            // duration * fps, rounded
    int crf = 20;
    std::string preset = "veryfast";
    std::string format = "mp4";      // mp4 | webm | gif | webp | png (a numbered PNG sequence)
    std::string webp = "lossless";   // an animated WebP's compression: lossless | lossy
    timeline clock;                  // video time -> simulation time (speed, segments, holds)
    // What the frames overlay ([video] overlay): the time across the top, the speed beside it,
    // and on pendulum panels the model's parameters and the energy.
    bool show_time = true, show_speed = false, show_parameters = true, show_energy = true;
    double title_card = 0;           // s of video showing the title large (0: none)
    std::string subtitle;            // markup under the title card's title
};

// A [[text]]: the item as drawn, and when (video seconds) in an animation.
struct text_spec {
    render::page_text item;
    file_loc loc;                    // its [[text]] table, for warnings
    bool timed = false;              // false: on every frame, drawn with the background
    double at = 0, until = 0;        // s of video time, until > at (timed only)
    double fade_in = 0, fade_out = 0;
};

struct axis_spec {
    double min = 0, max = 1;
    render::axis_scale scale = render::axis_scale::linear;
    render::tick_kind ticks = render::tick_kind::automatic;
    std::string label;
    // The default label's unit, put in the style's brackets once the kind's parse is done
    // (unit_label.hpp); empty when the scene gives its own label.
    std::string unit{};
    kyvadlo::quantity q = kyvadlo::quantity::plain;  // the units its values are written in
    // On an axis of plain numbers: why it has no unit and how it gets one, said when a value on
    // it is written with a unit (a data panel's column without one); empty: the usual message.
    std::string unitless_note{};
    render::tick_rule rule{};                        // ticks = { step, values, minor }
};

// A panel kind's own keys, resolved. Each unit (scene/panels/<kind>.cpp) derives its struct
// from this and reads it back with panel_spec::options<T>(); the scene holds it without knowing
// the kinds, so that adding a kind does not touch this file.
struct panel_options {
    virtual ~panel_options() = default;
};

struct panel_spec {
    const panel_unit* unit = nullptr;        // the panel's kind
    file_loc loc;
    std::array<double, 4> position{0, 0, 1, 1};  // left, top, width, height (fractions)
    std::string title;
    axis_spec x, y;
    render::panel::legend_pos legend = render::panel::legend_pos::none;
    file_loc legend_loc;                    // where `legend` is set, for the warning when nothing is labelled
    std::vector<panels::annotation> annotations;
    // The panel's curves' styles by series index (phase portraits: one a trajectory, the starts'
    // first); a curve beyond them takes the style's defaults.
    std::vector<panels::curve_style> curve_styles;
    // a sharded panel's grid (panel_unit::shards) assembled by `kyvadlo merge` or computed by the
    // command line (empty: the build computes it)
    std::shared_ptr<const std::vector<double>> joined_rows;
    std::string data_root;                  // files a panel reads must lie below it (--data-root; "": the scene's folder)
    // Values allowed but likely mistakes, each "file:line:column: ...": the command line prints them.
    std::vector<std::string> warnings;
    // The kind's own keys (set by its unit's parse).
    std::shared_ptr<panel_options> own;

    template <class T> T& set_options() {
        auto o = std::make_shared<T>();
        T& r = *o;
        own = std::move(o);
        return r;
    }
    template <class T> const T& options() const {
        const T* o = dynamic_cast<const T*>(own.get());
        if (!o) throw std::logic_error("panel_spec::options: the panel holds another kind's options");
        return *o;
    }
};

struct scene {
    std::string file;        // the scene file as given
    std::string name;        // output base name (the file's stem unless set)
    std::string title;       // in the chosen language; PDF metadata
    std::string lang = "cs";
    render::style style;     // resolved: the named style with the scene's overrides
    double width_pt = 425.2, height_pt = 255.1;
    double dpi = 300;
    std::vector<render::format> formats{render::format::svg, render::format::pdf, render::format::png};
    sim::model model;
    std::vector<sim::drive_step> drive_steps;  // [model] drive_steps: the driven model's amplitude in steps
    std::vector<panel_spec> panels;
    bool panel_letters = false;  // (a), (b), ... at each panel's top left, in reading order
    bool animation = false;  // a [video] table makes the scene an animation
    video_spec video;
    bool show_title = false;         // the title above the panels
    std::vector<text_spec> texts;    // [[text]], in order
};

struct parse_options {
    std::string lang = "cs";                 // cs | en
    std::string style_override;              // --style NAME: replaces the scene's style
    std::vector<std::string> style_dirs;     // where "NAME" is looked up as NAME.toml
    double dpi = 0;                          // > 0: replaces the scene's PNG resolution
    kyvadlo::scene::limits limits;           // what a scene may ask for
    std::string data_root;                   // data panels and the scene's style file may be read below this folder; "": the scene's folder
    std::vector<std::string> sets;           // --set KEY=VALUE, in order, applied to the file's keys (overrides.hpp)
};

// Parses and validates a scene file; throws usage_error naming file:line:column.
scene parse_scene_file(const std::string& path, const parse_options& opt);
// The same for a scene's text in memory; `path` names it in messages.
scene parse_scene_text(std::string_view text, const std::string& path, const parse_options& opt);

// Reads a style over the defaults: a NAME from the installed style folders `dirs`, or a path
// ending in .toml wherever it is (the command line's --style: the user's own choice).
render::style load_style(const std::string& name_or_path, const std::vector<std::string>& dirs);
// The same for a scene's [scene] style: a path ending in .toml must lie where a data panel's
// file may (open_confined, confined_file.hpp), relative paths from the scene file's folder.
render::style load_scene_style(const std::string& name_or_path, const std::string& scene_file, const std::string& data_root,
                               const std::vector<std::string>& dirs);

}  // namespace kyvadlo::scene
