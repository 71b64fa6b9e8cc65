#include "cli_options.hpp"

#include <charconv>
#include <cmath>

namespace furcli {

namespace {

bool parseInt(const std::string& text, int& value)
{
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    return ec == std::errc() && ptr == end && !text.empty();
}

} // namespace

std::pair<int, int> parseSize(const std::string& text, const std::string& what)
{
    const auto x = text.find('x');
    int w = 0, h = 0;
    if (x == std::string::npos || !parseInt(text.substr(0, x), w) || !parseInt(text.substr(x + 1), h))
        throw UsageError(what + ": expected WIDTHxHEIGHT, got '" + text + "'");
    if (w < 1 || h < 1 || w > 16384 || h > 16384)
        throw UsageError(what + ": " + text + " is outside 1x1 .. 16384x16384");
    return {w, h};
}

CLI::Validator sizeCheck()
{
    return CLI::Validator(
        [](std::string& text) -> std::string {
            try {
                parseSize(text, "size");
            } catch (const UsageError& e) {
                return e.what();
            }
            return {};
        },
        "");
}

CLI::Validator finiteCheck()
{
    return CLI::Validator(
        [](std::string& text) -> std::string {
            double v = 0.0;
            if (!CLI::detail::lexical_cast(text, v) || !std::isfinite(v))
                return "'" + text + "' is not a finite number";
            return {};
        },
        "");
}

} // namespace furcli
