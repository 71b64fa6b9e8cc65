#pragma once
// A small command-line reader: "--name value" options, "--flag" switches and
// positional arguments, with an error for anything it was not asked about.

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace furcli {

class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class Arguments {
public:
    Arguments(int argc, char** argv, int first);

    // Takes "--name VALUE" (or "--name=VALUE") if present; the last one wins.
    std::optional<std::string> option(const std::string& name);
    // Every occurrence of a repeatable option, in order.
    std::vector<std::string> options(const std::string& name);
    bool flag(const std::string& name);
    // What is left that does not start with "--"; call after all options and
    // flags were taken. Throws UsageError for any unknown "--" argument.
    std::vector<std::string> positionals();

private:
    std::vector<std::string> m_args;
    std::vector<bool> m_used;
};

double parseNumber(const std::string& text, const std::string& what);
int parseInteger(const std::string& text, const std::string& what);
// "a,b,c" with exactly `count` numbers.
std::vector<double> parseList(const std::string& text, std::size_t count, const std::string& what);
// "1280x720".
std::pair<int, int> parseSize(const std::string& text, const std::string& what);

} // namespace furcli
