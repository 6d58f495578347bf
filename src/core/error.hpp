// kyvadlo's error vocabulary: every error that reaches a user is one of these.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace kyvadlo {

// Where a user-supplied value came from: a scene file position or a command-line option.
struct file_loc {
    std::string file;  // file name, or "" for a command-line value
    int line = 0;      // 1-based; 0 when unknown
    int column = 0;    // 1-based; 0 when unknown
    std::string str() const;
};

// Base of all kyvadlo errors.
class error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The user asked for something invalid (bad option, bad value, bad scene). Exit status 2.
class usage_error : public error {
public:
    using error::error;
};

// A computation could not be carried out (integration stalled, NaN, step underflow). Exit 1.
class numeric_error : public error {
public:
    using error::error;
};

}  // namespace kyvadlo

namespace kyvadlo {

// A named parameter has a value outside what is allowed. The front end (command line or
// scene file) says where the value came from; this error says what and what is allowed.
class value_error : public usage_error {
public:
    value_error(std::string name, std::string value, std::string allowed)
        : usage_error(name + " = " + value + ": allowed: " + allowed), name_(std::move(name)),
          value_(std::move(value)), allowed_(std::move(allowed)) {}
    const std::string& name() const { return name_; }
    const std::string& value() const { return value_; }
    const std::string& allowed() const { return allowed_; }

private:
    std::string name_;
    std::string value_;
    std::string allowed_;
};

}  // namespace kyvadlo
