#include "base/json_reader.hpp"

#include <fur/base/error.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace fur::json {

namespace {

// nlohmann reports a byte offset; people want line and column.
std::string lineAndColumn(std::string_view text, std::size_t byte)
{
    byte = std::min(byte, text.size());
    std::size_t line = 1;
    std::size_t column = 1;
    for (std::size_t i = 0; i + 1 < byte; ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

} // namespace

std::string formatNumber(double v)
{
    std::ostringstream s;
    s.precision(10);
    s << v;
    return s.str();
}

namespace {

// The first bytes of UTF-8 `text`, at most `limit`, cut before a
// character's continuation bytes: a cut inside a character would leave
// invalid UTF-8, which nlohmann's dump() refuses with an exception (the
// fuzzer's find: a string whose 61st byte continued a two-byte character).
std::string utf8Prefix(const std::string& text, std::size_t limit)
{
    if (text.size() <= limit)
        return text;
    std::size_t end = limit;
    while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0u) == 0x80u)
        --end;
    return text.substr(0, end);
}

// Appends value to out until out holds `limit` characters. Each level adds
// at least one character, so it recurses at most `limit` deep whatever the
// value's depth, and reads no more of a huge array than it prints.
void appendExcerpt(const nlohmann::json& value, std::string& out, std::size_t limit)
{
    if (out.size() >= limit)
        return;
    if (value.is_structured()) {
        const bool object = value.is_object();
        out += object ? '{' : '[';
        bool first = true;
        for (auto it = value.begin(); it != value.end() && out.size() < limit; ++it) {
            if (!first)
                out += ',';
            first = false;
            if (object)
                out += nlohmann::json(it.key()).dump() + ':';
            appendExcerpt(it.value(), out, limit);
        }
        out += object ? '}' : ']';
        return;
    }
    const std::string text =
        value.is_string() && value.get_ref<const std::string&>().size() > limit
            ? nlohmann::json(utf8Prefix(value.get_ref<const std::string&>(), limit)).dump()
            : value.dump();
    out += text;
}

} // namespace

