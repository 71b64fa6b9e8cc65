#pragma once
// Triangle clipping, setup and rasterization for the CPU reference renderer:
// the fixed-function part of the GL pipeline, written out plainly.

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace fur::reference {

// The lit variant's inputs to the fragment stage (perspective-correct like
// every smooth GLSL varying): each lobe's T'.H per light, and the
// per-vertex light terms.
struct LitVaryings {
    glm::dvec4 primaryCos{0.0};
    glm::dvec4 secondaryCos{0.0};
    glm::dvec3 diffuse{0.0}; // diffuse (base: Lambert) plus ambient
    glm::dvec3 rim{0.0};
    // Light through the fur (reference_self_shadow.hpp): each light's share
    // of `diffuse` without its radiance, the point and normal in world space
    // (the point from the mesh origin), the fur's whole length there (world
    // units) and the height the strand is lit at.
    glm::dvec4 lightDiffuse{0.0};
    glm::dvec3 point{0.0};
    glm::dvec3 normal{0.0};
    double furLength = 0.0;
    double height = 0.0;
    // The fur above the point to its tips, world units (0 on a bare part):
    // the own coat the fur's shadow leaves to the light through the fur.
    double coatAbove = 0.0;

    LitVaryings operator+(const LitVaryings& o) const
    {
        return {primaryCos + o.primaryCos,
                secondaryCos + o.secondaryCos,
                diffuse + o.diffuse,
                rim + o.rim,
                lightDiffuse + o.lightDiffuse,
                point + o.point,
                normal + o.normal,
                furLength + o.furLength,
                height + o.height,
                coatAbove + o.coatAbove};
    }
    LitVaryings operator-(const LitVaryings& o) const { return *this + o * -1.0; }
    LitVaryings operator*(double k) const
    {
        return {primaryCos * k, secondaryCos * k, diffuse * k,   rim * k,    lightDiffuse * k,
                point * k,      normal * k,       furLength * k, height * k, coatAbove * k};
    }
};

// What the vertex stage hands on: the clip-space position and the attributes
// the fragment stage interpolates.
struct ClipVertex {
    glm::dvec4 position;
    glm::dvec2 uv;
    glm::dvec4 colour;
    glm::dvec2 span{0.0}; // interpolated without perspective (GLSL noperspective)
    LitVaryings lit;
    glm::dvec3 fin{0.0}; // a fin's height, fade and 1 - occlusion (perspective-correct: fins.vert's vHeight,
                         // vFinFade, vOcclusion)
    // Tiled UV units per mesh UV unit: one value over a triangle (its UV
    // island's), taken flat from its first corner. A mesh colour reads at
    // (uv - uvOffset) / tiling.
    glm::dvec2 tiling{1.0};
    // Triplanar (modules/tiling.glsl's vTriplanarPoint, vTriplanarWeights):
    // the rest-pose point in tiles and the three planes' shares,
    // perspective-correct like every smooth varying.
    glm::dvec3 triplanarPoint{0.0};
    glm::dvec3 triplanarWeights{0.0};
};

// A triangle after clipping, the perspective divide and the viewport
// transform, its vertices in counter-clockwise order in window space so that
// every edge function is positive inside.
struct ScreenTriangle {
    glm::dvec2 window[3]; // GL window coordinates: pixels, y up
    double depth[3];      // window depth, (z_ndc + 1) / 2
    double invW[3];       // 1 / w_clip, for perspective-correct attributes
    glm::dvec2 uvOverW[3];
    glm::dvec4 colourOverW[3];
    glm::dvec2 span[3];
    LitVaryings litOverW[3];
    glm::dvec3 finOverW[3];
    glm::dvec3 pointOverW[3]; // triplanar
    glm::dvec3 weightsOverW[3];
    glm::dvec2 tiling{1.0}; // flat: the first corner's
    // The triangle's tiled UV per world step in its plane, a row for u and
    // one for v (from its corners' lit points and UVs: exact on a flat
    // triangle); zero where it has no area in world space.
    glm::dvec3 uvPerWorld[2] = {glm::dvec3(0.0), glm::dvec3(0.0)};
    int xMin, xMax, yMin, yMax; // pixels whose centres the bounding box holds, inside the viewport
};

struct FaceCulling {
    bool cullBack = false;
    bool frontClockwise = false; // glFrontFace(GL_CW): the mirrored model
};

// Clips the triangle against the near plane (z >= -w) in clip space
// (Sutherland-Hodgman, attributes interpolated linearly in clip space; for
// the noperspective span GL asks for a window-space parameter instead, which
// only differs for fur that crosses the near plane),
// projects it into a width x height viewport and appends the 0, 1 or 2
// triangles left after dropping degenerate, off-screen and culled ones.
void setupTriangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c, int width, int height,
                   const FaceCulling& culling, std::vector<ScreenTriangle>& out);

