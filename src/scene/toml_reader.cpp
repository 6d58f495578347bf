#include "scene/toml_reader.hpp"

#include "core/input_file.hpp"
#include "core/quote.hpp"
#include "scene/overrides.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace kyvadlo::scene {

namespace {

// What reaches toml++ is bounded first: its parser recurses once per dotted-key part and per
// nested array or inline table, so a long key or deep nesting would overflow the stack.
constexpr int max_key_parts = 64;
constexpr int max_nesting = 64;

[[noreturn]] void too_complex(const std::string& path, int line, int column, const std::string& what) {
    throw usage_error(fmt::format("{}:{}:{}: {}", path, line, column, what));
}

// A lexical pass over the text: strings and comments are skipped, dots are counted in runs of
// key characters (a float or a date holds at most one dot, a dotted key one per part), and
// brackets and braces are counted for nesting. Syntax errors are left to toml++.
void check_toml_shape(std::string_view s, const std::string& path) {
    int line = 1, column = 1, depth = 0, dots = 0;
    int run_line = 1, run_column = 1;
    std::size_t i = 0;
    auto advance = [&](std::size_t n) {
        for (std::size_t e = std::min(s.size(), i + n); i < e; ++i) {
            if (s[i] == '\n') {
                ++line;
                column = 1;
            } else {
                ++column;
            }
        }
    };
    auto end_run = [&] { dots = 0; };
    while (i < s.size()) {
        const char c = s[i];
        if (c == '#') {
            while (i < s.size() && s[i] != '\n') advance(1);
            end_run();
        } else if (c == '"' || c == '\'') {
            const bool multi = s.substr(i, 3) == std::string_view(c == '"' ? "\"\"\"" : "'''");
            advance(multi ? 3 : 1);
            while (i < s.size()) {
                if (c == '"' && s[i] == '\\') {
                    advance(2);
                } else if (multi ? s.substr(i, 3) == std::string_view(c == '"' ? "\"\"\"" : "'''") : s[i] == c) {
                    advance(multi ? 3 : 1);
                    break;
                } else if (!multi && s[i] == '\n') {
                    break;  // an unclosed string: toml++ says so
                } else {
                    advance(1);
                }
            }
        } else if (c == '.') {
            if (dots == 0) {
                run_line = line;
                run_column = column;
            }
            if (++dots >= max_key_parts)
                too_complex(path, run_line, run_column, fmt::format("a dotted key of more than {} parts; at most {}", max_key_parts, max_key_parts));
            advance(1);
        } else if (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '+' || c == ':' || c == ' ' || c == '\t') {
            advance(1);
        } else {
            if (c == '[' || c == '{') {
                if (++depth > max_nesting)
                    too_complex(path, line, column, fmt::format("arrays or tables nested more than {} deep; at most {}", max_nesting, max_nesting));
            } else if (c == ']' || c == '}') {
                depth = std::max(0, depth - 1);
            }
            end_run();
            advance(1);
        }
    }
}

}  // namespace

std::string toml_quote(std::string_view s) {
    std::string o = "\"";
    for (const char c : s) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '"' || c == '\\') o += {'\\', c};
        else if (u < 0x20 || u == 0x7f) o += fmt::format("\\u{:04x}", unsigned(u));
        else o += c;
    }
    return o + '"';
}

toml::table parse_toml_text(std::string_view text, const std::string& path) {
    if (text.size() > max_toml_bytes)
        throw usage_error(fmt::format("{}: {} bytes; a TOML file here is at most {} bytes (1 MiB)", path, text.size(), max_toml_bytes));
    check_toml_shape(text, path);
    try {
        return toml::parse(text, path);
    } catch (const toml::parse_error& e) {
        throw usage_error(fmt::format("{}:{}:{}: TOML syntax error: {}", path, e.source().begin.line,
                                      e.source().begin.column, e.description()));
    }
}

toml::table parse_toml_file(const std::string& path) {
    return parse_toml_text(read_input_file(path, max_toml_bytes, "TOML file"), path);
}

