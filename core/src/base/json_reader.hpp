#pragma once
// Typed, path-aware access to a parsed JSON document: every failure becomes
// one fur::Error naming the source, the JSON pointer, the value and the rule.

#include <fur/base/range.hpp>

#include <nlohmann/json.hpp>

#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fur::json {

// How deep arrays and objects may nest in any JSON the project reads
// (presets, glTF, stage files). nlohmann's dump(), tinygltf and our own
// traversals recurse once per level: a file nested 100,000 levels deep would
// overflow the stack, so it is refused before anything recurses.
inline constexpr int kMaxDepth = 128;

// Throws "source: line L, column C: nested deeper than 128 levels" at the
// first bracket past kMaxDepth. Brackets inside strings do not count.
void checkNesting(std::string_view text, std::string_view source);

// Parses text after checkNesting, turning a syntax error into
// "source: line L, column C: reason".
nlohmann::json parse(std::string_view text, std::string_view source);

// A JSON object or value together with where it is in the document.
class Node {
public:
    Node(const nlohmann::json& value, std::string path, std::string_view source)
        : m_value(&value), m_path(std::move(path)), m_source(source)
    {
    }

    const nlohmann::json& value() const { return *m_value; }
    const std::string& path() const { return m_path; }
    std::string_view source() const { return m_source; }
    bool isNull() const { return m_value->is_null(); }

    // Object access. `allowed` lists every key the object may have; anything
    // else is reported (typos in hand-written presets must not pass silently).
    void expectObject(std::initializer_list<std::string_view> allowed) const;
    void expectObject(std::span<const std::string_view> allowed) const;
    Node child(std::string_view key) const; // required key
    bool has(std::string_view key) const;
    Node element(std::size_t index) const;
    std::size_t arraySize() const; // throws unless an array

    double number(Range range) const; // finite, within range
    int integer(int min, int max) const;
    std::uint64_t unsignedInteger() const;
    bool boolean() const;
    std::string string() const;
    // One of `choices`; returns its index.
    std::size_t choice(std::span<const std::string_view> choices) const;
    std::vector<double> numbers(std::size_t count, Range range) const; // fixed-size array

    [[noreturn]] void fail(std::string_view reason) const;

private:
    const nlohmann::json* m_value;
    std::string m_path;
    std::string_view m_source;
};

// A document's "format" tag and "version" (stage and scene files): the tag
// exactly `format`, the version exactly `version`, else the place fails
// naming what it holds (a newer version: "a newer Fur Studio may read it").
void expectFormat(const Node& root, std::string_view format, int version);

// Short form for messages: the type and at most kExcerptLength characters
// of the value, written without visiting more of it than that.
inline constexpr std::size_t kExcerptLength = 60;
std::string describe(const nlohmann::json& value);
std::string formatRange(Range range);
// A number as messages write it: up to 10 significant digits.
std::string formatNumber(double v);

} // namespace fur::json
