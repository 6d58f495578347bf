// What a scene file may say, from the declarations the parser reads: `kyvadlo explain` and
// docs/scene-keys.md.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace kyvadlo::scene {

// The topics: the top-level tables (scene, video, model, style) and the panel kinds.
std::vector<std::string> explain_topics();
// "": the tables and panel kinds with a sentence each; a topic: every key with its type, unit,
// default, allowed values and meaning. An unknown topic is a usage_error listing the topics.
std::string explain_text(std::string_view topic);
// The whole reference as Markdown (docs/scene-keys.md).
std::string explain_markdown();

}  // namespace kyvadlo::scene
