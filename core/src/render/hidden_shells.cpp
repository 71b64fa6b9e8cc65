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

bool hiddenShellMesh(const Mesh& mesh)
{
    return closedOutwardSurface(mesh) && largestCreaseAngle(mesh) <= kHiddenShellMaxCrease;
}

bool hiddenShellsClippable(const HiddenShellScene& scene)
{
    return scene.clippableMesh && !scene.posed && !scene.bent && conformal(scene.model) &&
           scene.eyeOutsideFur && scene.depthTested;
}

} // namespace fur
