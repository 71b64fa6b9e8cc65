// The CPU side of the fur the core's shaders draw: what this runtime can
// draw of a preset (and what it refuses, by name), the shader variant, and
// the uniforms of a frame. It follows the core's rules (fur/render/
// shell_model.hpp for the shells and the wind, the pass uniforms of
// core/src/render/passes/pass_uniforms.cpp); the runtime's unit tests check
// it against figures worked by hand.

export const kExtensionName = 'FURSTUDIO_shell_fur';
export const kMinLayers = 1;
export const kMaxLayers = 256;
export const kMaxStops = 16;
export const kMaxLights = 4; // kMaxStageLights

// The strand block's defaults (docs/preset-format.md): a preset whose
// strand differs from them in anything but the clump seed is shaped
// (StrandSettings::shaped).
const kDefaultStrand = {
    rootThickness: 1, tipThickness: 1, lengthVariation: 0, density: 1, curlRadius: 0, curlTurns: 0,
    clumping: 0, clumps: 8, clumpSeed: 1,
};

export function strandOf(preset) {
    return { ...kDefaultStrand, ...(preset.strand ?? {}) };
}

export function shapedStrands(preset) {
    const s = strandOf(preset);
    return Object.keys(kDefaultStrand).some((key) => key !== 'clumpSeed' && s[key] !== kDefaultStrand[key]);
}

// The shading block's defaults (docs/preset-format.md), each sub-block
// merged over its own.
const kDefaultShading = {
    model: 'unlit', normalBlend: 0.5, wrap: 0.5,
    primary: { colour: [1, 1, 1], strength: 0.3, exponent: 96, shift: 0.1 },
    secondary: { colour: [1, 1, 1], strength: 0.2, exponent: 24, shift: -0.1 },
    secondaryMask: { source: 'strand', scale: 16, seed: 1 },
    rim: { colour: [1, 1, 1], strength: 0, power: 3, focus: 2 },
    occlusion: { amount: 0.5, curve: 1.5 },
    selfShadow: { strength: 0, density: 4 },
};

export function shadingOf(preset) {
    const given = preset.shading ?? {};
    const out = { ...kDefaultShading, ...given };
    for (const block of ['primary', 'secondary', 'secondaryMask', 'rim', 'occlusion', 'selfShadow'])
        out[block] = { ...kDefaultShading[block], ...(given[block] ?? {}) };
    return out;
}

// Lit by the stage's lights (the hair model, docs/shading.md), in linear light.
export function isLit(preset) {
    return shadingOf(preset).model === 'hair';
}

// What the preset asks for that this runtime does not draw yet: one line
// each, naming the preset's field. Empty: it draws the preset as the core does.
export function unsupportedFeatures(preset) {
    const out = [];
    const shading = shadingOf(preset);
    if (shading.model !== 'unlit' && shading.model !== 'hair')
        out.push(`/shading/model "${shading.model}": a shading model this runtime does not know`);
    if (shading.model === 'hair' && shading.selfShadow.strength > 0)
        out.push('/shading/selfShadow/strength: the light through the fur (self-shadowing)');
    const textures = preset.textures ?? {};
    if ((textures.projection ?? 'uv') === 'triplanar' && !((textures.tileSize ?? 0) > 0))
        out.push('/textures/projection "triplanar" without /textures/tileSize');
    for (const slot of ['diffuse', 'alpha', 'length', 'direction'])
        if (textures[slot] && textures[slot].generator !== undefined)
            out.push(`/textures/${slot}: a generator (fur export --gltf bakes them)`);
    if (preset.lod?.enabled)
        out.push('/lod/enabled: the adaptive shell count');
    return out;
}

function clampLayers(n) {
    return Math.min(Math.max(Math.round(n ?? 20), kMinLayers), kMaxLayers);
}

// t / period's fraction in [0, 1), as the core wraps it (wrappedPhase).
export function wrappedPhase(timeSeconds, period) {
    if (!(period > 0) || !Number.isFinite(timeSeconds))
        return 0;
    const cycles = timeSeconds / period;
    let f = cycles - Math.floor(cycles);
    if (f >= 1)
        f = 0;
    return f;
}

