#pragma once
// Every preset field described once: its JSON path, type, range, presence,
// one-line meaning and editor control. The preset reader and writer
// (preset_io.cpp), validatePreset, the editor's parameter rows and the field
// table of docs/preset-format.md are all made from presetFields(); adding a
// field is one entry in preset_fields.cpp plus its use.

#include <fur/base/range.hpp>
#include <fur/preset/preset.hpp>

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fur {

enum class FieldType {
    Text,    // a string (the name)
    Bool,    // true or false
    Integer, // a whole number within the range
    Number,  // a finite number within the range
    Choice,  // one of `choices`, stored as its index
    Vector,  // [x, y] or [x, y, z], each component within the range
    Colour,  // [r, g, b], each within the range
    Stops,   // the colour ramp's stops (1 to kMaxRampStops of {position, rgba})
    Slot,    // a texture slot (docs/preset-format.md, "Texture slots")
};

enum class FieldPresence {
    Required, // in its object whenever the object is there; always written
    Optional, // absent: the default; written whenever its object is
    WhenSet,  // absent: the default; written only when it differs from it, so
              // files from before the field stay byte for byte as they were
};

// How the editor's parameter panel shows a field.
enum class EditorRow {
    Generated, // a row made from this entry: number, check box, choice, colour or slot
    Custom,    // a row the panel builds by hand (a derived control: the fur length, the wind's azimuth)
    None,      // no row of its own (the ramp's interpolation lives in the ramp editor)
};

struct EditorControl {
    std::string_view group{}; // the panel's group box
    std::string_view label{}; // a vector's label has "%1" for its component (U, V)
    // The control's object name: stable, for tests, settings and undo merging.
    // A vector's components are key + ".u"/".v" (Vector of 2) or ".x"/".y"/".z".
    std::string_view key{};
    double sliderMin = 0.0;
    double sliderMax = 1.0;
    int decimals = 3;
    bool logarithmic = false;
    std::string_view suffix{};
    std::span<const std::string_view> choiceLabels{}; // Choice: what the user reads, in `choices` order
    TextureUse slotUse = TextureUse::Diffuse;         // Slot: which generators and thumbnails it offers
    EditorRow row = EditorRow::Generated;
};

struct PresetField {
    std::string_view path{}; // JSON pointer from the file's root: "/shells/layers"
    FieldType type = FieldType::Number;
    FieldPresence presence = FieldPresence::Required;
    Range range{0.0, 1.0};                       // Integer, Number, and each component of Vector and Colour
    int components = 1;                          // Vector and Colour: 2 or 3
    std::span<const std::string_view> choices{}; // Choice: the JSON names, in the enum's order
    std::string_view meaning{};                  // one line: the docs' table and the editor's tooltip
    // Bool, Integer, Number, Choice (its index) and each component of Vector and Colour.
    double (*get)(const Preset&, int component) = nullptr;
    void (*set)(Preset&, int component, double value) = nullptr;
    TextureSlot TextureSettings::*slot = nullptr; // Slot
    bool meshSourceAllowed = false;               // Slot: may take {"source": "mesh"}
    bool strandChannelAllowed = false;            // Slot: may read a file's channel "strand"
    bool colourSpaceAllowed = false;              // Slot: holds colour, may say its "colourSpace"
    bool nullIsMeshDown =
        false; // Vector: JSON null stands for (0, 0, 0), the mesh's down; a zero array is refused
    EditorControl editor;
};

// An object directly under the root whose fields are all optional together:
// absent, each takes its default; written only when one of them differs.
struct PresetBlock {
    std::string_view path{}; // "/shading"
    std::string_view meaning{};
    // A block holding only this key, read as a value for which `alone` holds,
    // leaves the rest at their defaults ({"model": "unlit"}); empty: none.
    std::string_view aloneKey{};
    bool (*alone)(const Preset&) = nullptr;
};

// Every field, in the order a preset file writes them.
std::span<const PresetField> presetFields();
std::span<const PresetBlock> presetBlocks();
const PresetField* findPresetField(std::string_view path);
// Whether a JSON pointer lies inside the object at `prefix` ("" for the
// root): "/shading/wrap" under "/shading", not "/shadingX" nor "/shading".
bool pathIsUnder(std::string_view path, std::string_view prefix);
// The optional block a path lies in, or nullptr.
const PresetBlock* presetBlockOf(std::string_view path);

// A field's value compared with Preset{}'s.
bool fieldIsDefault(const PresetField& field, const Preset& preset);
// Whether the writer writes the field for this preset.
bool fieldIsWritten(const PresetField& field, const Preset& preset);

// One rule broken: where (a JSON pointer) and why.
struct PresetProblem {
    std::string path;
    std::string reason;
};
// Every rule a preset file is read by, on a Preset in memory: each field's
// type and range, the slots' own rules and the rules across fields. The
// reader checks the slots' and the cross-field ones by this same code.
std::vector<PresetProblem> presetProblems(const Preset& preset);
// Throws fur::Error "source: /path: reason" for the first problem. The
// renderer's setPreset and the editor's edits call it: a value the file
// format refuses is refused everywhere.
void validatePreset(const Preset& preset, std::string_view source);

// The field table of docs/preset-format.md (Markdown), made from presetFields().
std::string presetFieldsMarkdown();

} // namespace fur
