#include <fur/base/error.hpp>
#include <fur/groom/comb_brush.hpp>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace fur {

namespace {

std::vector<glm::dvec3> toDouble(const std::vector<glm::vec3>& v)
{
    return {v.begin(), v.end()};
}

int wrap(int i, int size)
{
    const int m = i % size;
    return m < 0 ? m + size : m;
}

// A texel under the brush: where it is in the map, its weight, and its
// tangent frame on the surface (for the comb).
struct Touched {
    int x = 0, y = 0;
    double weight = 0.0;
    glm::dvec3 tangent{0.0}, bitangent{0.0};
};

} // namespace

double brushWeight(const BrushSettings& brush, double distance)
{
    if (!(brush.radius > 0.0) || !(distance <= brush.radius))
        return 0.0;
    const double x = distance / brush.radius;
    const double inner = 1.0 - std::clamp(brush.falloff, 0.0, 1.0);
    if (x <= inner)
        return brush.strength;
    const double t = (x - inner) / (1.0 - inner); // 0 at the inner edge, 1 at the radius
    return brush.strength * (1.0 - t * t * (3.0 - 2.0 * t));
}

BrushSurface::BrushSurface(const Mesh& mesh)
    : BrushSurface(mesh, toDouble(mesh.positions), toDouble(mesh.normals), tangentFrames(mesh))
{
}

BrushSurface::BrushSurface(const Mesh& mesh, const Pose& pose) : BrushSurface(mesh, poseSurface(mesh, pose))
{
}

BrushSurface::BrushSurface(const Mesh& mesh, PosedSurface posed)
    : BrushSurface(mesh, std::move(posed.positions), std::move(posed.normals), std::move(posed.tangents))
{
}

BrushSurface::BrushSurface(const Mesh& mesh, std::vector<glm::dvec3> positions,
                           std::vector<glm::dvec3> normals, std::vector<glm::vec4> tangents)
    : m_uvs(mesh.uvs), m_normals(std::move(normals)), m_tangents(std::move(tangents)),
      m_picker(std::move(positions), mesh.indices)
{
    if (m_normals.size() != m_uvs.size() || m_tangents.size() != m_uvs.size() ||
        m_picker.positions().size() != m_uvs.size())
        throw Error::at("comb brush", "surface", "positions, normals, tangents and UVs differ in count");
}

std::optional<glm::dvec3> BrushSurface::tangentAt(const std::uint32_t* v, const glm::dvec3& b,
                                                  const glm::dvec3& normal) const
{
    glm::dvec3 tangent(0.0);
    for (int k = 0; k < 3; ++k)
        tangent += b[k] * glm::dvec3(m_tangents[v[k]]);
    tangent -= normal * glm::dot(normal, tangent);
    const double length = glm::length(tangent);
    if (!(length > 1e-12))
        return std::nullopt;
    return tangent / length;
}

BrushSurface::Frame BrushSurface::frameAt(const PickHit& hit) const
{
    const std::uint32_t* v = &m_picker.indices()[hit.triangle * 3];
    Frame f;
    for (int k = 0; k < 3; ++k)
        f.uv += hit.barycentric[k] * glm::dvec2(m_uvs[v[k]]);
    f.normal = normalAt(hit);
    const std::optional<glm::dvec3> tangent = tangentAt(v, hit.barycentric, f.normal);
    if (!tangent)
        return f;
    f.tangent = *tangent;
    f.bitangent = glm::cross(f.normal, f.tangent) * (m_tangents[v[0]].w < 0.0f ? -1.0 : 1.0);
    f.valid = true;
    return f;
}

glm::dvec3 BrushSurface::normalAt(const PickHit& hit) const
{
    const std::vector<std::uint32_t>& idx = m_picker.indices();
    glm::dvec3 n(0.0);
    for (int k = 0; k < 3; ++k)
        n += hit.barycentric[k] * m_normals[idx[hit.triangle * 3 + std::uint32_t(k)]];
    const double length = glm::length(n);
    return length > 1e-300 ? n / length : glm::dvec3(0.0, 0.0, 1.0);
}

