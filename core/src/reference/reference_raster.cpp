#include "reference/reference_raster.hpp"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <cmath>

namespace fur::reference {

namespace {

// Signed distance-like value of a clip-space point from the near plane
// z = -w: inside (kept) where it is >= 0.
double nearDistance(const ClipVertex& v)
{
    return v.position.z + v.position.w;
}

// The point where the edge inside -> outside crosses the near plane. Always
// interpolated from the inside end, so the two triangles that share a
// clipped edge compute the same new vertex.
ClipVertex intersectNear(const ClipVertex& inside, const ClipVertex& outside)
{
    const double di = nearDistance(inside);
    const double t = di / (di - nearDistance(outside));
    ClipVertex v;
    v.position = inside.position + (outside.position - inside.position) * t;
    v.uv = inside.uv + (outside.uv - inside.uv) * t;
    v.colour = inside.colour + (outside.colour - inside.colour) * t;
    v.span = inside.span + (outside.span - inside.span) * t;
    v.lit = inside.lit + (outside.lit - inside.lit) * t;
    v.fin = inside.fin + (outside.fin - inside.fin) * t;
    v.tiling = inside.tiling; // the triangle's one value
    v.triplanarPoint = inside.triplanarPoint + (outside.triplanarPoint - inside.triplanarPoint) * t;
    v.triplanarWeights = inside.triplanarWeights + (outside.triplanarWeights - inside.triplanarWeights) * t;
    return v;
}

// Sutherland-Hodgman against the one plane: a triangle becomes a polygon of
// 0, 3 or 4 vertices. Returns the vertex count.
int clipNear(const ClipVertex (&in)[3], ClipVertex (&out)[4])
{
    int count = 0;
    for (int i = 0; i < 3; ++i) {
        const ClipVertex& cur = in[i];
        const ClipVertex& next = in[(i + 1) % 3];
        const bool curIn = nearDistance(cur) >= 0.0;
        const bool nextIn = nearDistance(next) >= 0.0;
        if (curIn)
            out[count++] = cur;
        if (curIn && !nextIn)
            out[count++] = intersectNear(cur, next);
        else if (!curIn && nextIn)
            out[count++] = intersectNear(next, cur);
    }
    return count;
}

struct Projected {
    glm::dvec2 window;
    double depth;
    double invW;
    glm::dvec2 uvOverW;
    glm::dvec4 colourOverW;
    glm::dvec2 span;
    LitVaryings litOverW;
    glm::dvec3 finOverW;
    glm::dvec3 pointOverW;
    glm::dvec3 weightsOverW;
};

Projected project(const ClipVertex& v, int width, int height)
{
    const double invW = 1.0 / v.position.w;
    const glm::dvec3 ndc = glm::dvec3(v.position) * invW;
    Projected p;
    p.window = glm::dvec2((ndc.x + 1.0) * 0.5 * width, (ndc.y + 1.0) * 0.5 * height);
    p.depth = (ndc.z + 1.0) * 0.5;
    p.invW = invW;
    p.uvOverW = v.uv * invW;
    p.colourOverW = v.colour * invW;
    p.span = v.span;
    p.litOverW = v.lit * invW;
    p.finOverW = v.fin * invW;
    p.pointOverW = v.triplanarPoint * invW;
    p.weightsOverW = v.triplanarWeights * invW;
    return p;
}

// Rows u and v of the affine map from a world step in the plane of the
// triangle to its UV step: a step d = a E1 + b E2 along its edges (the
// least-squares a, b: d need not lie exactly in the plane) moves the UV by
// a F1 + b F2.
void uvPerWorld(const Projected& a, const Projected& b, const Projected& c, glm::dvec3 (&out)[2])
{
    const auto point = [](const Projected& p) { return p.litOverW.point / p.invW; };
    const auto uv = [](const Projected& p) { return p.uvOverW / p.invW; };
    const glm::dvec3 e1 = point(b) - point(a), e2 = point(c) - point(a);
    const glm::dvec2 f1 = uv(b) - uv(a), f2 = uv(c) - uv(a);
    const double g11 = glm::dot(e1, e1), g12 = glm::dot(e1, e2), g22 = glm::dot(e2, e2);
    const double det = g11 * g22 - g12 * g12;
    if (!(det > 1e-12 * g11 * g22) || !std::isfinite(det))
        return;
    // (a, b) = G^-1 (E1.d, E2.d): d's weights on E1 and E2 are rows of G^-1 [E1 E2]^T.
    const glm::dvec3 onE1 = (g22 * e1 - g12 * e2) / det;
    const glm::dvec3 onE2 = (g11 * e2 - g12 * e1) / det;
    out[0] = f1.x * onE1 + f2.x * onE2;
    out[1] = f1.y * onE1 + f2.y * onE2;
}

bool finite(const Projected& p)
{
    return std::isfinite(p.window.x) && std::isfinite(p.window.y) && std::isfinite(p.depth) &&
           std::isfinite(p.invW);
}

void emitTriangle(const Projected& a, const Projected& b, const Projected& c, const glm::dvec2& tiling,
                  int width, int height, const FaceCulling& culling, std::vector<ScreenTriangle>& out)
{
    // Twice the signed area; positive when counter-clockwise in window space.
    const double area = edgeFunction(a.window, b.window, c.window);
    if (!(area != 0.0) || !std::isfinite(area))
        return; // degenerate (or non-finite): GL rasterizes no sample of it
    const bool counterClockwise = area > 0.0;
    const bool front = culling.frontClockwise ? !counterClockwise : counterClockwise;
    if (culling.cullBack && !front)
        return;

    const Projected* v[3] = {&a, &b, &c};
    if (!counterClockwise)
        std::swap(v[1], v[2]);
    ScreenTriangle t;
    t.tiling = tiling;
    uvPerWorld(a, b, c, t.uvPerWorld);
    double minX = v[0]->window.x, maxX = minX, minY = v[0]->window.y, maxY = minY;
    for (int i = 0; i < 3; ++i) {
        t.window[i] = v[i]->window;
        t.depth[i] = v[i]->depth;
        t.invW[i] = v[i]->invW;
        t.uvOverW[i] = v[i]->uvOverW;
        t.colourOverW[i] = v[i]->colourOverW;
        t.span[i] = v[i]->span;
        t.litOverW[i] = v[i]->litOverW;
        t.finOverW[i] = v[i]->finOverW;
        t.pointOverW[i] = v[i]->pointOverW;
        t.weightsOverW[i] = v[i]->weightsOverW;
        minX = std::min(minX, v[i]->window.x);
        maxX = std::max(maxX, v[i]->window.x);
        minY = std::min(minY, v[i]->window.y);
        maxY = std::max(maxY, v[i]->window.y);
    }
    // Pixel centres x + 0.5 inside [minX, maxX]; clamped in double first so
    // that coordinates far off-screen do not overflow int.
    const auto first = [](double lo, int size) {
        return int(std::clamp(std::ceil(lo - 0.5), 0.0, double(size)));
    };
    const auto last = [](double hi, int size) {
        return int(std::clamp(std::floor(hi - 0.5), -1.0, double(size - 1)));
    };
    t.xMin = first(minX, width);
    t.xMax = last(maxX, width);
    t.yMin = first(minY, height);
    t.yMax = last(maxY, height);
    if (t.xMin > t.xMax || t.yMin > t.yMax)
        return;
    out.push_back(t);
}

} // namespace

void setupTriangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c, int width, int height,
                   const FaceCulling& culling, std::vector<ScreenTriangle>& out)
{
    const ClipVertex in[3] = {a, b, c};
    ClipVertex polygon[4];
    const int count = clipNear(in, polygon);
    if (count < 3)
        return;
    Projected p[4];
    for (int i = 0; i < count; ++i) {
        // Kept vertices have z >= -w; with a perspective projection that
        // means w > 0, but a degenerate camera could still give w = 0.
        if (!(polygon[i].position.w > 0.0))
            return;
        p[i] = project(polygon[i], width, height);
        if (!finite(p[i]))
            return;
    }
    // The clipped polygon is convex: a fan from its first vertex keeps the
    // original winding in every piece.
    for (int i = 1; i + 1 < count; ++i)
        emitTriangle(p[0], p[i], p[i + 1], a.tiling, width, height, culling, out);
}

} // namespace fur::reference
