#pragma once
// A fur material: everything a preset file carries. The defaults reproduce
// the original WebGL 2 demo's formulas (docs/design.md, "The original demo"); everything beyond it
// (§4) is neutral by default so parity holds.

#include <fur/base/range.hpp>
#include <fur/image/colour_space.hpp>
#include <fur/image/image_io.hpp>
#include <fur/preset/colour_ramp.hpp>
#include <fur/preset/shading.hpp>
#include <fur/texture/texture_generator.hpp>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <optional>
#include <string>

namespace fur {

struct ShellSettings {
    int layers = 20;               // authored shell count N
    double thickness = 0.15;       // distance between shells, mesh units
    bool opacityCorrection = true; // alpha' = 1 - (1 - a)^(N/M) when M shells are drawn
    // Shells drawn (M) for the N authored: 0 draws N (or the LOD rule's
    // count). The fur's length (layers x thickness) and look stay; only the
    // sampling changes, as fur render --shells does (an override wins).
    int count = 0;
    // The shells of back-facing triangles not drawn: on a closed mesh they
    // lie behind its near side but for what reaches past the outline, so
    // this is faster at an error there (docs/benchmarks.md, "Where a shell
    // fragment's time goes"); on an open mesh its back shows bald.
    bool cullBackFaces = false;

    double length() const { return layers * thickness; }

    bool operator==(const ShellSettings&) const = default;
};

// A texture slot is either a file (stored relative to the preset file) or a
// procedural generator; an empty slot means "none" (white diffuse, opaque mask,
// unit length). The diffuse slot can also take the mesh's own colour
// (Kind::Mesh, {"source": "mesh"}): each furred part's material base colour
// (factor times texture, fur/material/base_colours.hpp); on a mesh without
// materials (the built-in shapes) that is white, as an empty slot.
struct TextureSlot {
    enum class Kind { None, File, Generator, Mesh };
    Kind kind = Kind::None;
    std::string file; // as written in the preset: relative to the preset's folder, or absolute
    GeneratorSpec generator;
    MaskChannel channel = MaskChannel::Auto; // for alpha and length maps read from files
    // A colour slot's (the diffuse's) values from a file or a generator, as
    // lit presets decode them (docs/shading.md, "Linear light"); an HDR
    // image is linear whatever this says. Data slots (masks, length,
    // direction) are never decoded. Written only when linear.
    ColourSpace colourSpace = ColourSpace::Srgb;

    bool operator==(const TextureSlot&) const = default;
    static TextureSlot fromFile(std::string path)
    {
        return {Kind::File, std::move(path), {}, MaskChannel::Auto};
    }
    static TextureSlot fromGenerator(GeneratorSpec spec)
    {
        return {Kind::Generator, {}, std::move(spec), MaskChannel::Auto};
    }
    static TextureSlot fromMesh() { return {Kind::Mesh, {}, {}, MaskChannel::Auto}; }
};

enum class TextureProjection {
    Uv,        // at the mesh's UVs (the original demo's)
    Triplanar, // on the axis planes of the rest-pose position, blended by the normal
};

struct TextureSettings {
    TextureSlot diffuse;
    TextureSlot alpha;  // strand mask
    TextureSlot length; // length map, used when LengthSettings::source is Texture
    // Strand direction (grooming, GroomSettings): a tangent-space flow map
    // read with the mesh's own UVs, red along +T (the UV's u), green along
    // +B (v), 0.5 = no bend; written only when set.
    TextureSlot direction;
    glm::dvec2 uvScale{1.0};
    glm::dvec2 uvOffset{0.0};
    // Tiling by real size (docs/meshes.md, "Tiling by real size"): preset
    // units (centimetres) on the surface per repeat of the tiled slots, each
    // UV island scaled by its own size (fur/mesh/uv_islands.hpp), uvScale
    // unused; 0: per UV, by uvScale (the original demo's). Written only when set.
    double tileSize = 0.0;
    // How the tiled slots are laid on the surface (docs/meshes.md,
    // "Triplanar projection"): at the mesh's UVs (tiled as above), or on the
    // three axis planes of the rest pose, tileSize per repeat, blended by
    // the normal's components to the power triplanarSharpness: no UVs, no
    // seams. Triplanar needs a tileSize. Both written only when set.
    TextureProjection projection = TextureProjection::Uv;
    double triplanarSharpness = 4.0;
    bool tilesBySize() const { return tileSize > 0.0; }
    bool triplanar() const { return tilesBySize() && projection == TextureProjection::Triplanar; }
    // By real size at the mesh's UVs: each UV island scaled by its own size.
    bool tilesByIsland() const { return tilesBySize() && projection == TextureProjection::Uv; }
    bool mipmaps = false; // the original demo: linear filtering, no mipmaps

