// Every fur program's uniforms but its samplers, in three std140 blocks by
// how often they change, the same in every variant and both stages, so one
// buffer of each serves every program (core/src/render/gl/uniform_blocks.hpp
// writes them; tests/gl/uniform_blocks_test.cpp checks the offsets):
//   FurFrame    the camera, the model, the stage, the wind's time: each frame
//   FurMaterial the preset (and whether its textures comb and mipmap): when it changes
//   FurPass     the shell plan's spacing and count, and each pass's own
// A member a variant does not use costs nothing in it.

const int kMaxLights = 4; // kMaxStageLights

// Each light's diffuse share waits in vLightDiffuse for the fragment to say
// how much of the light reaches it: through the fur above (FUR_SELF_SHADOW)
// or past the body (FUR_SHADOW_MAP). Here because both stages include this.
#if defined(FUR_LIT) && (defined(FUR_SELF_SHADOW) || defined(FUR_SHADOW_MAP))
#define FUR_LIGHT_SHARES
#endif
const int kMaxStops = 16; // kMaxRampStops

layout(std140) uniform FurFrame {
    mat4 uModelViewProjection;   // composed in double, eye-relative, then rounded
    mat3 uModelLinear;           // the model matrix's linear part: model directions to world
    mat3 uNormalMatrix;          // its inverse transpose: model normals to world
    vec3 uEyeFromOrigin;         // the eye minus the mesh origin, world space (composed in double)
    float uMeshToFur;            // 1 / FrameParams::furScale: mesh units to preset units
    vec3 uAmbientSH[9];          // irradiance / pi, bands 0-2 (fur/lighting/spherical_harmonics.hpp)
    vec3 uLightDirection[kMaxLights]; // world space, unit, towards the light
    vec3 uLightRadiance[kMaxLights];  // colour x intensity
    vec3 uBend;                  // wind direction * strength * gust, model space
    float uPhase;                // 2 pi * wave time in [0,1), wrapped on the CPU in double
    vec3 uGravity;               // unit, the model's (mesh) space: it turns with the model
    float uWaveScale;            // wave scale with the gust applied
    vec2 uViewportHalf;          // viewport size / 2 in pixels
    // The shadow maps (FUR_SHADOW_MAP): per light, a point from the mesh
    // origin (world) to its map's [0, 1]^3; x its layer (< 0: no shadow),
    // y a texel's side (world units), z the normal offset's reach in texels.
    mat4 uShadowFromWorld[kMaxLights];
    vec4 uShadowMap[kMaxLights];
    // The fur's shadow maps (FUR_SHADOW_MAP reads them too): per light, x the
    // first opacity layer's depth (of the map's [0, 1]; the others end at 2,
    // 4 and 8 times it), y the optical depth of full coverage over the fur's
    // length, z the map's depth per world unit, w the shells drawn into them.
    vec4 uFurShadow[kMaxLights];
};

layout(std140) uniform FurMaterial {
    vec2 uUvScale;
    vec2 uUvOffset;
    vec2 uMeshUvScale;  // the tiling undone: mesh UV = uv * uMeshUvScale + uMeshUvOffset
    vec2 uMeshUvOffset;
    vec2 uTaper;        // thickness at the root, at the tip
    vec2 uCurl;         // radius in mask texels, turns over the fur's length
    vec3 uRimColour;    // colour x strength
    float uRimPower;
    vec3 uPrimaryColour; // colour x strength
    float uPrimaryExponent;
    vec3 uSecondaryColour;
    float uSecondaryExponent;
    int uRampCount;
    int uRampMode;      // 0 linear, 1 constant, 2 smooth
    uint uMaskSeed;
    bool uFootprintFilter; // mipmaps on: never finer than the pixel's footprint
    float uLengthScale;
    float uStiffness;      // the bends' weight: pow(h, stiffness)
    float uMotionScale;    // -strength / the sample interval: displacement to bend
    float uMotionMaxBend;  // preset units
    float uGroomAngle;     // strength x pi / 2: a full-length vector's turn at the tip
    float uGroomProfile;   // the turn grows as h^profile
    float uGravityStrength; // the fraction of the way to it at the tip
    float uStrandDensity;
    float uLengthVariation;
    float uClumping;
    float uClumps;         // clumps across a tile of the mask
    float uOcclusionCurve;
    float uNormalBlend;
    float uWrap;
    float uPrimaryShift;
    float uSecondaryShift;
    float uRimFocus;
    float uMaskScale;
    float uFinStrength;
    float uFinFade;        // the exponent on 1 - |N.V|
    float uAuthoredSpacing; // thickness: authored shell j lies (j + 1) x it out
    float uSpanFilter;     // the prefiltered read's width per texel of the group's spread
    float uTileScale;      // 1 / the tile size (preset units per repeat): tiling by real size
    uint uClumpSeed;       // each clump's centre's place in its cell
    float uTriplanarSharpness; // the normal's components to this power: each axis plane's share
    float uSelfShadow;         // light through the fur: its strength (FUR_SELF_SHADOW)
    float uSelfShadowDensity;  // the optical depth of full coverage over the fur's length
    float uRampPosition[kMaxStops]; // the colour ramp's stops, sorted by position on the CPU
    vec4 uRampColour[kMaxStops];
};

layout(std140) uniform FurPass {
    float uShellSpacing;    // thickness * N / M: the authored fur length over M shells
    float uShellCount;      // M, the shells drawn
    int uFirstShell;        // added to gl_InstanceID (0 for the single instanced draw)
    int uAuthored;          // N: authored shell j lies at height j / N
    float uOpacityExponent; // N / M
    float uOcclusion;       // the root's occlusion (0 for a bare part's)
    int uFinTipFirst;       // the first tip vertex: the mesh's vertex count
    int uPaletteSize;       // the past pose's entries follow the current pose's
    int uMorphWeightCount;  // ... and its weights the current weights
    int uShadowLight;       // the shadow pass (FUR_SHADOW_CASTER): the light whose map is drawn
};