// The gust's scale on the sway at this time: between 1 - depth and 1.
export function gustFactor(wind, timeSeconds) {
    const g = wrappedPhase(timeSeconds * wind.speed, wind.gustPeriod);
    const wave = Math.sin(2 * Math.PI * g) / 2 + 0.5;
    return 1 - wind.gustDepth + wind.gustDepth * wave;
}

const kWindDefaults = {
    waveScale: 0.5, stiffness: 2.75, wavePeriod: 1.5, gustPeriod: 8.31, gustDepth: 0.6,
    direction: [1, 0, 0], strength: 0, speed: 1,
};

export function windOf(preset) {
    return { ...kWindDefaults, ...(preset.wind ?? {}) };
}

// The shells drawn and the wind at `timeSeconds` (the core's shellFrame),
// `drawn` shells where given (a close-up's, shell_plan.js).
export function shellFrame(preset, timeSeconds, drawnShells = undefined) {
    const shells = preset.shells ?? {};
    const authored = clampLayers(shells.layers);
    const drawn = drawnShells !== undefined ? Math.min(Math.max(drawnShells, 1), kMaxLayers)
        : (shells.count ?? 0) > 0 ? Math.min(Math.max(shells.count, 1), kMaxLayers) : authored;
    const opacityCorrected = !!shells.opacityCorrection && drawn !== authored;
    const f = {
        authored,
        drawn,
        spacing: (shells.thickness ?? 0.15) * authored / drawn,
        opacityCorrected,
        opacityExponent: opacityCorrected ? authored / drawn : 1,
        wind: false,
        phase: 0,
        waveScale: 0,
        bend: [0, 0, 0],
    };
    const w = windOf(preset);
    f.wind = !(w.waveScale === 0 && w.strength === 0);
    if (f.wind) {
        const gust = gustFactor(w, timeSeconds);
        f.phase = 2 * Math.PI * wrappedPhase(timeSeconds * w.speed, w.wavePeriod);
        f.waveScale = w.waveScale * gust;
        const len = Math.hypot(...w.direction);
        if (w.strength > 0 && len > 0)
            f.bend = w.direction.map((c) => c / len * (w.strength * gust));
    }
    return f;
}

// The sRGB curve (IEC 61966-2-1) as the core decodes: continued past 1, black below 0.
export function srgbToLinear(c) {
    const v = Math.max(c, 0);
    return v <= 0.04045 ? v / 12.92 : Math.pow((v + 0.055) / 1.055, 2.4);
}

// The ramp's stops sorted by position, ties in list order (ColourRamp::
// sortedStops), at most kMaxStops; no stops: white. A lit preset's stops in
// linear light (their colours decoded, alpha as it is: docs/shading.md).
export function rampUniforms(preset) {
    const linear = isLit(preset);
    const stops = [...(preset.colour?.stops ?? [])]
        .map((s, i) => ({ ...s, i }))
        .sort((a, b) => a.position - b.position || a.i - b.i)
        .slice(0, kMaxStops);
    const positions = new Float32Array(kMaxStops);
    const colours = new Float32Array(kMaxStops * 4);
    stops.forEach((s, i) => {
        positions[i] = s.position;
        const rgba = linear ? [...s.rgba.slice(0, 3).map(srgbToLinear), s.rgba[3]] : s.rgba;
        colours.set(rgba, i * 4);
    });
    if (stops.length === 0)
        colours.set([1, 1, 1, 1], 0);
    const mode = { linear: 0, constant: 1, smooth: 2 }[preset.colour?.interpolation ?? 'linear'] ?? 0;
    return { count: Math.max(stops.length, 1), mode, positions, colours };
}

// The ramp at t (ColourRamp::sample): every stop, sorted (ties in list
// order: the last of tied stops begins the next interval); a lit preset's
// colours decoded.
export function sampleRamp(preset, t) {
    const linear = isLit(preset);
    const s = [...(preset.colour?.stops ?? [])]
        .map((stop, i) => ({ position: stop.position, i,
            rgba: linear ? [...stop.rgba.slice(0, 3).map(srgbToLinear), stop.rgba[3]] : [...stop.rgba] }))
        .sort((a, b) => a.position - b.position || a.i - b.i);
    if (s.length === 0)
        return [1, 1, 1, 1];
    if (!(t >= s[0].position))
        return s[0].rgba;
    if (t >= s[s.length - 1].position)
        return s[s.length - 1].rgba;
    const above = s.findIndex((stop) => t < stop.position);
    const a = s[above - 1], b = s[above];
    let f = (t - a.position) / (b.position - a.position);
    const mode = preset.colour?.interpolation ?? 'linear';
    if (mode === 'constant')
        return a.rgba;
    if (mode === 'smooth')
        f = f * f * (3 - 2 * f);
    return a.rgba.map((v, c) => v + (b.rgba[c] - v) * f);
}

