#include <fur/mesh/critter.hpp>
#include <fur/mesh/shapes.hpp>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>

namespace fur {

namespace {

// Adds the two triangles of a grid quad, counter-clockwise when the grid's
// u axis cross its v axis points outwards.
void addGridTriangles(Mesh& mesh, std::uint32_t base, int columns, int rows)
{
    const auto at = [&](int i, int j) { return base + std::uint32_t(j * (columns + 1) + i); };
    for (int j = 0; j < rows; ++j) {
        for (int i = 0; i < columns; ++i) {
            mesh.indices.insert(mesh.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            mesh.indices.insert(mesh.indices.end(), {at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    }
}

// Grid coordinates in [-1, 1] for one box face: a quarter of the segments on
// each side fall inside the rounded band, the rest span the flat middle.
std::vector<double> roundedBoxGrid(int segments, double bandFraction)
{
    const int band = std::max(1, segments / 4);
    const int middle = std::max(1, segments - 2 * band);
    std::vector<double> g;
    for (int k = 0; k <= band; ++k)
        g.push_back(-1.0 + bandFraction * k / band);
    for (int k = 1; k <= middle; ++k)
        g.push_back(-1.0 + bandFraction + (2.0 - 2.0 * bandFraction) * k / middle);
    for (int k = 1; k <= band; ++k)
        g.push_back(1.0 - bandFraction + bandFraction * k / band);
    return g;
}

} // namespace

Mesh makeRoundedBox(double halfSize, double edgeRadius, int segments)
{
    Mesh mesh;
    edgeRadius = std::clamp(edgeRadius, 0.0, halfSize);
    const double inner = halfSize - edgeRadius;
    const std::vector<double> grid = roundedBoxGrid(std::max(segments, 2), edgeRadius / halfSize);
    const int n = int(grid.size()) - 1;
    // Each face: outward normal axis, and u, v axes with u x v = normal.
    const glm::dvec3 faces[6][3] = {
        {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}},  {{-1, 0, 0}, {0, -1, 0}, {0, 0, 1}},
        {{0, 1, 0}, {-1, 0, 0}, {0, 0, 1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {1, 0, 0}, {0, -1, 0}},
    };
    for (const auto& f : faces) {
        const auto base = std::uint32_t(mesh.positions.size());
        for (int j = 0; j <= n; ++j) {
            for (int i = 0; i <= n; ++i) {
                const glm::dvec3 onCube = (f[0] + f[1] * grid[i] + f[2] * grid[j]) * halfSize;
                // Pull the cube point onto the rounded box: the nearest point of
                // the inner box plus the radius along the way out.
                const glm::dvec3 core = glm::clamp(onCube, glm::dvec3(-inner), glm::dvec3(inner));
                const glm::dvec3 out = onCube - core;
                const double len = glm::length(out);
                const glm::dvec3 normal = len > 0.0 ? out / len : f[0];
                mesh.positions.emplace_back(core + normal * edgeRadius);
                mesh.normals.emplace_back(normal);
                mesh.uvs.emplace_back(float((grid[i] + 1.0) * 0.5), float((grid[j] + 1.0) * 0.5));
            }
        }
        addGridTriangles(mesh, base, n, n);
    }
    return mesh;
}

Mesh makeUvSphere(double radius, int slices, int stacks)
{
    Mesh mesh;
    slices = std::max(slices, 3);
    stacks = std::max(stacks, 2);
    for (int j = 0; j <= stacks; ++j) {
        const double theta = glm::pi<double>() * (double(j) / stacks - 0.5); // -pi/2 (south) .. pi/2
        for (int i = 0; i <= slices; ++i) {
            const double phi = glm::two_pi<double>() * i / slices;
            // The poles exactly on the axis, so their copies share one position.
            const double ring = (j == 0 || j == stacks) ? 0.0 : std::cos(theta);
            const glm::dvec3 n(ring * std::cos(phi), ring * std::sin(phi),
                               j == 0        ? -1.0
                               : j == stacks ? 1.0
                                             : std::sin(theta));
            mesh.positions.emplace_back(n * radius);
            mesh.normals.emplace_back(n);
            mesh.uvs.emplace_back(float(double(i) / slices), float(double(j) / stacks));
        }
    }
    addGridTriangles(mesh, 0, slices, stacks);
    // Drop the zero-area triangles at the poles.
    std::vector<std::uint32_t> kept;
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        const glm::dvec3 a = mesh.positions[mesh.indices[t]], b = mesh.positions[mesh.indices[t + 1]],
                         c = mesh.positions[mesh.indices[t + 2]];
        if (glm::length(glm::cross(b - a, c - a)) > 1e-9 * radius * radius)
            kept.insert(kept.end(), mesh.indices.begin() + long(t), mesh.indices.begin() + long(t) + 3);
    }
    mesh.indices = std::move(kept);
    return mesh;
}

Mesh makeTorus(double majorRadius, double minorRadius, int majorSegments, int minorSegments)
{
    Mesh mesh;
    majorSegments = std::max(majorSegments, 3);
    minorSegments = std::max(minorSegments, 3);
    for (int j = 0; j <= minorSegments; ++j) {
        const double v = glm::two_pi<double>() * j / minorSegments;
        for (int i = 0; i <= majorSegments; ++i) {
            const double u = glm::two_pi<double>() * i / majorSegments;
            const glm::dvec3 ring(std::cos(u), std::sin(u), 0.0);
            const glm::dvec3 n = ring * std::cos(v) + glm::dvec3(0, 0, 1) * std::sin(v);
            mesh.positions.emplace_back(ring * majorRadius + n * minorRadius);
            mesh.normals.emplace_back(n);
            mesh.uvs.emplace_back(float(double(i) / majorSegments), float(double(j) / minorSegments));
        }
    }
    addGridTriangles(mesh, 0, majorSegments, minorSegments);
    return mesh;
}

Mesh makePlane(double halfSize, int subdivisions)
{
    Mesh mesh;
    subdivisions = std::max(subdivisions, 1);
    for (int j = 0; j <= subdivisions; ++j) {
        for (int i = 0; i <= subdivisions; ++i) {
            const double u = double(i) / subdivisions, v = double(j) / subdivisions;
            mesh.positions.emplace_back(float((2 * u - 1) * halfSize), float((2 * v - 1) * halfSize), 0.0f);
            mesh.normals.emplace_back(0.0f, 0.0f, 1.0f);
            mesh.uvs.emplace_back(float(u), float(v));
        }
    }
    addGridTriangles(mesh, 0, subdivisions, subdivisions);
    return mesh;
}

const std::vector<std::string>& builtinShapeNames()
{
    static const std::vector<std::string> names = {"box", "sphere", "torus", "plane", "critter"};
    return names;
}

std::optional<Mesh> makeBuiltinShape(std::string_view name)
{
    if (name == "box")
        return makeRoundedBox();
    if (name == "sphere")
        return makeUvSphere();
    if (name == "torus")
        return makeTorus();
    if (name == "plane")
        return makePlane();
    if (name == "critter")
        return makeCritter().mesh; // its rest pose: fur/sources's loadMeshByNameOrFile has its rig too
    return std::nullopt;
}

} // namespace fur
