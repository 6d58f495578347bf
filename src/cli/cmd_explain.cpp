// kyvadlo explain: what a scene file may say, printed from the parser's own declarations.
#include "cli/commands.hpp"
#include "core/error.hpp"
#include "scene/explain.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <memory>
#include <string>

namespace kyvadlo::cli {

void add_explain_command(CLI::App& app) {
    struct args {
        std::string topic;
        bool markdown = false;
    };
    auto a = std::make_shared<args>();
    auto* cmd = app.add_subcommand("explain", "List a scene file's tables and panel kinds, or print every key of one");
    cmd->add_option("NAME", a->topic, fmt::format("A table or a panel kind: {}", fmt::join(scene::explain_topics(), ", ")));
    cmd->add_flag("--markdown", a->markdown, "Print the whole reference as Markdown (docs/scene-keys.md)");
    cmd->callback([a] {
        if (a->markdown && !a->topic.empty()) throw usage_error("explain: --markdown prints everything; give no NAME with it");
        fmt::print("{}", a->markdown ? scene::explain_markdown() : scene::explain_text(a->topic));
    });
}

}  // namespace kyvadlo::cli
