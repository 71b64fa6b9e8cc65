// The triplanar projection (docs/meshes.md, "Triplanar projection"): the
// tiled slots read on the three axis planes of the rest-pose position in
// tiles (preset units over the tile size), each plane's share made from the
// rest normal per vertex. Included by modules/tiling.glsl (the vertex
// stage) and fur.frag; the reference's is reference_triplanar.cpp.

// Shares under this give way to the others (a plane's share is
// max(share - cutoff, 0), the three made to sum to 1 again): continuous in
// the normal, and a triangle whose corners all give a plane nothing skips
// that plane's reads (fur.frag's triplanarColour).
const float kTriplanarCutoff = 0.05;

// Plane k's UV at point p (in tiles): plane 0 faces x and reads (y, z),
// plane 1 faces y and reads (x, z), plane 2 faces z and reads (x, y).
vec2 triplanarUv(vec3 p, int plane)
{
    vec2 uv = plane == 0 ? p.yz : (plane == 1 ? p.xz : p.xy);
    return uv + uUvOffset;
}

// Each plane's share for a rest normal: |n_k|^sharpness over their sum,
// less the cutoff, summing to 1. A zero normal shares equally.
vec3 triplanarWeights(vec3 normal)
{
    float l = dot(normal, normal);
    vec3 n = l > 1e-20 ? abs(normal) * inversesqrt(l) : vec3(1.0);
    vec3 w = pow(n, vec3(uTriplanarSharpness)); // sharpness >= 1: pow(0, s) is 0
    w /= w.x + w.y + w.z;                       // the largest is >= 1/3 of the sum
    w = max(w - kTriplanarCutoff, 0.0);
    return w / (w.x + w.y + w.z);
}