    bool operator==(const TextureSettings&) const = default;
};

struct WindSettings {
    double waveScale = 0.5;              // amplitude of the original demo's per-vertex sway
    double stiffness = 2.75;             // sway and bend weighted by pow(layerCoeff, stiffness)
    double wavePeriod = 1.5;             // seconds per sway cycle
    double gustPeriod = 8.31;            // seconds per gust cycle
    double gustDepth = 0.6;              // sway scale runs between 1 - depth and 1 (demo: 0.4 .. 1.0)
    glm::dvec3 direction{1.0, 0.0, 0.0}; // directional wind, model space (normalised when used)
    double strength = 0.0;               // bend along direction at the tips, mesh units; 0 = off
    double speed = 1.0;                  // animation speed multiplier

    bool operator==(const WindSettings&) const = default;
    // True when neither the sway nor the directional wind moves anything.
    bool still() const { return waveScale == 0.0 && strength == 0.0; }
};

// Strands lag behind the surface's own motion (an animated mesh): a bend
// of -strength x the surface velocity (preset units per second), at most
// maxBend long, weighted by height with the wind's stiffness. Evaluated
// from the pose now and kMotionSampleSeconds before, so a frame depends
// only on its time (docs/meshes.md).
struct MotionSettings {
    double strength = 0.0; // seconds: the bend is this times the speed; 0 = off
    double maxBend = 10.0; // preset units

    bool operator==(const MotionSettings&) const = default;
    bool on() const { return strength > 0.0 && maxBend > 0.0; }
};
// The interval the surface velocity is taken over: one frame at 30 Hz.
inline constexpr double kMotionSampleSeconds = 1.0 / 30.0;

// Grooming (docs/grooming.md): a strand is a curve of unit direction
// integrated from its root, so bends keep its length. Its direction at
// height h in [0, 1] starts as the normal, turns towards the direction map's
// vector m (in the tangent plane) by strength x |m| x 90 degrees x h^profile,
// then towards gravity by gravity x h^stiffness (the wind's) of the angle
// left to it; the motion bend and the wind's displacement follow, as before.
struct GroomSettings {
    double strength = 0.0; // the direction map's bend at the tip: 1 = a full-length vector turns 90 degrees
    double profile = 1.0;  // how the bend grows with height: angle ~ h^profile
    double gravity = 0.0;  // the fraction of the way to hanging along gravityDirection, at the tip
    // World space, normalised when used; (0, 0, 0): the mesh's up axis reversed.
    glm::dvec3 gravityDirection{0.0};

    bool operator==(const GroomSettings&) const = default;
    bool combs() const { return strength > 0.0; }
    bool hangs() const { return gravity > 0.0; }
    bool on() const { return combs() || hangs(); }
};

// The strands' shape (docs/strand-shape.md): what a shell fragment covers
// at its height h, from the strand mask's channels (R the cross-section's
// profile, 1 at a strand's centre; G a random value per strand; B a second
// one). The default changes nothing: the mask's red is the alpha, as in the
// original demo. Written only when set.
struct StrandSettings {
    double rootThickness = 1.0;   // taper: the share of the profile covered at the root, (0, 1]
    double tipThickness = 1.0;    // ... at the strand's own tip
    double lengthVariation = 0.0; // strands end at height 1 - lengthVariation x G
    double density = 1.0;         // the mask tiles this many times finer than the diffuse
    double curlRadius = 0.0;      // curl: the cross-section moves on a circle of this radius (mask texels)
    double curlTurns = 0.0;       // ... this many times round over the fur's length
    double clumping = 0.0;        // strands drawn towards their clump's centre: 1 meets it at the tip
    double clumps = 8.0;          // clumps across one tile of the mask
    // Each clump's centre lies at a random place in its cell of the
    // clumps x clumps grid (a Worley pattern), drawn from this seed.
    int clumpSeed = 1;

    bool operator==(const StrandSettings&) const = default;
    // Anything but the default shapes the strands (the seed alone does not).
    bool shaped() const
    {
        StrandSettings s = *this;
        s.clumpSeed = StrandSettings{}.clumpSeed;
        return !(s == StrandSettings{});
    }
};

// Fins (docs/strand-shape.md, "Fins"): a quad on each of the fur's mesh
// edges, rising from the edge along the strands to the fur's length, that
// shows the strands near the edge seen from the side. It fades in as the
// surface turns edge-on, by (1 - |N.V|)^fade, so it shows only near
// silhouettes, where shells are seen as separate slices.
struct FinSettings {
    double strength = 0.0; // the fins' opacity at a silhouette; 0: no fins (the demo)
    double fade = 4.0;     // the exponent on 1 - |N.V|: higher keeps fins closer to the silhouette