namespace {
// A node or key set by --set N is located as "--set N" (its source's name), not in the file.
file_loc located(const std::string& file, const toml::source_region& r) {
    if (r.path && r.path->starts_with(override_source_prefix)) return {*r.path, 0, 0};
    return {file, int(r.begin.line), int(r.begin.column)};
}
}  // namespace

file_loc location_of(const std::string& file, const toml::node& n) { return located(file, n.source()); }

file_loc location_of_key(const std::string& file, const toml::key& k) { return located(file, k.source()); }

namespace {
std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        cur[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j)
            cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
        std::swap(prev, cur);
    }
    return prev[b.size()];
}

std::string type_name(const toml::node& n) {
    if (n.is_string()) return "a string";
    if (n.is_integer()) return "an integer";
    if (n.is_floating_point()) return "a number";
    if (n.is_boolean()) return "a boolean";
    if (n.is_array()) return "an array";
    if (n.is_table()) return "a table";
    return "a date or time";
}
}  // namespace

std::optional<std::string> did_you_mean(std::string_view word, const std::vector<std::string>& candidates) {
    std::optional<std::string> best;
    std::size_t best_d = std::max<std::size_t>(2, word.size() / 3) + 1;
    for (const auto& c : candidates) {
        const std::size_t d = edit_distance(word, c);
        if (d < best_d) {
            best_d = d;
            best = c;
        }
    }
    return best;
}

table_reader::table_reader(const toml::table& t, std::string file, std::string context,
                           std::vector<std::string> keys, std::string lang)
    : t_(&t), file_(std::move(file)), context_(std::move(context)), lang_(std::move(lang)), keys_(std::move(keys)) {
    for (auto&& [k, v] : t) {
        const std::string key(k.str());
        if (std::find(keys_.begin(), keys_.end(), key) != keys_.end()) continue;
        auto hint = did_you_mean(key, keys_);
        for (const auto& known : keys_)  // 'C' for 'c': the case alone differs
            if (known.size() == key.size() && std::equal(known.begin(), known.end(), key.begin(), [](char a, char b) {
                    return std::tolower(static_cast<unsigned char>(a)) == std::tolower(static_cast<unsigned char>(b));
                }))
                hint = known;
        const file_loc loc = location_of_key(file_, k);
        throw usage_error(fmt::format("{}: {}: unknown key '{}'{}; allowed: {}", loc.str(), context_, quote_input(key),
                                      hint ? fmt::format(" (did you mean '{}'?)", *hint) : "",
                                      fmt::join(keys_, ", ")));
    }
}

namespace {
thread_local key_observer observer_;
}  // namespace

void set_key_observer(key_observer observer) { observer_ = std::move(observer); }

void table_reader::note(std::string_view key) const {
    if (std::find(keys_.begin(), keys_.end(), key) == keys_.end())
        throw std::logic_error(fmt::format("{}: the parse looks up '{}', which the table does not declare", context_, key));
    if (observer_) observer_(context_, key);
}

bool table_reader::has(std::string_view key) const {
    note(key);
    return t_->contains(key);
}

const toml::node* table_reader::node(std::string_view key) const {
    note(key);
    return t_->get(key);
}

file_loc table_reader::where(std::string_view key) const {
    if (const auto* n = node(key)) return location_of(file_, *n);
    return location_of(file_, *t_);
}

void table_reader::fail(std::string_view key, const std::string& what) const {
    throw usage_error(fmt::format("{}: {}: {}: {}", where(key).str(), context_, key, what));
}

void table_reader::fail_at(const toml::node& n, std::string_view key, const std::string& what) const {
    throw usage_error(fmt::format("{}: {}: {}: {}", location_of(file_, n).str(), context_, key, what));
}

std::string table_reader::string(std::string_view key, std::string def) const {
    const auto* n = node(key);
    if (!n) return def;
    if (!n->is_string()) fail(key, fmt::format("expected a string, found {}", type_name(*n)));
    return std::string(n->as_string()->get());
}

