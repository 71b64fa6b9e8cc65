// The tiled slots' UV (docs/meshes.md, "Tiling by real size"): the mesh's
// UV times the preset's uvScale, or with FUR_TILE_BY_SIZE times its UV
// island's size in preset units over the tile size (attribute 11: the
// island's mesh units per UV unit), so strands are one size on the surface
// whatever each island's texel density; plus uvOffset. With
// FUR_MESH_COLOUR also what undoes it per island for fur.frag's
// diffuseAt (the mesh UV is (uv - offset) x vMeshUvPerTiled).

#ifdef FUR_TILE_BY_SIZE
layout(location = 11) in float aUnitsPerUv;
#ifdef FUR_MESH_COLOUR
out float vMeshUvPerTiled; // one value per island: the same at each corner of a triangle
#endif
#endif

vec2 tiledUv()
{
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