    bool operator==(const FinSettings&) const = default;
    bool on() const { return strength > 0.0; }
};

enum class LengthSource {
    None,    // every hair has the full length
    Vertex,  // the mesh's per-vertex length factors (glTF COLOR_0 or _FURLENGTH)
    Texture, // the length texture slot, sampled at each vertex's UV
};

// Which UVs read the length map.
enum class LengthMapSpace {
    Tiled, // the preset's uvScale/uvOffset, like the strand mask (a repeating pattern)
    Mesh,  // the mesh's own UVs, like the direction map: one value per place (a painted map)
};

struct LengthSettings {
    LengthSource source = LengthSource::None;
    double scale = 1.0;                              // multiplies every length factor
    LengthMapSpace mapSpace = LengthMapSpace::Tiled; // written only when Mesh

    bool operator==(const LengthSettings&) const = default;
};

struct LodSettings {
    bool enabled = false; // off: always draw the authored count (exact parity)
    int minShells = 4;    // never fewer view-ray shells than this (nor more than authored)
    double shellsPerPixel =
        4.0; // shells per pixel of projected fur depth (chosen from fur bench, docs/benchmarks.md)
    // Far fur: where a plain preset's fur is at most prefilterDepth pixels
    // deep on screen, prefiltered layers (fur/render/prefiltered_shells.hpp),
    // each standing for at most prefilterParallax pixels of that depth:
    // ceil(fur depth / prefilterParallax) of them, while that is fewer than
    // authored, from 2 of them on read by one drawn shell (stacked,
    // kStackedFromLayers). Either 0: never (the
    // view-ray groups). Chosen from fur bench (docs/benchmarks.md).
    double prefilterDepth = 4.5;
    double prefilterParallax = 1.5;
    // Close-ups (docs/preset-format.md, "Close-ups add shells"), with the
    // rule on or off: where the fur's depth on screen is more than this many
    // pixels per authored shell, ceil(depth / maxPixelsPerShell) shells,
    // opacity corrected and blended in half float, at most maxShells (0: 4x
    // authored, at most 128). 0: never more than authored.
    double maxPixelsPerShell = 4.0;
    int maxShells = 0;

    bool operator==(const LodSettings&) const = default;
};

struct Preset {
    std::string name = "Untitled";
    ShellSettings shells;
    ColourRamp ramp = ColourRamp::twoStop({0.0, 0.0, 0.0, 1.0}, {1.0, 1.0, 1.0, 0.0});
    TextureSettings textures;
    WindSettings wind;
    LengthSettings length;
    LodSettings lod;
    ShadingSettings shading; // unlit unless the file has a "shading" block
    MotionSettings motion;   // off unless the file has a "motion" block
    GroomSettings groom;     // off unless the file has a "groom" block
    StrandSettings strand;   // the demo's flat mask unless the file has a "strand" block
    FinSettings fins;        // none unless the file has a "fins" block

    bool operator==(const Preset&) const = default;
};

// Allowed ranges: the preset field table's (fur/preset/preset_fields.hpp),
// which the reader, validatePreset and the editor's controls go by.
namespace limits {
constexpr int kMinLayers = 1;
constexpr int kMaxLayers = 256;
constexpr Range kThickness{1e-6, 1e4};
constexpr Range kColourValue{-16.0, 16.0};
constexpr Range kUvScale{1e-3, 1e3};
constexpr Range kUvOffset{-1e3, 1e3};
constexpr Range kTileSize{0.0, 1e4};
constexpr Range kTriplanarSharpness{1.0, 64.0};
constexpr Range kMaxPixelsPerShell{0.0, 1024.0};
constexpr Range kMaxShells{0.0, double(kMaxLayers)};
constexpr Range kWaveScale{0.0, 1e4};
constexpr Range kStiffness{0.0, 16.0};
constexpr Range kPeriod{1e-3, 1e5};
constexpr Range kGustDepth{0.0, 1.0};
constexpr Range kWindStrength{0.0, 1e4};
constexpr Range kSpeed{0.0, 100.0};
constexpr Range kLengthScale{0.0, 100.0};
constexpr Range kShellsPerPixel{0.01, 16.0};
constexpr Range kPrefilterDepth{0.0, 1024.0};
constexpr Range kPrefilterParallax{0.0, 64.0};
constexpr Range kMotionStrength{0.0, 10.0};
constexpr Range kMotionMaxBend{0.0, 1e4};
constexpr Range kGroomStrength{0.0, 1.0};
constexpr Range kGroomProfile{0.25, 4.0};
constexpr Range kGravity{0.0, 1.0};
constexpr Range kStrandThickness{0.01, 1.0};
constexpr Range kLengthVariation{0.0, 1.0};
constexpr Range kStrandDensity{0.125, 16.0};
constexpr Range kCurlRadius{0.0, 16.0};
constexpr Range kCurlTurns{0.0, 16.0};
constexpr Range kClumping{0.0, 1.0};
constexpr Range kClumps{1.0, 128.0};
constexpr Range kFinStrength{0.0, 1.0};
constexpr Range kFinFade{0.5, 32.0};
} // namespace limits

} // namespace fur
