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

const kDefaultStrand = {
    density: 1, rootThickness: 1, tipThickness: 1, lengthVariation: 0, curlRadius: 0, clumping: 0,
};

// What the preset asks for that this runtime does not draw yet: one line
// each, naming the preset's field. Empty: it draws the preset as the core does.
export function unsupportedFeatures(preset) {
    const out = [];
    const shading = preset.shading ?? {};
    if ((shading.model ?? 'unlit') !== 'unlit')
        out.push(`/shading/model "${shading.model}": the hair model under lights`);
    const strand = preset.strand ?? {};
    for (const [key, value] of Object.entries(kDefaultStrand))
        if (strand[key] !== undefined && strand[key] !== value)
            out.push(`/strand/${key}: shaped strands`);
    const groom = preset.groom ?? {};
    if ((groom.strength ?? 0) > 0 || (groom.gravity ?? 0) > 0)
        out.push('/groom: grooming (a direction map, gravity)');
    if ((preset.fins?.strength ?? 0) > 0)
        out.push('/fins/strength: fins');
    if ((preset.motion?.strength ?? 0) > 0)
        out.push('/motion/strength: the motion bend');
    const textures = preset.textures ?? {};
    if ((textures.tileSize ?? 0) > 0)
        out.push('/textures/tileSize: tiling by real size');
    if ((textures.projection ?? 'uv') !== 'uv')
        out.push(`/textures/projection "${textures.projection}": triplanar projection`);
    if (textures.diffuse && textures.diffuse.source === 'mesh')
        out.push('/textures/diffuse {"source": "mesh"}: the mesh\'s own colour under the fur');
    if (textures.direction)
        out.push('/textures/direction: a direction map');
    for (const slot of ['diffuse', 'alpha', 'length', 'direction'])
        if (textures[slot] && textures[slot].generator !== undefined)
            out.push(`/textures/${slot}: a generator (fur export --gltf bakes them)`);
    const length = preset.length ?? {};
    if ((length.source ?? 'none') !== 'none')
        out.push(`/length/source "${length.source}": per-place fur length`);
    const shells = preset.shells ?? {};
    const layers = clampLayers(shells.layers);
    if ((shells.count ?? 0) > 0 && shells.count < layers && shells.opacityCorrection)
        out.push('/shells/count below /shells/layers: shell groups');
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

// The shells drawn and the wind at `timeSeconds` (the core's shellFrame).
export function shellFrame(preset, timeSeconds) {
    const shells = preset.shells ?? {};
    const authored = clampLayers(shells.layers);
    const drawn = (shells.count ?? 0) > 0 ? Math.min(Math.max(shells.count, 1), kMaxLayers) : authored;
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

// The ramp's stops sorted by position, ties in list order (ColourRamp::
// sortedStops), at most kMaxStops; no stops: white.
export function rampUniforms(preset) {
    const stops = [...(preset.colour?.stops ?? [])]
        .map((s, i) => ({ ...s, i }))
        .sort((a, b) => a.position - b.position || a.i - b.i)
        .slice(0, kMaxStops);
    const positions = new Float32Array(kMaxStops);
    const colours = new Float32Array(kMaxStops * 4);
    stops.forEach((s, i) => {
        positions[i] = s.position;
        colours.set(s.rgba, i * 4);
    });
    if (stops.length === 0)
        colours.set([1, 1, 1, 1], 0);
    const mode = { linear: 0, constant: 1, smooth: 2 }[preset.colour?.interpolation ?? 'linear'] ?? 0;
    return { count: Math.max(stops.length, 1), mode, positions, colours };
}

// The #defines of the shell pass and of the base pass.
export function variantDefines(preset, frame) {
    const shells = ['FUR_SHELLS'];
    const base = [];
    if (frame.wind)
        shells.push('FUR_WIND');
    if (frame.opacityCorrected)
        shells.push('FUR_OPACITY_CORRECTION');
    return { shells, base };
}
