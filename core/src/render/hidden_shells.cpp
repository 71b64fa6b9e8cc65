#include <fur/render/hidden_shells.hpp>

#include <fur/mesh/closed_surface.hpp>

#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fur {

namespace {

// A rotation or mirror times one scale: M^T M = s^2 I, to 1e-6 of s^2.
bool conformal(const glm::dmat3& m)
{
    const glm::dmat3 g = glm::transpose(m) * m;
    const double s2 = (g[0][0] + g[1][1] + g[2][2]) / 3.0;
    if (!(s2 > 0.0) || !std::isfinite(s2))
        return false;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            if (std::abs(g[i][j] - (i == j ? s2 : 0.0)) > 1e-6 * s2)
                return false;
    return true;
}

} // namespace

double hiddenShellClipFacing(double normalDeviation)
{
    const double faceAngle = std::acos(kHiddenShellFacing); // 60 degrees from the back's pole to the line
    return normalDeviation >= faceAngle ? 1.0 : std::cos(faceAngle - std::max(normalDeviation, 0.0));
}

namespace {

bool clippable(const SurfaceShape& shape)
{
    return shape.outward && shape.largestCrease <= kHiddenShellMaxCrease;
}

} // namespace

bool hiddenShellMesh(const Mesh& mesh)
{
    return clippable(surfaceShape(mesh));
}

HiddenShellSurface hiddenShellSurface(const Mesh& mesh)
{
    const SurfaceShape shape = surfaceShape(mesh);
    HiddenShellSurface s;
    s.clippable = clippable(shape);
    s.bendRadius = shape.smallestBendRadius;
    s.clipFacing.reserve(shape.normalDeviations.size());
    for (const double deviation : shape.normalDeviations)
        s.clipFacing.push_back(float(hiddenShellClipFacing(deviation)));
    return s;
}

bool hiddenShellsClippable(const HiddenShellScene& scene)
{
    // Written so that a NaN length or radius does not clip.
    const bool shortFur = scene.furLength <= kHiddenShellMaxLengthPerBendRadius * scene.bendRadius;
    return scene.clippableMesh && shortFur && !scene.posed && !scene.bent && conformal(scene.model) &&
           scene.eyeOutsideFur && scene.depthTested;
}

} // namespace fur