// Authored shell j's colour, the ramp at j / N, for N shells (the
// ShellColours block: vec4 x kMaxLayers, the rest zero).
export function authoredShellColours(preset) {
    const n = clampLayers(preset.shells?.layers);
    const out = new Float32Array(kMaxLayers * 4);
    for (let j = 0; j < n; ++j)
        out.set(sampleRamp(preset, j / n), j * 4);
    return out;
}

// The hair model's and the strands' material uniforms (the core's
// materialBlock, core/src/render/passes/pass_uniforms.cpp): colours decoded
// from sRGB, times their strengths.
export function materialUniforms(preset) {
    const shading = shadingOf(preset);
    const strand = strandOf(preset);
    const tint = (c, k) => c.map((v) => srgbToLinear(v) * k);
    const uvScale = preset.textures?.uvScale ?? [1, 1];
    const uvOffset = preset.textures?.uvOffset ?? [0, 0];
    return {
        // The tiling undone (the mesh's own UV = uv x this + that): a mesh
        // colour's read, a bare part's.
        uMeshUvScale: uvScale.map((v) => 1 / v),
        uMeshUvOffset: uvOffset.map((v, i) => -v / uvScale[i]),
        uOcclusion: shading.occlusion.amount,
        uOcclusionCurve: shading.occlusion.curve,
        uNormalBlend: shading.normalBlend,
        uWrap: shading.wrap,
        uPrimaryColour: tint(shading.primary.colour, shading.primary.strength),
        uPrimaryExponent: shading.primary.exponent,
        uPrimaryShift: shading.primary.shift,
        uSecondaryColour: tint(shading.secondary.colour, shading.secondary.strength),
        uSecondaryExponent: shading.secondary.exponent,
        uSecondaryShift: shading.secondary.shift,
        uRimColour: tint(shading.rim.colour, shading.rim.strength),
        uRimPower: shading.rim.power,
        uRimFocus: shading.rim.focus,
        uMaskScale: shading.secondaryMask.scale,
        uMaskSeed: shading.secondaryMask.seed >>> 0,
        uStrandDensity: strand.density,
        uTaper: [strand.rootThickness, strand.tipThickness],
        uLengthVariation: strand.lengthVariation,
        uCurl: [strand.curlRadius, strand.curlTurns],
        uClumping: strand.clumping,
        uClumps: strand.clumps,
        uClumpSeed: strand.clumpSeed >>> 0,
        uGroomAngle: combsWithMap(preset) ? groomOf(preset).strength * Math.PI / 2 : 0,
        uGroomProfile: groomOf(preset).profile,
        uGravityStrength: groomOf(preset).gravity,
        uAuthoredSpacing: preset.shells?.thickness ?? 0.15,
        uMotionScale: -motionOf(preset).strength / kMotionSampleSeconds,
        uMotionMaxBend: motionOf(preset).maxBend,
        uTileScale: (preset.textures?.tileSize ?? 0) > 0 ? 1 / preset.textures.tileSize : 0,
        uTriplanarSharpness: preset.textures?.triplanarSharpness ?? 4,
        uFinStrength: finsOf(preset).strength,
        uFinFade: finsOf(preset).fade,
    };
}

export function groomOf(preset) {
    return { strength: 0, profile: 1, gravity: 0, gravityDirection: null, ...(preset.groom ?? {}) };
}

// Combed by a direction map (the slot holds one: an export's texture).
export function combsWithMap(preset) {
    return groomOf(preset).strength > 0 && !!preset.textures?.direction;
}

// Grooming's variant: the map's bend or gravity (docs/grooming.md).
export function groomed(preset) {
    return combsWithMap(preset) || groomOf(preset).gravity > 0;
}

