// Reading TOML tables into plain values with checked keys, types, units and ranges. Every
// error names file:line:column, the key and what is allowed, and is a usage_error (exit 2).
#pragma once

#include "core/error.hpp"
#include "core/units.hpp"
#include "scene/keys.hpp"

#include <toml++/toml.h>

#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace kyvadlo::scene {

// The most bytes a TOML file here may hold (scene, style, manifest).
inline constexpr std::size_t max_toml_bytes = 1 << 20;
// Text a scene may hold (titles, labels, captions, [[text]]), in characters and lines: each
// text, and all of a scene's texts together. Pango's layout time grows with the square of a
// text's lines; these are far above what a figure or a frame can show.
inline constexpr std::size_t max_text_chars = 2000, max_text_lines = 50;
inline constexpr std::size_t max_scene_text_chars = 20000, max_scene_text_lines = 500;

// Parses a TOML file (a regular file of at most 1 MiB); a syntax error becomes a usage_error
// naming file:line:column. Keys of more than 64 dotted parts and arrays or tables nested more
// than 64 deep are refused before toml++ sees them (its parser recurses on both).
// A TOML basic string of any text (names written into manifests and generated scenes come from
// the user and may hold any character).
std::string toml_quote(std::string_view s);

toml::table parse_toml_file(const std::string& path);
// The same for text in memory; `path` names it in messages.
toml::table parse_toml_text(std::string_view text, const std::string& path);


// "file:line:column" of a TOML node or key; "--set N" for one set from the command line.
file_loc location_of(const std::string& file, const toml::node& n);
file_loc location_of_key(const std::string& file, const toml::key& k);

// The closest of `candidates` to `word` by edit distance, if it is close enough to suggest.
std::optional<std::string> did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

// Told of every key a table_reader looks up, with the reader's context ("[[panel]] 2",
// "[[panel]] 2.x", "[[panel]] 2, [[panel.curve]] 1", "[[video.segment]] 1"): the tests check
// that the parse reads exactly the declared keys. None by default; set per thread.
using key_observer = std::function<void(const std::string& context, std::string_view key)>;
void set_key_observer(key_observer observer);

// The context of the reader of a scene file's top level; its tables are then "[scene]", ...
inline constexpr std::string_view top_level_context = "top level";

class table_reader {
public:
    // Checks that every key of t is in `keys`; `context` names the table ("[scene]", "[[panel]] 2").
    table_reader(const toml::table& t, std::string file, std::string context,
                 std::vector<std::string> keys, std::string lang);

    bool has(std::string_view key) const;
    const toml::node* node(std::string_view key) const;

    [[noreturn]] void fail(std::string_view key, const std::string& what) const;
    [[noreturn]] void fail_at(const toml::node& n, std::string_view key, const std::string& what) const;

    std::string string(std::string_view key, std::string def) const;
    // One of `allowed`, else an error listing them (with a suggestion).
    std::string choice(std::string_view key, std::string def, const std::vector<std::string>& allowed) const;
    bool boolean(std::string_view key, bool def) const;
    long long integer(std::string_view key, long long def, long long lo, long long hi) const;
    // A number (SI) or a string with a unit; checked against [lo, hi].
    double quantity(std::string_view key, kyvadlo::quantity q, double def, double lo, double hi) const;
    double quantity_of(const toml::node& n, std::string_view key, kyvadlo::quantity q) const;
    // A list of quantities.
    std::vector<double> quantities(std::string_view key, kyvadlo::quantity q) const;
    // Text: a string, or a table of languages { cs = "...", en = "..." } resolved to lang;
    // within max_text_* and, with every text read through this reader and the readers made
    // from it, within max_scene_text_*.
    std::string text(std::string_view key, std::string def) const;
    std::optional<table_reader> table(std::string_view key, std::vector<std::string> keys) const;

    // The same, read through a declaration (number_key, ...): its quantity, range and default.
    // A key declared without a default that is absent is an error ("required"), unless `def`
    // gives the value it takes here.
    double quantity(const key_decl& k, std::optional<double> def = std::nullopt) const;
    long long integer(const key_decl& k) const;
    bool boolean(const key_decl& k, std::optional<bool> def = std::nullopt) const;
    std::string choice(const key_decl& k) const;
    // The reader of `t`, the index-th (from 1) table of the array of tables `key` of this table
    // (which the caller has looked up), named by its header and index as the top level names
    // "[[panel]] 2": "[[video.segment]] 3" in [video]; "[[panel]] 1, [[panel.curve]] 2" in a
    // table that is itself one of several, so that both indexes are said.
    table_reader element(std::string_view key, const toml::table& t, std::size_t index, std::vector<std::string> keys) const;

    // Texts read through this reader count against the same scene totals as those of `other`
    // (a reader made apart from the top level's, such as a panel's).
    void share_text_tally(const table_reader& other) { tally_ = other.tally_; }

    const std::string& file() const { return file_; }
    const std::string& context() const { return context_; }
    const std::string& lang() const { return lang_; }
    file_loc where(std::string_view key) const;

private:
    const toml::table* t_;
    std::string file_, context_, lang_;
    std::vector<std::string> keys_;
    struct text_tally {
        std::size_t chars = 0, lines = 0;
        std::set<const toml::node*> counted;  // a text read twice is counted once
    };
    std::shared_ptr<text_tally> tally_ = std::make_shared<text_tally>();  // shared by the readers made from this one

    // A lookup of a key the table does not declare is a bug in the parse (std::logic_error).
    void note(std::string_view key) const;
};

}  // namespace kyvadlo::scene
