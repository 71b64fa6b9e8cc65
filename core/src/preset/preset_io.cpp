#include "base/json_reader.hpp"
#include "base/paths.hpp"
#include "base/text_file.hpp"

#include <fur/base/atomic_file.hpp>
#include <fur/base/error.hpp>
#include <fur/preset/preset_io.hpp>

#include <algorithm>
#include <array>
#include <filesystem>

namespace fur {

using Json = nlohmann::ordered_json; // keeps keys in the order a person reads a preset in
using json::Node;

namespace {

constexpr std::array<std::string_view, 3> kInterpolations = {"linear", "constant", "smooth"};
constexpr std::array<std::string_view, 3> kLengthSources = {"none", "vertex", "texture"};
constexpr std::array<std::string_view, 2> kLengthMapSpaces = {"tiled", "mesh"};
constexpr std::array<std::string_view, 7> kChannels = {"auto",  "red",       "green", "blue",
                                                       "alpha", "luminance", "strand"};
constexpr std::array<std::string_view, 2> kShadingModels = {"unlit", "hair"};
constexpr std::array<std::string_view, 3> kSpecularMasks = {"none", "strand", "noise"};

template <std::size_t N>
std::string_view nameOf(const std::array<std::string_view, N>& names, std::size_t index)
{
    return names.at(index);
}

// ---- reading -------------------------------------------------------------

glm::dvec2 readVec2(const Node& n, Range r)
{
    const auto v = n.numbers(2, r);
    return {v[0], v[1]};
}

GeneratorSpec readGenerator(const Node& n)
{
    GeneratorSpec spec;
    spec.name = n.child("generator").string();
    const GeneratorInfo* info = findGenerator(spec.name);
    if (!info) {
        std::string names;
        for (const GeneratorInfo& g : textureGenerators())
            names += (names.empty() ? "" : ", ") + g.name;
        n.child("generator").fail("unknown generator \"" + spec.name + "\" (known: " + names + ")");
    }
    spec.seed = n.child("seed").unsignedInteger();
    spec.size = n.child("size").integer(kMinGeneratedSize, kMaxGeneratedSize);
    if (n.has("params")) {
        const Node params = n.child("params");
        if (!params.value().is_object())
            params.fail("expected an object of generator parameters, got " + json::describe(params.value()));
        for (const auto& item : params.value().items()) {
            const Node p(item.value(), params.path() + "/" + item.key(), "");
            const auto it = std::find_if(info->params.begin(), info->params.end(),
                                         [&](const GeneratorParam& gp) { return gp.name == item.key(); });
            if (it == info->params.end()) {
                std::string names;
                for (const GeneratorParam& gp : info->params)
                    names += (names.empty() ? "" : ", ") + gp.name;
                params.child(item.key())
                    .fail("generator \"" + spec.name + "\" has no parameter '" + item.key() +
                          "' (parameters: " + names + ")");
            }
            const Range range{it->minValue, it->maxValue};
            if (it->kind == GeneratorParam::Kind::Number) {
                spec.numbers[item.key()] = params.child(item.key()).number(range);
            } else {
                const auto c = params.child(item.key()).numbers(3, range);
                spec.colours[item.key()] = {c[0], c[1], c[2]};
            }
        }
    }
    try {
        validateGeneratorSpec(spec);
    } catch (const Error& e) {
        n.fail(e.what());
    }
    return spec;
}

TextureSlot readSlot(const Node& n, bool meshAllowed = false)
{
    if (n.isNull())
        return {};
    if (n.has("source")) {
        n.expectObject({"source"});
        const Node source = n.child("source");
        if (source.string() != "mesh")
            source.fail("expected \"mesh\" (the furred part's own base colour), got " +
                        json::describe(source.value()));
        if (!meshAllowed)
            source.fail("\"mesh\" colours fur: only the diffuse slot can take it");
        return TextureSlot::fromMesh();
    }
    if (n.has("file")) {
        n.expectObject({"file", "channel"});
        TextureSlot slot = TextureSlot::fromFile(n.child("file").string());
        if (slot.file.empty())
            n.child("file").fail("the file path is empty");
        if (n.has("channel"))
            slot.channel = static_cast<MaskChannel>(n.child("channel").choice(kChannels));
        return slot;
    }
    if (n.has("generator")) {
        n.expectObject({"generator", "seed", "size", "params"});
        return TextureSlot::fromGenerator(readGenerator(n));
    }
    n.fail(std::string("expected null, {\"file\": ...}") +
           (meshAllowed ? ", {\"generator\": ...} or {\"source\": \"mesh\"}" : " or {\"generator\": ...}") +
           ", got " + json::describe(n.value()));
}

glm::dvec3 readColour(const Node& n)
{
    const auto c = n.numbers(3, limits::kShadingColour);
    return {c[0], c[1], c[2]};
}

SpecularLobe readLobe(const Node& n)
{
    n.expectObject({"colour", "strength", "exponent", "shift"});
    return {readColour(n.child("colour")), n.child("strength").number(limits::kLobeStrength),
            n.child("exponent").number(limits::kLobeExponent), n.child("shift").number(limits::kLobeShift)};
}

// "hair" needs every parameter (docs/shading.md); "unlit" either none (the
// defaults) or every one (an author's hair settings kept while unlit).
ShadingSettings readShading(const Node& n)
{
    ShadingSettings s;
    s.model = static_cast<ShadingModel>(n.child("model").choice(kShadingModels));
    if (s.model == ShadingModel::Unlit && n.value().is_object() && n.value().size() == 1)
        return s;
    n.expectObject(
        {"model", "normalBlend", "wrap", "primary", "secondary", "secondaryMask", "rim", "occlusion"});
    s.normalBlend = n.child("normalBlend").number(limits::kUnitInterval);
    s.wrap = n.child("wrap").number(limits::kUnitInterval);
    s.primary = readLobe(n.child("primary"));
    s.secondary = readLobe(n.child("secondary"));
    const Node mask = n.child("secondaryMask");
    mask.expectObject({"source", "scale", "seed"});
    s.secondaryMask = static_cast<SpecularMask>(mask.child("source").choice(kSpecularMasks));
    s.maskScale = mask.child("scale").number(limits::kMaskScale);
    s.maskSeed = unsigned(mask.child("seed").integer(0, 1 << 30));
    const Node rim = n.child("rim");
    rim.expectObject({"colour", "strength", "power", "focus"});
    s.rimColour = readColour(rim.child("colour"));
    s.rimStrength = rim.child("strength").number(limits::kLobeStrength);
    s.rimPower = rim.child("power").number(limits::kRimPower);
    s.rimFocus = rim.child("focus").number(limits::kRimPower);
    const Node occlusion = n.child("occlusion");
    occlusion.expectObject({"amount", "curve"});
    s.occlusion = occlusion.child("amount").number(limits::kUnitInterval);
    s.occlusionCurve = occlusion.child("curve").number(limits::kOcclusionCurve);
    return s;
}

ColourRamp readRamp(const Node& n)
{
    n.expectObject({"interpolation", "stops"});
    ColourRamp ramp;
    ramp.interpolation = static_cast<RampInterpolation>(n.child("interpolation").choice(kInterpolations));
    const Node stops = n.child("stops");
    const std::size_t count = stops.arraySize();
    if (count < 1 || count > std::size_t(kMaxRampStops))
        stops.fail(std::to_string(count) + " stops; a ramp has 1 to " + std::to_string(kMaxRampStops));
    for (std::size_t i = 0; i < count; ++i) {
        const Node s = stops.element(i);
        s.expectObject({"position", "rgba"});
        const auto c = s.child("rgba").numbers(4, limits::kColourValue);
        ramp.stops.push_back({s.child("position").number({0.0, 1.0}), {c[0], c[1], c[2], c[3]}});
    }
    return ramp;
}

Preset readPreset(const Node& root)
{
    root.expectObject({"format", "version", "name", "shells", "colour", "textures", "wind", "length", "lod",
                       "shading", "motion", "groom", "strand", "fins"});
    if (root.child("format").string() != kPresetFormat)
        root.child("format").fail("expected \"" + std::string(kPresetFormat) + "\", got " +
                                  json::describe(root.child("format").value()));
    const Node version = root.child("version");
    if (!version.value().is_number_integer())
        version.fail("expected an integer version, got " + json::describe(version.value()));
    if (version.value().get<long long>() != kPresetVersion)
        version.fail("version " + version.value().dump() + " is not supported (this build reads version " +
                     std::to_string(kPresetVersion) + "; a newer Fur Studio may read it)");

    Preset p;
    p.name = root.child("name").string();

    const Node shells = root.child("shells");
    shells.expectObject({"layers", "thickness", "opacityCorrection", "count", "cullBackFaces"});
    p.shells.layers = shells.child("layers").integer(limits::kMinLayers, limits::kMaxLayers);
    p.shells.thickness = shells.child("thickness").number(limits::kThickness);
    p.shells.opacityCorrection = shells.child("opacityCorrection").boolean();
    if (shells.has("count"))
        p.shells.count = shells.child("count").integer(0, limits::kMaxLayers);
    if (shells.has("cullBackFaces"))
        p.shells.cullBackFaces = shells.child("cullBackFaces").boolean();

    p.ramp = readRamp(root.child("colour"));

    const Node tex = root.child("textures");
    tex.expectObject({"diffuse", "alpha", "length", "direction", "uvScale", "uvOffset", "mipmaps"});
    p.textures.diffuse = readSlot(tex.child("diffuse"), /*meshAllowed=*/true);
    p.textures.alpha = readSlot(tex.child("alpha"));
    p.textures.length = readSlot(tex.child("length"));
    if (p.textures.length.channel == MaskChannel::Strand)
        tex.child("length").child("channel").fail(
            "\"strand\" is the alpha slot's: a length map is one channel");
    if (tex.has("direction"))
        p.textures.direction = readSlot(tex.child("direction"));
    p.textures.uvScale = readVec2(tex.child("uvScale"), limits::kUvScale);
    p.textures.uvOffset = readVec2(tex.child("uvOffset"), limits::kUvOffset);
    p.textures.mipmaps = tex.child("mipmaps").boolean();

    const Node wind = root.child("wind");
    wind.expectObject({"waveScale", "stiffness", "wavePeriod", "gustPeriod", "gustDepth", "direction",
                       "strength", "speed"});
    p.wind.waveScale = wind.child("waveScale").number(limits::kWaveScale);
    p.wind.stiffness = wind.child("stiffness").number(limits::kStiffness);
    p.wind.wavePeriod = wind.child("wavePeriod").number(limits::kPeriod);
    p.wind.gustPeriod = wind.child("gustPeriod").number(limits::kPeriod);
    p.wind.gustDepth = wind.child("gustDepth").number(limits::kGustDepth);
    const auto d = wind.child("direction").numbers(3, {-1e6, 1e6});
    p.wind.direction = {d[0], d[1], d[2]};
    p.wind.strength = wind.child("strength").number(limits::kWindStrength);
    if (p.wind.strength > 0.0 && p.wind.direction == glm::dvec3(0.0))
        wind.child("direction").fail("a zero direction with strength > 0 has no direction to blow in");
    p.wind.speed = wind.child("speed").number(limits::kSpeed);

    const Node length = root.child("length");
    length.expectObject({"source", "scale", "mapSpace"});
    p.length.source = static_cast<LengthSource>(length.child("source").choice(kLengthSources));
    p.length.scale = length.child("scale").number(limits::kLengthScale);
    if (length.has("mapSpace"))
        p.length.mapSpace = static_cast<LengthMapSpace>(length.child("mapSpace").choice(kLengthMapSpaces));
    if (p.length.source == LengthSource::Texture && p.textures.length.kind == TextureSlot::Kind::None)
        length.child("source").fail("\"texture\" needs a texture in /textures/length");

    const Node lod = root.child("lod");
    lod.expectObject({"enabled", "minShells", "shellsPerPixel", "prefilterDepth", "prefilterParallax"});
    p.lod.enabled = lod.child("enabled").boolean();
    p.lod.minShells = lod.child("minShells").integer(limits::kMinLayers, limits::kMaxLayers);
    p.lod.shellsPerPixel = lod.child("shellsPerPixel").number(limits::kShellsPerPixel);
    if (lod.has("prefilterDepth"))
        p.lod.prefilterDepth = lod.child("prefilterDepth").number(limits::kPrefilterDepth);
    if (lod.has("prefilterParallax"))
        p.lod.prefilterParallax = lod.child("prefilterParallax").number(limits::kPrefilterParallax);

    // Older presets have no shading block: they are unlit, as the demo.
    if (root.has("shading"))
        p.shading = readShading(root.child("shading"));
    if (root.has("groom")) {
        const Node groom = root.child("groom");
        groom.expectObject({"strength", "profile", "gravity", "gravityDirection"});
        p.groom.strength = groom.child("strength").number(limits::kGroomStrength);
        p.groom.profile = groom.child("profile").number(limits::kGroomProfile);
        p.groom.gravity = groom.child("gravity").number(limits::kGravity);
        if (groom.has("gravityDirection") && !groom.child("gravityDirection").isNull()) {
            const auto g = groom.child("gravityDirection").numbers(3, {-1e6, 1e6});
            p.groom.gravityDirection = {g[0], g[1], g[2]};
            if (p.groom.gravityDirection == glm::dvec3(0.0))
                groom.child("gravityDirection")
                    .fail("a direction needs a length: use null for the mesh's down");
        }
    }
    if (root.has("strand")) {
        const Node strand = root.child("strand");
        strand.expectObject({"rootThickness", "tipThickness", "lengthVariation", "density", "curlRadius",
                             "curlTurns", "clumping", "clumps"});
        StrandSettings& s = p.strand;
        // Each value optional: what is left out stays as the demo draws it.
        const auto read = [&](const char* key, const Range& range, double& value) {
            if (strand.has(key))
                value = strand.child(key).number(range);
        };
        read("rootThickness", limits::kStrandThickness, s.rootThickness);
        read("tipThickness", limits::kStrandThickness, s.tipThickness);
        read("lengthVariation", limits::kLengthVariation, s.lengthVariation);
        read("density", limits::kStrandDensity, s.density);
        read("curlRadius", limits::kCurlRadius, s.curlRadius);
        read("curlTurns", limits::kCurlTurns, s.curlTurns);
        read("clumping", limits::kClumping, s.clumping);
        read("clumps", limits::kClumps, s.clumps);
    }
    if (root.has("fins")) {
        const Node fins = root.child("fins");
        fins.expectObject({"strength", "fade"});
        p.fins.strength = fins.child("strength").number(limits::kFinStrength);
        if (fins.has("fade"))
            p.fins.fade = fins.child("fade").number(limits::kFinFade);
    }
    if (root.has("motion")) {
        const Node motion = root.child("motion");
        motion.expectObject({"strength", "maxBend"});
        p.motion.strength = motion.child("strength").number(limits::kMotionStrength);
        p.motion.maxBend = motion.child("maxBend").number(limits::kMotionMaxBend);
    }
    return p;
}

// ---- writing -------------------------------------------------------------

Json writeSlot(const TextureSlot& slot)
{
    switch (slot.kind) {
    case TextureSlot::Kind::None:
        return nullptr;
    case TextureSlot::Kind::Mesh:
        return {{"source", "mesh"}};
    case TextureSlot::Kind::File:
        return {{"file", slot.file}, {"channel", nameOf(kChannels, std::size_t(slot.channel))}};
    case TextureSlot::Kind::Generator: {
        Json params = Json::object();
        for (const auto& [k, v] : slot.generator.numbers)
            params[k] = v;
        for (const auto& [k, c] : slot.generator.colours)
            params[k] = {c[0], c[1], c[2]};
        return {{"generator", slot.generator.name},
                {"seed", slot.generator.seed},
                {"size", slot.generator.size},
                {"params", params}};
    }
    }
    return nullptr;
}

Json writeColour(const glm::dvec3& c)
{
    return {c.r, c.g, c.b};
}

Json writeLobe(const SpecularLobe& l)
{
    return {{"colour", writeColour(l.colour)},
            {"strength", l.strength},
            {"exponent", l.exponent},
            {"shift", l.shift}};
}

Json writeShading(const ShadingSettings& s)
{
    return {{"model", nameOf(kShadingModels, std::size_t(s.model))},
            {"normalBlend", s.normalBlend},
            {"wrap", s.wrap},
            {"primary", writeLobe(s.primary)},
            {"secondary", writeLobe(s.secondary)},
            {"secondaryMask",
             {{"source", nameOf(kSpecularMasks, std::size_t(s.secondaryMask))},
              {"scale", s.maskScale},
              {"seed", s.maskSeed}}},
            {"rim",
             {{"colour", writeColour(s.rimColour)},
              {"strength", s.rimStrength},
              {"power", s.rimPower},
              {"focus", s.rimFocus}}},
            {"occlusion", {{"amount", s.occlusion}, {"curve", s.occlusionCurve}}}};
}

Json writePreset(const Preset& p)
{
    Json stops = Json::array();
    for (const ColourStop& s : p.ramp.stops)
        stops.push_back({{"position", s.position}, {"rgba", {s.rgba.r, s.rgba.g, s.rgba.b, s.rgba.a}}});
    const auto& t = p.textures;
    const auto& w = p.wind;
    Json out = {
        {"format", kPresetFormat},
        {"version", kPresetVersion},
        {"name", p.name},
        {"shells",
         {{"layers", p.shells.layers},
          {"thickness", p.shells.thickness},
          {"opacityCorrection", p.shells.opacityCorrection}}},
        {"colour",
         {{"interpolation", nameOf(kInterpolations, std::size_t(p.ramp.interpolation))}, {"stops", stops}}},
        {"textures",
         {{"diffuse", writeSlot(t.diffuse)},
          {"alpha", writeSlot(t.alpha)},
          {"length", writeSlot(t.length)},
          {"uvScale", {t.uvScale.x, t.uvScale.y}},
          {"uvOffset", {t.uvOffset.x, t.uvOffset.y}},
          {"mipmaps", t.mipmaps}}},
        {"wind",
         {{"waveScale", w.waveScale},
          {"stiffness", w.stiffness},
          {"wavePeriod", w.wavePeriod},
          {"gustPeriod", w.gustPeriod},
          {"gustDepth", w.gustDepth},
          {"direction", {w.direction.x, w.direction.y, w.direction.z}},
          {"strength", w.strength},
          {"speed", w.speed}}},
        {"length",
         {{"source", nameOf(kLengthSources, std::size_t(p.length.source))}, {"scale", p.length.scale}}},
        {"lod",
         {{"enabled", p.lod.enabled},
          {"minShells", p.lod.minShells},
          {"shellsPerPixel", p.lod.shellsPerPixel}}},
    };
    // Unlit presets with the default parameters keep the demo's file: no
    // shading block.
    if (p.shells.count > 0) // written only when set: the demo's files stay as they were
        out["shells"]["count"] = p.shells.count;
    if (p.shells.cullBackFaces) // likewise
        out["shells"]["cullBackFaces"] = true;
    if (p.lod.prefilterDepth != LodSettings{}.prefilterDepth) // likewise
        out["lod"]["prefilterDepth"] = p.lod.prefilterDepth;
    if (p.lod.prefilterParallax != LodSettings{}.prefilterParallax)
        out["lod"]["prefilterParallax"] = p.lod.prefilterParallax;
    if (!(p.shading == ShadingSettings{}))
        out["shading"] = writeShading(p.shading);
    if (!(p.motion == MotionSettings{}))
        out["motion"] = {{"strength", p.motion.strength}, {"maxBend", p.motion.maxBend}};
    if (t.direction.kind != TextureSlot::Kind::None)
        out["textures"]["direction"] = writeSlot(t.direction);
    if (p.strand.shaped()) {
        const StrandSettings& s = p.strand;
        out["strand"] = {{"rootThickness", s.rootThickness},
                         {"tipThickness", s.tipThickness},
                         {"lengthVariation", s.lengthVariation},
                         {"density", s.density},
                         {"curlRadius", s.curlRadius},
                         {"curlTurns", s.curlTurns},
                         {"clumping", s.clumping},
                         {"clumps", s.clumps}};
    }
    if (!(p.fins == FinSettings{}))
        out["fins"] = {{"strength", p.fins.strength}, {"fade", p.fins.fade}};
    if (p.length.mapSpace != LengthMapSpace::Tiled)
        out["length"]["mapSpace"] = nameOf(kLengthMapSpaces, std::size_t(p.length.mapSpace));
    if (!(p.groom == GroomSettings{})) {
        const glm::dvec3& g = p.groom.gravityDirection;
        out["groom"] = {{"strength", p.groom.strength},
                        {"profile", p.groom.profile},
                        {"gravity", p.groom.gravity},
                        {"gravityDirection", g == glm::dvec3(0.0) ? Json(nullptr) : Json{g.x, g.y, g.z}}};
    }
    return out;
}

} // namespace

Preset parsePreset(std::string_view jsonText, std::string_view source)
{
    const nlohmann::json doc = json::parse(jsonText, source);
    return readPreset(Node(doc, "", source));
}

std::string presetToJson(const Preset& preset)
{
    return writePreset(preset).dump(2) + "\n";
}

Preset loadPresetFile(const std::string& path)
{
    return parsePreset(readTextFile(path, "preset file"), path);
}

std::string resolvePresetRelativePath(const std::string& file, const std::string& presetPath)
{
    return resolveRelativeTo(file, std::filesystem::path(presetPath).parent_path().string());
}

std::string makePresetRelativePath(const std::string& absoluteFile, const std::string& presetPath)
{
    const std::filesystem::path base = std::filesystem::absolute(presetPath).parent_path();
    const std::filesystem::path rel = std::filesystem::absolute(absoluteFile).lexically_relative(base);
    return rel.empty() ? absoluteFile : rel.generic_string();
}

Preset rebasePresetFiles(Preset preset, const std::string& fromPresetPath, const std::string& toPresetPath)
{
    for (TextureSlot* slot : {&preset.textures.diffuse, &preset.textures.alpha, &preset.textures.length,
                              &preset.textures.direction}) {
        if (slot->kind != TextureSlot::Kind::File || std::filesystem::path(slot->file).is_absolute())
            continue;
        slot->file =
            makePresetRelativePath(resolvePresetRelativePath(slot->file, fromPresetPath), toPresetPath);
    }
    return preset;
}

} // namespace fur

namespace fur {

void savePresetFile(const Preset& preset, const std::string& path)
{
    writeFileAtomically(path, presetToJson(preset));
}

} // namespace fur