std::string table_reader::choice(std::string_view key, std::string def, const std::vector<std::string>& allowed) const {
    const std::string v = string(key, std::move(def));
    if (std::find(allowed.begin(), allowed.end(), v) != allowed.end()) return v;
    const auto hint = did_you_mean(v, allowed);
    fail(key, fmt::format("'{}' is not allowed{}; allowed: {}", quote_input(v), hint ? fmt::format(" (did you mean '{}'?)", *hint) : "",
                          fmt::join(allowed, ", ")));
}

bool table_reader::boolean(std::string_view key, bool def) const {
    const auto* n = node(key);
    if (!n) return def;
    if (!n->is_boolean()) fail(key, fmt::format("expected true or false, found {}", type_name(*n)));
    return n->as_boolean()->get();
}

long long table_reader::integer(std::string_view key, long long def, long long lo, long long hi) const {
    const auto* n = node(key);
    if (!n) return def;
    if (!n->is_integer()) fail(key, fmt::format("expected an integer, found {}", type_name(*n)));
    const long long v = n->as_integer()->get();
    if (v < lo || v > hi) fail(key, fmt::format("{} is out of range; allowed: {} to {}", v, lo, hi));
    return v;
}

double table_reader::quantity_of(const toml::node& n, std::string_view key, kyvadlo::quantity q) const {
    double v = 0;
    if (n.is_integer()) v = double(n.as_integer()->get());
    else if (n.is_floating_point()) v = n.as_floating_point()->get();
    else if (n.is_string()) {
        try {
            v = parse_quantity(n.as_string()->get(), q);
        } catch (const usage_error& e) {
            fail_at(n, key, e.what());
        }
    } else {
        fail_at(n, key, q == kyvadlo::quantity::plain
                            ? fmt::format("expected a number, found {}", type_name(n))
                            : fmt::format("expected a number or a string with a unit ({}; {}), found {}", allowed_units(q),
                                          bare_number_meaning(q), type_name(n)));
    }
    if (!std::isfinite(v)) fail_at(n, key, "expected a finite number");
    return v;
}

double table_reader::quantity(std::string_view key, kyvadlo::quantity q, double def, double lo, double hi) const {
    const auto* n = node(key);
    if (!n) return def;
    const double v = quantity_of(*n, key, q);
    if (v < lo || v > hi)
        fail(key, q == kyvadlo::quantity::plain
                      ? fmt::format("{:g} is out of range; allowed: {:g} to {:g}", v, lo, hi)
                      : fmt::format("{:g} {} is out of range; allowed: {:g} to {:g} {} ({})", v, bare_unit(q), lo, hi, bare_unit(q),
                                    bare_number_meaning(q)));
    return v;
}

namespace {
const key_decl::value_decl& value_of(const key_decl& k, key_decl::value_decl::of kind) {
    if (!k.value || k.value->kind != kind) throw std::logic_error("key '" + k.name + "' is read as another type than it is declared");
    return *k.value;
}
}  // namespace

double table_reader::quantity(const key_decl& k, std::optional<double> def) const {
    const auto& v = value_of(k, key_decl::value_decl::of::number);
    if (!def) def = v.def;
    if (!def && !has(k.name)) fail(k.name, "required");
    return quantity(k.name, v.q, def.value_or(0), v.lo, v.hi);
}

long long table_reader::integer(const key_decl& k) const {
    const auto& v = value_of(k, key_decl::value_decl::of::integer);
    if (!v.def && !has(k.name)) fail(k.name, "required");
    return integer(k.name, static_cast<long long>(v.def.value_or(0)), static_cast<long long>(v.lo), static_cast<long long>(v.hi));
}

bool table_reader::boolean(const key_decl& k, std::optional<bool> def) const {
    const auto& v = value_of(k, key_decl::value_decl::of::boolean);
    if (!def && v.def) def = *v.def != 0;
    if (!def) throw std::logic_error("key '" + k.name + "' has no declared default; the parse gives it");
    return boolean(k.name, *def);
}

std::string table_reader::choice(const key_decl& k) const {
    const auto& v = value_of(k, key_decl::value_decl::of::choice);
    return choice(k.name, v.choice_def, v.choices);
}

