# core: shared vocabulary (errors, units). No third-party headers but fmt.
add_library(kyvadlo_core STATIC
  core/error.cpp
  core/units.cpp
  core/atomic_file.cpp
  core/staged_folder.cpp
  core/interrupt.cpp
  core/huge_pages.cpp
  core/npy.cpp
  core/input_file.cpp
  core/quote.cpp)
target_include_directories(kyvadlo_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kyvadlo_core PUBLIC fmt::fmt PRIVATE kyvadlo_options)

# sim: the simulation stage. Boost (odeint, math) and fmt; nothing graphical.
add_library(kyvadlo_sim STATIC
  sim/params.cpp
  sim/models.cpp
  sim/elliptic.cpp
  sim/exact_linear.cpp
  sim/exact_series.cpp
  sim/exact_simple.cpp
  sim/spectrum.cpp
  sim/spectrum_peaks.cpp
  sim/period.cpp
  sim/integrate.cpp
  sim/methods.cpp
  sim/simulate.cpp
  sim/input_rounding.cpp
  sim/hard_cases.cpp
  sim/crossings.cpp
  sim/normal_modes.cpp
  sim/eigen2.cpp
  sim/stability.cpp
  sim/lyapunov.cpp
  sim/flip_map.cpp
  sim/poincare.cpp
  sim/driven.cpp
  sim/drive_steps.cpp
  sim/linear_driven.cpp
  sim/resonance.cpp
  sim/sim_log.cpp
  sim/work_precision.cpp
  sim/motion_states.cpp)
find_package(Threads REQUIRED)
target_link_libraries(kyvadlo_sim PUBLIC kyvadlo_core Boost::headers Threads::Threads PRIVATE kyvadlo_options)

# render: Cairo and Pango drawing of described figures; never includes odeint or libav.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(PANGOCAIRO REQUIRED IMPORTED_TARGET pangocairo)
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)
add_library(kyvadlo_render STATIC
  render/background.cpp
  render/color.cpp
  render/contour.cpp
  render/draw_fields.cpp
  render/draw_figure.cpp
  render/draw_annotations.cpp
  render/draw_page.cpp
  render/draw_legend.cpp
  render/coverage.cpp
  render/legend_place.cpp
  render/overlaps.cpp
  render/draw_strokes.cpp
  render/font_config.cpp
  render/raster_lines.cpp
  render/raster_squares.cpp
  render/rig.cpp
  render/series_cycle.cpp
  render/surface.cpp
  render/surface3d.cpp
  render/text.cpp
  render/ticks.cpp
  render/tile_damage.cpp)
target_link_libraries(kyvadlo_render PUBLIC kyvadlo_core PkgConfig::CAIRO PkgConfig::PANGOCAIRO PRIVATE PkgConfig::LIBPNG PkgConfig::FONTCONFIG kyvadlo_options)

# video: libavformat/libavcodec encoding of frames given as bytes; never includes Cairo.
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET GLOBAL libavformat libavcodec libavutil)
# GIF and animated WebP: libwebp's animation encoder, zlib for the GIF's frames held until its palette is known.
pkg_check_modules(LIBWEBP REQUIRED IMPORTED_TARGET GLOBAL libwebpmux libwebpdemux libwebp)
pkg_check_modules(ZLIB REQUIRED IMPORTED_TARGET GLOBAL zlib)
add_library(kyvadlo_video STATIC video/decoder.cpp video/encoder.cpp video/pipeline.cpp video/yuv.cpp video/webp_writer.cpp video/gif_writer.cpp
  video/gif_palette.cpp video/webp_reader.cpp)
target_link_libraries(kyvadlo_video PUBLIC kyvadlo_core PRIVATE PkgConfig::LIBAV PkgConfig::LIBWEBP PkgConfig::ZLIB kyvadlo_options)

# scene: TOML scenes and styles into resolved plain data, and the figures they describe.
find_package(tomlplusplus QUIET)
if(NOT TARGET tomlplusplus::tomlplusplus)
  pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
  add_library(tomlplusplus::tomlplusplus ALIAS PkgConfig::TOMLPP)
endif()
# The scene stage is four libraries, one above the other; a new file in src/scene goes into the
# one whose stage it belongs to (docs/architecture.md, "The scene stage's libraries").
#
# language: TOML read with positions, the declared keys, --set overrides, the model table,
# files a scene names (confined, and the data panel's CSV) and an animation's clock. Includes
# nothing of render/ or of the rest of scene/; links no Cairo, Pango or libav.
add_library(kyvadlo_scene_language STATIC
  scene/toml_reader.cpp
  scene/keys.cpp
  scene/overrides.cpp
  scene/model_reader.cpp
  scene/confined_file.cpp
  scene/data_file.cpp
  scene/timeline.cpp)