MapPatch snapshot(const Image& map, int x, int y, int width, int height)
{
    MapPatch p{x, y, width, height, map.channels, {}};
    p.before.reserve(std::size_t(std::max(width, 0)) * std::size_t(std::max(height, 0)) *
                     std::size_t(map.channels));
    for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i)
            for (int c = 0; c < map.channels; ++c)
                p.before.push_back(map.at(wrap(x + i, map.width), wrap(y + j, map.height), c));
    return p;
}

void restore(Image& map, const MapPatch& patch)
{
    std::size_t k = 0;
    for (int j = 0; j < patch.height; ++j)
        for (int i = 0; i < patch.width; ++i)
            for (int c = 0; c < patch.channels; ++c)
                map.at(wrap(patch.x + i, map.width), wrap(patch.y + j, map.height), c) = patch.before[k++];
}

MapPatch boundingPatch(const Image& map, const MapPatch& a, const MapPatch& b)
{
    if (a.empty())
        return b;
    if (b.empty())
        return a;
    const int x0 = std::max(0, std::min(a.x, b.x)), y0 = std::max(0, std::min(a.y, b.y));
    const int x1 = std::min(map.width, std::max(a.x + a.width, b.x + b.width));
    const int y1 = std::min(map.height, std::max(a.y + a.height, b.y + b.height));
    return {x0, y0, x1 - x0, y1 - y0, map.channels, {}};
}

