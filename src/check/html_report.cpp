#include "check/html_report.hpp"

#include "core/quote.hpp"

#include <cctype>
#include <filesystem>

#include <fmt/format.h>

namespace kyvadlo::check {

namespace {

// A relative file path as a link: every byte but letters, digits and -._~/ percent-encoded (a
// control character, '%', '#', '?', quotes), and "./" in front so that no scheme ("javascript:")
// can begin it.
std::string url_path(const std::string& path) {
    std::string o = "./";
    for (const char c : path) {
        const auto u = static_cast<unsigned char>(c);
        if (std::isalnum(u) && u < 0x80) o += c;
        else if (c == '-' || c == '.' || c == '_' || c == '~' || c == '/') o += c;
        else o += fmt::format("%{:02X}", unsigned(u));
    }
    return o;
}

// Text and attribute values alike: a scene name is the user's, and quotes would end an attribute;
// control characters are escaped as in messages.
std::string html_escape(const std::string& text) {
    std::string o;
    for (char c : terminal_safe(text)) {
        if (c == '<') o += "&lt;";
        else if (c == '>') o += "&gt;";
        else if (c == '&') o += "&amp;";
        else if (c == '"') o += "&quot;";
        else if (c == '\'') o += "&#39;";
        else o += c;
    }
    return o;
}

}  // namespace

std::string html_report(const reference_run& run, const compare::tolerance& tol, const std::string& page_path) {
    namespace fs = std::filesystem;
    const fs::path page_dir = fs::absolute(page_path).parent_path();
    std::string rows;
    for (const auto& c : run.cases) {
        rows += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td></tr>\n", html_escape(c.name), html_escape(c.status), html_escape(c.detail));
        if (!c.diff_file.empty())
            rows += fmt::format("<tr><td colspan=\"3\"><img src=\"{}\" alt=\"expected | difference | actual\"></td></tr>\n",
                                url_path(fs::relative(c.diff_file, page_dir).string()));
    }
    return fmt::format(
        "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>kyvadlo compare</title>"
        "<style>body{{font-family:sans-serif}} td{{padding:2px 8px}} img{{max-width:100%}}</style></head><body>\n"
        "<h1>kyvadlo compare: {} image(s), {} failure(s)</h1>\n<p>threshold {} per channel, at most {} pixel(s) over it{}</p>\n"
        "<table>\n<tr><th>scene</th><th>status</th><th>measure</th></tr>\n{}</table>\n</body></html>\n",
        run.cases.size(), run.failures, tol.threshold, tol.max_pixels, tol.max_rms >= 0 ? fmt::format(", RMS at most {}", tol.max_rms) : "",
        rows);
}

}  // namespace kyvadlo::check