target_link_libraries(kyvadlo_scene_language PUBLIC kyvadlo_sim tomlplusplus::tomlplusplus PRIVATE kyvadlo_options)

# composition: the whole scene parsed through the panel kinds (each kind's unit parses its keys
# and builds its panel, so the parser and the kinds are one library), styles, limits, page texts,
# and scenes into render::figure. Links the drawing stage (Cairo, Pango), no libav.
add_library(kyvadlo_scene_composition STATIC
  scene/scene_parse.cpp
  scene/style_file.cpp
  scene/limits.cpp
  scene/explain.cpp
  scene/fuzz_dictionary.cpp
  scene/page_text.cpp
  scene/video_timing.cpp
  scene/panel_warnings.cpp
  scene/panel_letters.cpp
  scene/build_figure.cpp
  scene/overlap_warnings.cpp
  scene/unit_label.cpp
  scene/panels/animation_panel.cpp
  scene/panels/approximation_curves.cpp
  scene/panels/annotations.cpp
  scene/panels/trail_samples.cpp
  scene/panels/common.cpp
  scene/panels/curve_style.cpp
  scene/panels/curve_panel.cpp
  scene/panels/computed_curves.cpp
  scene/panels/data.cpp
  scene/panels/legend.cpp
  scene/panels/time_series.cpp
  scene/panels/registry.cpp
  scene/panels/double_pendulum.cpp
  scene/panels/energy_surface.cpp
  scene/panels/flip_map.cpp
  scene/panels/linearized_portrait.cpp
  scene/panels/lyapunov_convergence.cpp
  scene/panels/lyapunov_energy.cpp
  scene/panels/mode_shape.cpp
  scene/panels/pendulum.cpp
  scene/panels/period_curves.cpp
  scene/panels/period_errors.cpp
  scene/panels/period_trace.cpp
  scene/panels/phase_point.cpp
  scene/panels/phase_portrait.cpp
  scene/panels/poincare.cpp
  scene/panels/stroboscope.cpp
  scene/panels/resonance.cpp
  scene/panels/stroboscope_trace.cpp
  scene/panels/bifurcation.cpp
  scene/panels/basins.cpp
  scene/panels/driven_panels.cpp
  scene/panels/rig_double.cpp
  scene/panels/rig_fit.cpp
  scene/panels/rig_simple.cpp
  scene/panels/spectrum.cpp)
target_link_libraries(kyvadlo_scene_composition PUBLIC kyvadlo_scene_language kyvadlo_sim kyvadlo_render PRIVATE kyvadlo_options)

# pipeline, figures: scenes to files, batches of scene files, render --plan, shard names and
# bench accuracy's scene. No libav: kyvadlo-figure renders figures with it.
add_library(kyvadlo_scene_pipeline STATIC
  scene/render_scene.cpp
  scene/render_batch.cpp
  scene/plan.cpp
  scene/shard_id.cpp
  scene/work_precision_scene.cpp)
target_link_libraries(kyvadlo_scene_pipeline PUBLIC kyvadlo_scene_composition PRIVATE kyvadlo_options)

# pipeline, videos: animations, shards and merge, with the encoding stage (libav).
add_library(kyvadlo_scene_video STATIC
  scene/animate.cpp
  scene/shards.cpp)
target_link_libraries(kyvadlo_scene_video PUBLIC kyvadlo_scene_pipeline kyvadlo_video PRIVATE kyvadlo_options)
# Shard manifests carry the version: shards of another kyvadlo are refused.
set_source_files_properties(scene/shards.cpp PROPERTIES COMPILE_DEFINITIONS KYVADLO_VERSION="${PROJECT_VERSION}")

# compare: image comparison for regression tests (PNG; SVG through librsvg, PDF through poppler).
pkg_check_modules(RSVG REQUIRED IMPORTED_TARGET librsvg-2.0)
pkg_check_modules(POPPLER REQUIRED IMPORTED_TARGET poppler-glib)
add_library(kyvadlo_compare STATIC
  compare/image.cpp
  compare/metrics.cpp)
