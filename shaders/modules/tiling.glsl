// The tiled slots' UV (docs/meshes.md, "Tiling by real size"): the mesh's
// UV times the preset's uvScale, or with FUR_TILE_BY_SIZE times its UV
// island's size in preset units over the tile size (attribute 11: the
// island's mesh units per UV unit), so strands are one size on the surface
// whatever each island's texel density; plus uvOffset. With
// FUR_MESH_COLOUR also what undoes it per island for fur.frag's
// diffuseAt (the mesh UV is (uv - offset) x vMeshUvPerTiled). With
// FUR_TRIPLANAR the tiled slots read on the rest pose's axis planes
// instead (modules/triplanar.glsl): the point in tiles and the planes'
// shares go to fur.frag, and vUv stays the per-UV tiling, through which the
// mesh's own colour is read.

#ifdef FUR_TILE_BY_SIZE
layout(location = 11) in float aUnitsPerUv;
#ifdef FUR_MESH_COLOUR
out float vMeshUvPerTiled; // one value per island: the same at each corner of a triangle
#endif
#endif

#ifdef FUR_TRIPLANAR
#include "triplanar.glsl"
// The rest pose (attributes 0 and 1, whatever skins or morphs the vertex):
// the pattern stays on the body as it moves, and every shell of a strand
// reads one place, so strands stand straight through the shells.
out vec3 vTriplanarPoint;   // aPosition in tiles: x uMeshToFur x uTileScale
out vec3 vTriplanarWeights; // the three planes' shares, summing to 1
#endif

vec2 tiledUv()
{
#ifdef FUR_TRIPLANAR
    vTriplanarPoint = aPosition * (uMeshToFur * uTileScale);
    vTriplanarWeights = triplanarWeights(aNormal);
#endif
#ifdef FUR_TILE_BY_SIZE
    // Repeats per UV unit; an island without UV area (0) reads one place
    // whatever the factor: 1 keeps its mesh UV recoverable.
    float tiles = aUnitsPerUv > 0.0 ? aUnitsPerUv * uMeshToFur * uTileScale : 1.0;
#ifdef FUR_MESH_COLOUR
    vMeshUvPerTiled = 1.0 / tiles;
#endif
    return aUv * tiles + uUvOffset;
#else
    return aUv * uUvScale + uUvOffset;
#endif
}
