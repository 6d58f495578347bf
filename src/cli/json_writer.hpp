// A minimal streaming JSON writer for the command line's --json outputs.
#pragma once

#include <cmath>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/compile.h>
#include <fmt/format.h>

namespace kyvadlo::cli {

class json_writer {
public:
    json_writer& begin_object() { return open('{'); }
    json_writer& end_object() { return close('}'); }
    json_writer& begin_array() { return open('['); }
    json_writer& end_array() { return close(']'); }
    json_writer& key(std::string_view k) {
        comma();
        quote(k);
        out_ += ':';
        after_key_ = true;
        return *this;
    }
    json_writer& value(double v) {
        comma();
        // JSON has no NaN or infinity: those are written as null. Formatted in place (a
        // temporary string a number was a tenth of `kyvadlo simulate -o x.json`'s CPU).
        if (std::isfinite(v))
            fmt::format_to(std::back_inserter(out_), FMT_COMPILE("{}"), v);
        else
            out_ += "null";
        return *this;
    }
    json_writer& value(std::size_t v) {
        comma();
        fmt::format_to(std::back_inserter(out_), "{}", v);
        return *this;
    }
    json_writer& value(bool v) {
        comma();
        out_ += v ? "true" : "false";
        return *this;
    }
    json_writer& value(std::string_view s) {
        comma();
        quote(s);
        return *this;
    }
    json_writer& value(const char* s) { return value(std::string_view(s)); }
    template <class T> json_writer& field(std::string_view k, const T& v) { return key(k).value(v); }
    const std::string& str() const { return out_; }
    // Room for `bytes` of output, so that a large document is written without regrowing.
    json_writer& reserve(std::size_t bytes) {
        out_.reserve(bytes);
        return *this;
    }

private:
    json_writer& open(char c) {
        comma();
        out_ += c;
        first_.push_back(true);
        return *this;
    }
    json_writer& close(char c) {
        out_ += c;
        first_.pop_back();
        return *this;
    }
    void comma() {
        if (after_key_) {
            after_key_ = false;
            return;
        }
        if (!first_.empty()) {
            if (!first_.back()) out_ += ',';
            first_.back() = false;
        }
    }
    void quote(std::string_view s) {
        out_ += '"';
        for (char ch : s) {
            switch (ch) {
            case '"': out_ += "\\\""; break;
            case '\\': out_ += "\\\\"; break;
            case '\n': out_ += "\\n"; break;
            case '\t': out_ += "\\t"; break;
            default:
                if (static_cast<unsigned char>(ch) < 0x20)
                    out_ += fmt::format("\\u{:04x}", static_cast<unsigned>(ch));
                else
                    out_ += ch;
            }
        }
        out_ += '"';
    }
    std::string out_;
    std::vector<bool> first_;
    bool after_key_ = false;
};

}  // namespace kyvadlo::cli