MapPatch CombBrush::dab(Image& map, const BrushSurface& surface, const glm::dvec3& centre,
                        const glm::dvec3& facing, const glm::dvec3& drag, const BrushSettings& brush)
{
    const bool comb = brush.mode == BrushMode::Comb;
    const bool smooth = brush.mode == BrushMode::Smooth;
    if ((comb && map.channels != 2) || (!comb && !smooth && map.channels != 1) ||
        (smooth && map.channels != 1 && map.channels != 2) || map.empty())
        throw Error::at("comb brush", "map",
                        std::to_string(map.channels) + " channels: a direction map has 2, a length map 1");
    if (!(brush.radius > 0.0) || !(brush.strength > 0.0))
        return {};

    // The texels whose centres lie on a triangle near the brush, within its
    // radius in space and facing the brush's side of the surface.
    std::vector<std::uint32_t> triangles;
    surface.m_picker.trianglesNear(centre, brush.radius, triangles);
    const std::vector<std::uint32_t>& idx = surface.m_picker.indices();
    const std::vector<glm::dvec3>& positions = surface.m_picker.positions();
    std::unordered_map<std::int64_t, Touched> touched; // a texel on a shared edge counts once
    const double w = map.width, h = map.height;
    for (const std::uint32_t t : triangles) {
        const std::uint32_t v[3] = {idx[t * 3], idx[t * 3 + 1], idx[t * 3 + 2]};
        const glm::dvec2 uv[3] = {glm::dvec2(surface.m_uvs[v[0]]) * glm::dvec2(w, h),
                                  glm::dvec2(surface.m_uvs[v[1]]) * glm::dvec2(w, h),
                                  glm::dvec2(surface.m_uvs[v[2]]) * glm::dvec2(w, h)};
        const double area =
            (uv[1].x - uv[0].x) * (uv[2].y - uv[0].y) - (uv[2].x - uv[0].x) * (uv[1].y - uv[0].y);
        if (!(std::abs(area) > 1e-12))
            continue; // no UV area: no texel
        const glm::dvec2 lo = glm::min(glm::min(uv[0], uv[1]), uv[2]),
                         hi = glm::max(glm::max(uv[0], uv[1]), uv[2]);
        for (int j = int(std::floor(lo.y - 0.5)); j <= int(std::ceil(hi.y - 0.5)); ++j)
            for (int i = int(std::floor(lo.x - 0.5)); i <= int(std::ceil(hi.x - 0.5)); ++i) {
                const glm::dvec2 p(i + 0.5, j + 0.5); // texel centre, in texels (unwrapped)
                const double b1 =
                    ((p.x - uv[0].x) * (uv[2].y - uv[0].y) - (uv[2].x - uv[0].x) * (p.y - uv[0].y)) / area;
                const double b2 =
                    ((uv[1].x - uv[0].x) * (p.y - uv[0].y) - (p.x - uv[0].x) * (uv[1].y - uv[0].y)) / area;
                const double b0 = 1.0 - b1 - b2;
                const double eps = -1e-12;
                if (b0 < eps || b1 < eps || b2 < eps)
                    continue;
                const glm::dvec3 point = b0 * positions[v[0]] + b1 * positions[v[1]] + b2 * positions[v[2]];
                const double weight = brushWeight(brush, glm::length(point - centre));
                if (!(weight > 0.0))
                    continue;
                glm::dvec3 normal = b0 * surface.m_normals[v[0]] + b1 * surface.m_normals[v[1]] +
                                    b2 * surface.m_normals[v[2]];
                if (glm::dot(normal, facing) < 0.0)
                    continue; // the far side of a thin part
                const int x = wrap(i, map.width), y = wrap(j, map.height);
                const std::int64_t key = std::int64_t(y) * map.width + x;
                if (touched.count(key))
                    continue;
                Touched texel{x, y, weight, {}, {}};
                if (comb) {
                    normal = glm::normalize(normal);
                    const std::optional<glm::dvec3> tangent = surface.tangentAt(v, {b0, b1, b2}, normal);
                    if (!tangent)
                        continue;
                    texel.tangent = *tangent;
                    texel.bitangent =
                        glm::cross(normal, texel.tangent) * (surface.m_tangents[v[0]].w < 0.0f ? -1.0 : 1.0);
                }
                touched.emplace(key, texel);
            }
    }
    if (touched.empty())
        return {};

    // The rectangle they span (the whole width or height where they wrap).
    int x0 = map.width, y0 = map.height, x1 = -1, y1 = -1;
    for (const auto& [key, t] : touched) {
        x0 = std::min(x0, t.x), x1 = std::max(x1, t.x);
        y0 = std::min(y0, t.y), y1 = std::max(y1, t.y);
    }
    MapPatch patch = snapshot(map, x0, y0, x1 - x0 + 1, y1 - y0 + 1);

    // Smooth: towards the mean under the brush (taken before any change).
    std::vector<double> mean(std::size_t(map.channels), 0.0);
    if (smooth) {
        for (const auto& [key, t] : touched)
            for (int c = 0; c < map.channels; ++c)
                mean[std::size_t(c)] += map.at(t.x, t.y, c);
        for (double& m : mean)
            m /= double(touched.size());
    }
    bool changed = false;
    for (const auto& [key, t] : touched) {
        const double k = t.weight;
        if (comb) {
            const glm::dvec2 along(glm::dot(drag, t.tangent), glm::dot(drag, t.bitangent));
            const double length = glm::length(along);
            if (!(length > 1e-12))
                continue; // no drag in this texel's plane
            const glm::dvec2 target = along / length;
            glm::dvec2 m(map.at(t.x, t.y, 0) * 2.0 - 1.0, map.at(t.x, t.y, 1) * 2.0 - 1.0);
            m += (target - m) * k;
            if (glm::length(m) > 1.0)
                m = glm::normalize(m);
            map.at(t.x, t.y, 0) = float(0.5 + 0.5 * m.x);
            map.at(t.x, t.y, 1) = float(0.5 + 0.5 * m.y);
        } else {
            for (int c = 0; c < map.channels; ++c) {
                const double value = map.at(t.x, t.y, c);
                double next = value;
                switch (brush.mode) {
                case BrushMode::Lengthen:
                    next = value < 1.0 ? value + k * (1.0 - value) : value;
                    break;
                case BrushMode::Shorten:
                    next = value * (1.0 - 0.5 * k);
                    break;
                case BrushMode::Cut:
                    next = value * (1.0 - k);
                    break;
                case BrushMode::Smooth:
                    next = value + k * (mean[std::size_t(c)] - value);
                    break;
                case BrushMode::Comb:
                    break;
                }
                map.at(t.x, t.y, c) = float(next);
            }
        }
        changed = true;
    }
    if (!changed)
        return {};
    map.highDynamicRange = true; // painted values are not k/255
    return patch;
}

} // namespace fur
