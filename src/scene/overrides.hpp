// Scene keys set from the command line (`--set KEY=VALUE`): each is applied to the scene's TOML
// tree before any check, so that every key of the file can be set and is checked exactly as the
// file's own; a value set so is located as "--set N" (N counts the --set options from 1).
#pragma once

#include <toml++/toml.h>

#include <string>
#include <vector>

namespace kyvadlo::scene {

// "--set N" names a node that came from the N-th --set; these are its messages' file name.
inline constexpr std::string_view override_source_prefix = "--set ";

// KEY is a dotted scene key (video.size, style.palette, panel.2.title: an array of tables is
// indexed from 1, video.segment.1.until), VALUE a TOML value (a string is quoted:
// scene.title="Fan"). Each replaces the key's value, or adds the key (and its tables) where the
// file has none; an index past the array, a key through a value, or text that is not one
// KEY=VALUE is a usage_error naming "--set N" and what is allowed.
void apply_overrides(toml::table& root, const std::vector<std::string>& sets);

}  // namespace kyvadlo::scene