// The edge function of a -> b at p: positive when p lies to the left. The
// endpoints are taken in a fixed order, so the neighbour that walks a shared
// edge the other way gets exactly the negated value: no sample on the edge
// can be claimed by both triangles or by neither.
inline double edgeFunction(glm::dvec2 a, glm::dvec2 b, const glm::dvec2& p)
{
    const bool swapped = b.x < a.x || (b.x == a.x && b.y < a.y);
    if (swapped)
        std::swap(a, b);
    const double e = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
    return swapped ? -e : e;
}

// Top-left fill rule for a counter-clockwise triangle with y up: a sample
// exactly on an edge belongs to the triangle when the edge is a left edge
// (walked downwards) or a top edge (horizontal, walked towards -x).
inline bool ownsEdge(const glm::dvec2& a, const glm::dvec2& b)
{
    const double dy = b.y - a.y;
    return dy < 0.0 || (dy == 0.0 && b.x < a.x);
}

struct Fragment {
    int x = 0;
    int y = 0;          // GL row, 0 at the bottom
    double depth = 0.0; // interpolated linearly in window space
    glm::dvec2 uv;      // perspective-correct
    glm::dvec4 colour;  // perspective-correct
    glm::dvec2 span;    // linear in window space
    glm::dvec2 uvDx;    // d uv / d x and d uv / d y at the pixel centre (GLSL dFdx, dFdy)
    glm::dvec2 uvDy;
    LitVaryings lit;        // perspective-correct
    glm::dvec3 fin;         // perspective-correct
    glm::dvec2 tiling{1.0}; // flat
    // Triplanar: the point in tiles with its derivatives (each plane's UV
    // and UV derivatives are two of their components), and the shares.
    glm::dvec3 triplanarPoint{0.0};
    glm::dvec3 pointDx{0.0};
    glm::dvec3 pointDy{0.0};
    glm::dvec3 triplanarWeights{0.0};
    // A triplanar plane's copy of a fragment keeps the fragment's own tiled
    // UV here, where a mesh's colour is read (the rasterizer leaves it).
    glm::dvec2 meshColourUv{0.0};
    glm::dvec3 uvPerWorld[2] = {glm::dvec3(0.0), glm::dvec3(0.0)}; // flat: the triangle's
};

