#include "scene/overrides.hpp"

#include "core/error.hpp"
#include "core/quote.hpp"
#include "scene/toml_reader.hpp"

#include <algorithm>
#include <cctype>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace kyvadlo::scene {

namespace {

bool all_digits(std::string_view s) {
    return !s.empty() && s.size() <= 9 && std::all_of(s.begin(), s.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
}

const char* type_of(const toml::node& n) {
    if (n.is_table()) return "a table";
    if (n.is_array()) return "an array";
    if (n.is_string()) return "a string";
    if (n.is_boolean()) return "a boolean";
    if (n.is_number()) return "a number";
    return "a date or time";
}

bool array_of_tables(const toml::node& n) {
    const auto* a = n.as_array();
    return a && !a->empty() && a->is_array_of_tables();
}

// Moves `value` (keeping its source, "--set N") into `t` under `k`, replacing what is there.
void put(toml::table& t, const toml::key& k, toml::node& value) {
    value.visit([&](auto& v) { t.insert_or_assign(k, std::move(v)); });
}

void apply_one(toml::table& root, const std::string& set, const std::string& where) {
    const auto eq = set.find('=');
    const char* form = "KEY=VALUE, KEY a dotted scene key and VALUE a TOML value, e.g. --set video.size=[1280,720], "
                       "--set 'scene.title=\"Fan\"', --set panel.2.title='\"Linear\"'";
    if (eq == std::string::npos || set.find_first_not_of(" \t") == eq)
        throw usage_error(fmt::format("{}: '{}' is not {}", where, quote_input(set, 200), form));
    // One line is one key and its value: a newline would let one --set hold several keys or tables.
    if (set.find_first_of("\n\r") != std::string::npos)
        throw usage_error(fmt::format("{}: '{}' holds a line break; allowed: one line, {}", where, quote_input(set, 200), form));
    toml::table parsed;
    try {
        parsed = parse_toml_text(set, where);
    } catch (const usage_error& e) {
        throw usage_error(fmt::format("{} (--set takes {})", e.what(), form));
    }
    // The dotted key as toml++ read it: a chain of tables of one key each, down to the value.
    std::vector<std::pair<toml::key, toml::node*>> chain;
    toml::node* at = &parsed;
    while (auto* t = at->as_table()) {
        if ((at != &parsed && t->is_inline()) || t->size() != 1) break;
        const auto entry = t->begin();  // its pair lives in the iterator
        chain.emplace_back(entry->first, &entry->second);
        at = &entry->second;
    }
    std::string path;  // the key so far, as the message names it
    toml::table* table = &root;
    for (std::size_t i = 0; i < chain.size(); ++i) {
        const auto& [k, v] = chain[i];
        const std::string name(k.str());
        path += (path.empty() ? "" : ".") + name;
        const bool last = i + 1 == chain.size();
        if (last) {
            put(*table, k, *v);
            return;
        }
        toml::node* there = table->get(name);
        if (!there) {
            // Absent: the rest of the key comes in with its value (so its tables are located too),
            // unless it indexes an array of tables the scene does not have.
            for (std::size_t j = i + 1; j < chain.size(); ++j)
                if (all_digits(chain[j].first.str()))
                    throw usage_error(fmt::format("{}: {}: the scene has no {} to index; an index (from 1) is allowed only into an array "
                                                  "of tables, such as panel.2.title for the second [[panel]]",
                                                  where, path + "." + std::string(chain[j].first.str()), path));
            put(*table, k, *v);
            return;
        }
        if (auto* t = there->as_table()) {
            table = t;
            continue;
        }
        if (array_of_tables(*there)) {
            auto& arr = *there->as_array();
            const std::string index(chain[i + 1].first.str());
            if (!all_digits(index) || std::stoul(index) < 1 || std::stoul(index) > arr.size() || i + 2 >= chain.size())
                throw usage_error(fmt::format("{}: {}: the scene's [[{}]] is {} table{}: give one's index, from 1 to {}, and its key "
                                              "({}.1.KEY)",
                                              where, path + (i + 1 < chain.size() ? "." + index : ""), path, arr.size(),
                                              arr.size() == 1 ? "" : "s", arr.size(), path));
            table = arr.get(std::stoul(index) - 1)->as_table();
            path += "." + index;
            ++i;
            continue;
        }
        throw usage_error(fmt::format("{}: {}: the scene's {} is {}, not a table: it has no keys to set", where, path, path, type_of(*there)));
    }
    // No dotted key reached a value: the text was a table header or an empty key.
    throw usage_error(fmt::format("{}: '{}' is not {}", where, quote_input(set, 200), form));
}

}  // namespace

void apply_overrides(toml::table& root, const std::vector<std::string>& sets) {
    for (std::size_t i = 0; i < sets.size(); ++i) apply_one(root, sets[i], fmt::format("{}{}", override_source_prefix, i + 1));
}

}  // namespace kyvadlo::scene
