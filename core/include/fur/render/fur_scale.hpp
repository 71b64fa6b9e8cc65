#pragma once
// What a preset's lengths mean on a mesh (docs/meshes.md, "Units"). A
// preset's lengths (shell thickness, wind sway and bend) are in preset
// units; one preset unit is a centimetre, so the original demo's box, 50
// units wide, is a 50 cm cube and its five presets keep their parity on it.
// FrameParams::furScale says how many mesh units one preset unit is: the fur
// is grown in preset units and carried to the mesh by it, so the same
// preset on a mesh 100 times larger at a 100 times larger scale gives the
// same image.

#include <fur/mesh/bounds.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace fur {

struct Mesh;

inline constexpr double kPresetUnitMetres = 0.01;
// The demo box's bounding-sphere radius in preset units: half its diagonal,
// 25 sqrt 3 (shapes.hpp, makeRoundedBox).
inline constexpr double kDemoBoxRadius = 43.30127018922193;

struct FurScale {
    enum class Mode {
        Fit,      // sized as the preset's fur is on the demo box: by the furred parts' bounding sphere
        RealSize, // by the mesh's unit (glTF: metres): real fur lengths on a real-sized model
        Value,    // `value` mesh units per preset unit
    };
    Mode mode = Mode::Fit;
    double value = 1.0;

    // Mesh units per preset unit for `mesh`; Fit goes by the bounds of the
    // parts with fur (`bareParts` sorted, fur/mesh/fur_parts.hpp's
    // furredBounds), so the props a character stands on do not lengthen it.
    double resolve(const Mesh& mesh, const std::vector<std::uint32_t>& bareParts = {}) const;
    bool operator==(const FurScale&) const = default;
};

// "fit", "real" or a number > 0; nullopt for anything else.
std::optional<FurScale> parseFurScale(const std::string& text);
std::string toString(const FurScale& scale);

// The default: real size for the built-in shapes (their unit is the preset
// unit, so 1: the demo's parity), fit for a mesh from a file, whose units
// may not be what it says.
FurScale defaultFurScale(const Mesh& mesh);

} // namespace fur
