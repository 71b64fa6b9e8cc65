#include "arguments.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace furcli {

Arguments::Arguments(int argc, char** argv, int first)
{
    for (int i = first; i < argc; ++i) {
        const std::string a = argv[i];
        // "--name=value" is read as "--name" "value".
        const auto eq = a.find('=');
        if (a.rfind("--", 0) == 0 && eq != std::string::npos) {
            m_args.push_back(a.substr(0, eq));
            m_args.push_back(a.substr(eq + 1));
        } else {
            m_args.push_back(a);
        }
    }
    m_used.assign(m_args.size(), false);
}

std::optional<std::string> Arguments::option(const std::string& name)
{
    std::optional<std::string> value;
    for (const std::string& v : options(name))
        value = v;
    return value;
}

std::vector<std::string> Arguments::options(const std::string& name)
{
    std::vector<std::string> values;
    for (std::size_t i = 0; i < m_args.size(); ++i) {
        if (!m_used[i] && m_args[i] == name) {
            if (i + 1 >= m_args.size())
                throw UsageError(name + " needs a value");
            m_used[i] = m_used[i + 1] = true;
            values.push_back(m_args[i + 1]);
            ++i;
        }
    }
    return values;
}

bool Arguments::flag(const std::string& name)
{
    bool found = false;
    for (std::size_t i = 0; i < m_args.size(); ++i)
        if (!m_used[i] && m_args[i] == name)
            m_used[i] = found = true;
    return found;
}

std::vector<std::string> Arguments::positionals()
{
    std::vector<std::string> out;
    for (std::size_t i = 0; i < m_args.size(); ++i) {
        if (m_used[i])
            continue;
        if (m_args[i].rfind("--", 0) == 0)
            throw UsageError("unknown option " + m_args[i]);
        out.push_back(m_args[i]);
    }
    return out;
}

double parseNumber(const std::string& text, const std::string& what)
{
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v))
        throw UsageError(what + ": '" + text + "' is not a number");
    return v;
}

int parseInteger(const std::string& text, const std::string& what)
{
    char* end = nullptr;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || end != text.c_str() + text.size() || v < -1000000000L || v > 1000000000L)
        throw UsageError(what + ": '" + text + "' is not an integer");
    return int(v);
}

std::vector<double> parseList(const std::string& text, std::size_t count, const std::string& what)
{
    std::vector<double> values;
    std::stringstream s(text);
    std::string item;
    while (std::getline(s, item, ','))
        values.push_back(parseNumber(item, what));
    if (values.size() != count)
        throw UsageError(what + ": expected " + std::to_string(count) + " comma-separated numbers, got '" +
                         text + "'");
    return values;
}

std::pair<int, int> parseSize(const std::string& text, const std::string& what)
{
    const auto x = text.find('x');
    if (x == std::string::npos)
        throw UsageError(what + ": expected WIDTHxHEIGHT, got '" + text + "'");
    const int w = parseInteger(text.substr(0, x), what);
    const int h = parseInteger(text.substr(x + 1), what);
    if (w < 1 || h < 1 || w > 16384 || h > 16384)
        throw UsageError(what + ": " + text + " is outside 1x1 .. 16384x16384");
    return {w, h};
}

} // namespace furcli
