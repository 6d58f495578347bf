// Running a command line: parse, run the chosen command, and map what went wrong to the exit
// status (2: what the user asked for is wrong; 1: a computation failed; 130: interrupted).
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace kyvadlo::cli {

int run_cli(int argc, char** argv, const std::function<void(CLI::App&)>& add_commands);

// Runs the executable `name` beside this one with the same argv, SIGINT and SIGTERM blocked
// until its run_cli installs its handlers (a signal in between waits for them). Returns only if
// exec fails, after printing why: the caller exits 1.
void exec_beside(const char* name, char** argv);

}  // namespace kyvadlo::cli