void checkNesting(std::string_view text, std::string_view source)
{
    int depth = 0;
    bool inString = false;
    bool escaped = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (inString) {
            if (escaped)
                escaped = false;
            else if (c == '\\')
                escaped = true;
            else if (c == '"')
                inString = false;
        } else if (c == '"') {
            inString = true;
        } else if (c == '[' || c == '{') {
            if (++depth > kMaxDepth)
                throw Error::at(source, lineAndColumn(text, i + 1),
                                "JSON nested deeper than " + std::to_string(kMaxDepth) + " levels");
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
}

nlohmann::json parse(std::string_view text, std::string_view source)
{
    checkNesting(text, source);
    try {
        return nlohmann::json::parse(text.begin(), text.end());
    } catch (const nlohmann::json::parse_error& e) {
        // e.what() is "[json.exception...] parse error at line L, column C: reason";
        // keep the reason, the position comes from the byte offset below.
        std::string reason = e.what();
        if (const auto column = reason.find("column "); column != std::string::npos)
            if (const auto colon = reason.find(": ", column); colon != std::string::npos)
                reason = reason.substr(colon + 2);
        throw Error::at(source, lineAndColumn(text, e.byte), "JSON syntax error: " + reason);
    } catch (const nlohmann::json::exception& e) {
        // Not a syntax error but still unreadable, e.g. out_of_range 406 for
        // a number too large for a double ("1e400"); found by the fuzzer.
        std::string reason = e.what();
        if (const auto bracket = reason.find("] "); bracket != std::string::npos)
            reason = reason.substr(bracket + 2);
        throw Error::at(source, "", "JSON: " + reason);
    }
}

std::string describe(const nlohmann::json& value)
{
    std::string text;
    appendExcerpt(value, text, kExcerptLength + 1);
    if (text.size() > kExcerptLength)
        text = utf8Prefix(text, kExcerptLength - 3) + "...";
    return std::string(value.type_name()) + " " + text;
}

std::string formatRange(Range range)
{
    return "[" + formatNumber(range.min) + ", " + formatNumber(range.max) + "]";
}

void Node::fail(std::string_view reason) const
{
    throw Error::at(m_source, m_path.empty() ? "/" : m_path, reason);
}

void Node::expectObject(std::initializer_list<std::string_view> allowed) const
{
    expectObject(std::span<const std::string_view>(allowed.begin(), allowed.size()));
}

void Node::expectObject(std::span<const std::string_view> allowed) const
{
    if (!m_value->is_object())
        fail("expected an object, got " + describe(*m_value));
    for (const auto& item : m_value->items()) {
        if (std::find(allowed.begin(), allowed.end(), item.key()) == allowed.end()) {
            std::string list;
            for (std::string_view a : allowed)
                list += (list.empty() ? "" : ", ") + std::string(a);
            Node(item.value(), m_path + "/" + item.key(), m_source)
                .fail("unknown key '" + item.key() + "' (allowed: " + list + ")");
        }
    }
}

bool Node::has(std::string_view key) const
{
    return m_value->is_object() && m_value->contains(key);
}

Node Node::child(std::string_view key) const
{
    if (!m_value->is_object())
        fail("expected an object, got " + describe(*m_value));
    const auto it = m_value->find(key);
    if (it == m_value->end())
        fail("missing required key '" + std::string(key) + "'");
    return Node(*it, m_path + "/" + std::string(key), m_source);
}

std::size_t Node::arraySize() const
{
    if (!m_value->is_array())
        fail("expected an array, got " + describe(*m_value));
    return m_value->size();
}

Node Node::element(std::size_t index) const
{
    return Node(m_value->at(index), m_path + "/" + std::to_string(index), m_source);
}

double Node::number(Range range) const
{
    if (!m_value->is_number())
        fail("expected a number in " + formatRange(range) + ", got " + describe(*m_value));
    const double v = m_value->get<double>();
    if (!std::isfinite(v) || v < range.min || v > range.max)
        fail(formatNumber(v) + " is outside the allowed range " + formatRange(range));
    return v;
}

int Node::integer(int min, int max) const
{
    const std::string allowed = "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
    if (!m_value->is_number())
        fail("expected " + allowed + ", got " + describe(*m_value));
    const double v = m_value->get<double>();
    if (v != std::floor(v))
        fail(formatNumber(v) + " is not an integer; expected " + allowed);
    if (v < min || v > max)
        fail(formatNumber(v) + " is outside the allowed range [" + std::to_string(min) + ", " +
             std::to_string(max) + "]");
    return static_cast<int>(v);
}

std::uint64_t Node::unsignedInteger() const
{
    if (!m_value->is_number_unsigned())
        fail("expected a non-negative integer, got " + describe(*m_value));
    return m_value->get<std::uint64_t>();
}

bool Node::boolean() const
{
    if (!m_value->is_boolean())
        fail("expected true or false, got " + describe(*m_value));
    return m_value->get<bool>();
}

std::string Node::string() const
{
    if (!m_value->is_string())
        fail("expected a string, got " + describe(*m_value));
    return m_value->get<std::string>();
}

std::size_t Node::choice(std::span<const std::string_view> choices) const
{
    std::string list;
    for (std::string_view c : choices)
        list += (list.empty() ? "\"" : ", \"") + std::string(c) + "\"";
    if (!m_value->is_string())
        fail("expected one of " + list + ", got " + describe(*m_value));
    const std::string s = m_value->get<std::string>();
    const auto it = std::find(choices.begin(), choices.end(), s);
    if (it == choices.end())
        fail("\"" + s + "\" is not one of " + list);
    return static_cast<std::size_t>(it - choices.begin());
}

std::vector<double> Node::numbers(std::size_t count, Range range) const
{
    if (!m_value->is_array() || m_value->size() != count)
        fail("expected an array of " + std::to_string(count) + " numbers, got " + describe(*m_value));
    std::vector<double> out;
    for (std::size_t i = 0; i < count; ++i)
        out.push_back(element(i).number(range));
    return out;
}

void expectFormat(const Node& root, std::string_view format, int version)
{
    if (root.child("format").string() != format)
        root.child("format").fail("expected \"" + std::string(format) + "\", got " +
                                  describe(root.child("format").value()));
    if (root.child("version").integer(0, 1 << 30) != version)
        root.child("version").fail("version " + root.child("version").value().dump() +
                                   " is not supported (this build reads version " + std::to_string(version) +
                                   "; a newer Fur Studio may read it)");
}

} // namespace fur::json