// The tiled slots by real size at the mesh's UVs, each island by its own
// size (TextureSettings::tilesByIsland).
export function tilesByIsland(preset) {
    const t = preset.textures ?? {};
    return (t.tileSize ?? 0) > 0 && (t.projection ?? 'uv') === 'uv';
}

// The tiled slots on the axis planes, `tileSize` per repeat (TextureSettings::triplanar).
export function triplanar(preset) {
    const t = preset.textures ?? {};
    return (t.tileSize ?? 0) > 0 && t.projection === 'triplanar';
}

// The motion bend (docs/meshes.md): strands lag behind the surface's own
// motion, over kMotionSampleSeconds.
export const kMotionSampleSeconds = 1 / 30;

export function motionOf(preset) {
    const m = { strength: 0, maxBend: 10, ...(preset.motion ?? {}) };
    return { ...m, on: m.strength > 0 && m.maxBend > 0 };
}

export function finsOf(preset) {
    return { strength: 0, fade: 4, ...(preset.fins ?? {}) };
}

// The #defines of the shell pass, the base pass and, for a preset with
// fins, the fin pass (the core's shellFeatures, baseFeatures and FinPass,
// core/src/render/passes/; fins null without), for `lights` directional
// lights on a lit preset (at most 4).
// `lengthVertex`: the mesh has length factors (_FURLENGTH or COLOR_0).
export function variantDefines(preset, frame, lights = 0, { lengthVertex = false } = {}) {
    const shells = ['FUR_SHELLS'];
    const base = [];
    if (frame.wind)
        shells.push('FUR_WIND');
    // Fewer shells than authored, corrected: each drawn shell its group's
    // composite (FUR_SHELL_GROUPS, grouped.vert); else the power correction.
    const grouped = frame.opacityCorrected && frame.drawn < frame.authored;
    if (grouped)
        shells.push('FUR_SHELL_GROUPS');
    else if (frame.opacityCorrected)
        shells.push('FUR_OPACITY_CORRECTION');
    if (shapedStrands(preset))
        shells.push('FUR_STRAND_SHAPE');
    // Tiling by real size: each UV island by its own size (uv_islands.js).
    if (tilesByIsland(preset))
        for (const list of [shells, base])
            list.push('FUR_TILE_BY_SIZE');
    // Triplanar: the tiled slots on the rest pose's axis planes (every pass).
    if (triplanar(preset))
        for (const list of [shells, base])
            list.push('FUR_TRIPLANAR');
    // The mesh's own colour under the fur (the diffuse slot's source "mesh").
    if (preset.textures?.diffuse?.source === 'mesh')
        for (const list of [shells, base])
            list.push('FUR_MESH_COLOUR');
    if (groomed(preset))
        shells.push('FUR_GROOM');
    // Per-place length: the mesh's factors, or the length map (tiled, or
    // once over the mesh's UVs).
    const length = preset.length ?? {};
    if (length.source === 'vertex' && lengthVertex)
        shells.push('FUR_LENGTH_VERTEX');
    if (length.source === 'texture' && preset.textures?.length) {
        shells.push('FUR_LENGTH_TEXTURE');
        if (length.mapSpace === 'mesh')
            shells.push('FUR_LENGTH_MESH_UV');
    }
    if (isLit(preset)) {
        const n = Math.min(Math.max(lights, 0), kMaxLights);
        for (const list of [shells, base])
            list.push('FUR_LIT', `FUR_LIGHTS ${n}`);
        const shading = shadingOf(preset);
        const lobes = n > 0 && (shading.primary.strength > 0 || shading.secondary.strength > 0);
        if (lobes)
            shells.push('FUR_LOBES');
        if (n > 0 && shading.rim.strength > 0)
            shells.push('FUR_RIM');
        if (lobes && shading.secondaryMask.source === 'strand')
            shells.push('FUR_MASK_STRAND');
        if (lobes && shading.secondaryMask.source === 'noise')
            shells.push('FUR_MASK_NOISE');
    }
    // The fins: the shells' program but for the opacity correction (a fin
    // stands for no count of shells).
    const fins = finsOf(preset).strength > 0
        ? [...shells.filter((d) => d !== 'FUR_OPACITY_CORRECTION' && d !== 'FUR_SHELL_GROUPS'), 'FUR_FINS'] : null;
    return { shells, base, fins };
}
