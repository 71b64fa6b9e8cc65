#pragma once
// What the `fur` subcommands share on top of CLI11: the usage error, the
// checks for option values CLI11 has no type for (WxH, finite numbers), and
// the form each subcommand takes.

#include <CLI/CLI.hpp>

#include <functional>
#include <stdexcept>
#include <string>
#include <utility>

namespace furcli {

// A command line that parses but does not make sense (exit code 2, like a
// CLI11 parse error).
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// One subcommand: its CLI11 definition (options, help) and what it does once
// parsed. The options live in the closure.
struct Command {
    CLI::App* app = nullptr;
    std::function<int()> run;
};

// "1280x720" within 1x1 .. 16384x16384; throws UsageError naming `what`.
std::pair<int, int> parseSize(const std::string& text, const std::string& what);

// CLI11 checks: a WIDTHxHEIGHT size, a finite number.
CLI::Validator sizeCheck();
CLI::Validator finiteCheck();

} // namespace furcli