target_link_libraries(kyvadlo_compare PUBLIC kyvadlo_render PRIVATE PkgConfig::RSVG PkgConfig::POPPLER PkgConfig::LIBPNG kyvadlo_options)

# check: scenes against reference images, and the HTML report of a check (compare --scenes).
add_library(kyvadlo_check STATIC check/scene_references.cpp check/html_report.cpp)
target_link_libraries(kyvadlo_check PUBLIC kyvadlo_scene_video kyvadlo_compare PRIVATE kyvadlo_options)

# The command line: the simulation commands and the shared running code, used by both
# executables; `kyvadlo` (those commands only, the simulation stage only: it starts in a few
# ms) hands every other command to `kyvadlo-full` (all of them) beside it.
add_library(kyvadlo_cli_sim STATIC
  cli/run.cpp
  cli/cli_values.cpp
  cli/warnings.cpp
  cli/cmd_period.cpp
  cli/cmd_simulate.cpp
  cli/cmd_spectrum.cpp
  cli/cmd_stability.cpp
  cli/cmd_list.cpp
  cli/ready_scenes.cpp)
target_link_libraries(kyvadlo_cli_sim PUBLIC kyvadlo_sim CLI11::CLI11 PRIVATE kyvadlo_options)
# Where the ready scenes and styles are found (KYVADLO_DATA overrides it at run time).
target_compile_definitions(kyvadlo_cli_sim PRIVATE KYVADLO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" KYVADLO_VERSION="${PROJECT_VERSION}")

# The figure commands (render, gallery, explain), without libav, librsvg or poppler; what
# needs the encoding stage (animations, shards) goes through render_video_stage (render_args.hpp).
add_library(kyvadlo_cli_figure STATIC cli/cmd_render.cpp cli/cmd_explain.cpp cli/scene_options.cpp)
target_link_libraries(kyvadlo_cli_figure PUBLIC kyvadlo_cli_sim kyvadlo_scene_pipeline PRIVATE kyvadlo_options)

add_executable(kyvadlo-full
  cli/main.cpp
  cli/cmd_accuracy.cpp
  cli/cmd_bench.cpp
  cli/cmd_hard_cases.cpp
  cli/cmd_render_video.cpp
  cli/cmd_compare.cpp
  cli/cmd_chaos.cpp
  cli/cmd_bifurcation.cpp)
target_link_libraries(kyvadlo-full PRIVATE kyvadlo_cli_figure kyvadlo_check Threads::Threads kyvadlo_options)
target_compile_definitions(kyvadlo-full PRIVATE KYVADLO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# `kyvadlo` hands render, gallery and explain here; a command line that needs the encoding
# stage is handed on to kyvadlo-full, unchanged, before anything is written.
add_executable(kyvadlo-figure cli/main_figure.cpp)
target_link_libraries(kyvadlo-figure PRIVATE kyvadlo_cli_figure kyvadlo_options)

# The help, version and explain texts, captured from the two executables above when they are
# built, which `kyvadlo` prints itself (cli/front_texts.hpp).
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/front_texts.cpp
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/front_texts.sh $<TARGET_FILE:kyvadlo-full> $<TARGET_FILE:kyvadlo-figure>
          ${CMAKE_CURRENT_BINARY_DIR}/front_texts.cpp
  DEPENDS kyvadlo-full kyvadlo-figure cli/front_texts.sh
  COMMENT "Capturing kyvadlo's help and explain texts"
  VERBATIM)
add_executable(kyvadlo cli/main_lean.cpp cli/front_text_lookup.cpp ${CMAKE_CURRENT_BINARY_DIR}/front_texts.cpp)
target_include_directories(kyvadlo PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kyvadlo PRIVATE kyvadlo_cli_sim kyvadlo_options)
# Its own copy of the C++ runtime and of libfmt's compiled part (cli/fmt_compiled.cpp, for the
# fmt 9 that Debian 12 ships; --as-needed then drops the shared libfmt, which nothing calls).
# Not under the sanitizers, whose runtimes replace the shared runtime's operator new.
if(fmt_VERSION VERSION_GREATER_EQUAL 9 AND fmt_VERSION VERSION_LESS 10 AND NOT KYVADLO_SANITIZE AND NOT KYVADLO_FUZZ)
  target_sources(kyvadlo PRIVATE cli/fmt_compiled.cpp)
  target_link_options(kyvadlo PRIVATE -static-libstdc++ -static-libgcc -Wl,--as-needed)
endif()
add_dependencies(kyvadlo kyvadlo-full kyvadlo-figure)