// Calls shade(fragment) for every pixel centre (x + 0.5, y + 0.5) in rows
// [rowBegin, rowEnd) that the triangle covers, row by row, left to right.
template <class Shade> void rasterize(const ScreenTriangle& t, int rowBegin, int rowEnd, Shade&& shade)
{
    const glm::dvec2& v0 = t.window[0];
    const glm::dvec2& v1 = t.window[1];
    const glm::dvec2& v2 = t.window[2];
    // Edge k is opposite vertex k, so its function is vertex k's weight.
    const bool owns0 = ownsEdge(v1, v2);
    const bool owns1 = ownsEdge(v2, v0);
    const bool owns2 = ownsEdge(v0, v1);
    const auto inside = [](double e, bool owns) { return e > 0.0 || (e == 0.0 && owns); };
    // The barycentric weights are linear in the window position; their
    // steps per pixel give the UV derivatives (the quotient rule on
    // uv = sum(l uv/w) / sum(l / w)).
    const double area = edgeFunction(v1, v2, v0);
    const glm::dvec3 ldx = glm::dvec3(v1.y - v2.y, v2.y - v0.y, v0.y - v1.y) / area;
    const glm::dvec3 ldy = glm::dvec3(v2.x - v1.x, v0.x - v2.x, v1.x - v0.x) / area;
    const glm::dvec2 uvwDx = ldx.x * t.uvOverW[0] + ldx.y * t.uvOverW[1] + ldx.z * t.uvOverW[2];
    const glm::dvec2 uvwDy = ldy.x * t.uvOverW[0] + ldy.y * t.uvOverW[1] + ldy.z * t.uvOverW[2];
    const glm::dvec3 pointwDx = ldx.x * t.pointOverW[0] + ldx.y * t.pointOverW[1] + ldx.z * t.pointOverW[2];
    const glm::dvec3 pointwDy = ldy.x * t.pointOverW[0] + ldy.y * t.pointOverW[1] + ldy.z * t.pointOverW[2];
    const double invWDx = ldx.x * t.invW[0] + ldx.y * t.invW[1] + ldx.z * t.invW[2];
    const double invWDy = ldy.x * t.invW[0] + ldy.y * t.invW[1] + ldy.z * t.invW[2];
    const int y0 = std::max(t.yMin, rowBegin);
    const int y1 = std::min(t.yMax, rowEnd - 1);
    for (int y = y0; y <= y1; ++y) {
        for (int x = t.xMin; x <= t.xMax; ++x) {
            const glm::dvec2 p(x + 0.5, y + 0.5);
            const double e0 = edgeFunction(v1, v2, p);
            const double e1 = edgeFunction(v2, v0, p);
            const double e2 = edgeFunction(v0, v1, p);
            if (!inside(e0, owns0) || !inside(e1, owns1) || !inside(e2, owns2))
                continue;
            const double sum = e0 + e1 + e2;
            const double l0 = e0 / sum;
            const double l1 = e1 / sum;
            const double l2 = e2 / sum;
            Fragment f;
            f.x = x;
            f.y = y;
            f.depth = l0 * t.depth[0] + l1 * t.depth[1] + l2 * t.depth[2];
            const double invW = l0 * t.invW[0] + l1 * t.invW[1] + l2 * t.invW[2];
            f.uv = (l0 * t.uvOverW[0] + l1 * t.uvOverW[1] + l2 * t.uvOverW[2]) / invW;
            f.colour = (l0 * t.colourOverW[0] + l1 * t.colourOverW[1] + l2 * t.colourOverW[2]) / invW;
            f.span = l0 * t.span[0] + l1 * t.span[1] + l2 * t.span[2];
            f.lit = (t.litOverW[0] * l0 + t.litOverW[1] * l1 + t.litOverW[2] * l2) * (1.0 / invW);
            f.fin = (l0 * t.finOverW[0] + l1 * t.finOverW[1] + l2 * t.finOverW[2]) / invW;
            f.tiling = t.tiling;
            f.uvPerWorld[0] = t.uvPerWorld[0];
            f.uvPerWorld[1] = t.uvPerWorld[1];
            f.uvDx = (uvwDx - f.uv * invWDx) / invW;
            f.uvDy = (uvwDy - f.uv * invWDy) / invW;
            f.triplanarPoint = (l0 * t.pointOverW[0] + l1 * t.pointOverW[1] + l2 * t.pointOverW[2]) / invW;
            f.pointDx = (pointwDx - f.triplanarPoint * invWDx) / invW;
            f.pointDy = (pointwDy - f.triplanarPoint * invWDy) / invW;
            f.triplanarWeights =
                (l0 * t.weightsOverW[0] + l1 * t.weightsOverW[1] + l2 * t.weightsOverW[2]) / invW;
            shade(f);
        }
    }
}

} // namespace fur::reference