std::vector<double> table_reader::quantities(std::string_view key, kyvadlo::quantity q) const {
    const auto* n = node(key);
    if (!n) return {};
    const auto* arr = n->as_array();
    if (!arr) fail(key, fmt::format("expected an array, found {}", type_name(*n)));
    std::vector<double> out;
    for (const auto& e : *arr) out.push_back(quantity_of(e, key, q));
    return out;
}

std::string table_reader::text(std::string_view key, std::string def) const {
    const auto* n = node(key);
    if (!n) return def;
    const auto counted = [&](const toml::node& v) {
        std::string s(v.as_string()->get());
        // Characters as code points: a byte that does not start one (10xxxxxx) is not counted.
        const std::size_t chars = std::size_t(std::count_if(s.begin(), s.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
        const std::size_t lines = std::size_t(std::count(s.begin(), s.end(), '\n')) + 1;
        if (chars > max_text_chars || lines > max_text_lines)
            fail_at(v, key, fmt::format("a text of {} characters in {} {}; at most {} characters and {} lines a text", chars, lines,
                                        lines == 1 ? "line" : "lines", max_text_chars, max_text_lines));
        if (!tally_->counted.insert(&v).second) return s;
        tally_->chars += chars;
        tally_->lines += lines;
        if (tally_->chars > max_scene_text_chars || tally_->lines > max_scene_text_lines)
            fail_at(v, key, fmt::format("the scene's texts reach {} characters in {} {} here; at most {} characters and {} lines in all",
                                        tally_->chars, tally_->lines, tally_->lines == 1 ? "line" : "lines", max_scene_text_chars,
                                        max_scene_text_lines));
        return s;
    };
    if (n->is_string()) return counted(*n);
    if (const auto* t = n->as_table()) {
        for (auto&& [k, v] : *t) {
            if (k.str() != "cs" && k.str() != "en")
                fail_at(v, key, fmt::format("unknown language '{}'; allowed: cs, en", k.str()));
            if (!v.is_string()) fail_at(v, key, "expected a string");
        }
        if (const auto* v = t->get(lang_)) return counted(*v);
        fail(key, fmt::format("no text for the language '{}'", lang_));
    }
    fail(key, fmt::format("expected a string or a table {{ cs = \"...\", en = \"...\" }}, found {}", type_name(*n)));
}

std::optional<table_reader> table_reader::table(std::string_view key, std::vector<std::string> keys) const {
    const auto* n = node(key);
    if (!n) return std::nullopt;
    const auto* t = n->as_table();
    if (!t) fail(key, fmt::format("expected a table, found {}", type_name(*n)));
    // A top-level table is named as the file writes it: "[model]", not "top level.model".
    table_reader r(*t, file_, context_ == top_level_context ? fmt::format("[{}]", key) : fmt::format("{}.{}", context_, key),
                   std::move(keys), lang_);
    r.tally_ = tally_;
    return r;
}

table_reader table_reader::element(std::string_view key, const toml::table& t, std::size_t index, std::vector<std::string> keys) const {
    std::string context;
    if (context_ == top_level_context) {
        context = fmt::format("[[{}]] {}", key, index);
    } else if (const auto open = context_.rfind("[["); open != std::string::npos) {
        // "[[panel]] 1" or "[[panel]] 1.x": the header is panel.KEY or panel.x.KEY.
        const auto close = context_.find("]]", open);
        const auto rest = context_.find_first_not_of("0123456789", close + 3);
        const std::string sub = rest == std::string::npos ? "" : context_.substr(rest);
        context = fmt::format("{}, [[{}{}.{}]] {}", context_, context_.substr(open + 2, close - open - 2), sub, key, index);
    } else if (context_.starts_with("[")) {
        // "[video]" or "[video].x": one table of its name, so the element's index says all.
        const auto close = context_.find(']');
        context = fmt::format("[[{}{}.{}]] {}", context_.substr(1, close - 1), context_.substr(close + 1), key, index);
    } else {
        context = fmt::format("{}, [[{}]] {}", context_, key, index);
    }
    table_reader r(t, file_, std::move(context), std::move(keys), lang_);
    r.tally_ = tally_;
    return r;
}

}  // namespace kyvadlo::scene
