// Far from the origin and at extreme scales: the same fur, the same image.
// Positions are uploaded relative to the mesh centre and the camera is
// composed eye-relative in double (docs/design.md, "Numerical stability"); clip planes follow the
// bounds, so 1e-3-unit and 1e4-unit meshes both render.
#include <furtest/stress_support.hpp>

#include <glm/gtc/matrix_transform.hpp>

namespace {

class FarAndScaled : public furtest::GlTest {};

TEST_F(FarAndScaled, MeshAndCameraMovedTogetherGiveTheOriginImage)
{
    const fur::Preset p = furtest::withDirectionalWind();
    load(p);
    fur::FrameParams origin;
    origin.timeSeconds = 0.8; // wind mid-sway: a phase drift would show
    origin.camera = fur::demoCamera();
    const fur::Image reference = render(origin, 320, 180);
    for (double distance : {1e3, 1e5, 1e6}) {
        const glm::dvec3 offset(distance, -0.5 * distance, 0.25 * distance);
        fur::Mesh moved = fur::makeRoundedBox();
        for (glm::vec3& v : moved.positions)
            v = glm::vec3(glm::dvec3(v) + offset);
        m_renderer->setMesh(moved);
        fur::FrameParams far = origin;
        far.camera.eye += offset;
        far.camera.target += offset;
        const fur::Image image = render(far, 320, 180);
        const double db = furtest::psnr(image, reference);
        furtest::report("box and camera moved by " + std::to_string(int(distance)) + " units vs the origin",
                        furtest::decibels(db));
        // float positions are rounded to 2^-4 units at 1e6 before upload:
        // a fraction of a pixel here, so a small, bounded difference.
        EXPECT_GE(db, distance < 1e6 ? 40.0 : 30.0) << distance;
    }
}

TEST_F(FarAndScaled, TinyAndHugeMeshesFramedAutomaticallyLookTheSame)
{
    const auto scaled = [](double s) {
        fur::Preset p = furtest::withDirectionalWind();
        p.shells.thickness *= s;
        // The demo's sway takes its phase from the vertex position in mesh
        // units, so it is not scale-invariant by design; the directional
        // bend is, and stays on.
        p.wind.waveScale = 0.0;
        p.wind.strength *= s;
        fur::Mesh m = fur::makeRoundedBox();
        for (glm::vec3& v : m.positions)
            v = glm::vec3(glm::dvec3(v) * s);
        return std::pair{p, m};
    };
    const auto renderScaled = [&](double s) {
        auto [preset, mesh] = scaled(s);
        load(preset, mesh);
        // Half float, so that a NaN or infinity could show at all.
        return render(furtest::framedView(m_renderer->furBounds(), 16.0 / 9.0, 0.8), 320, 180, nullptr,
                      fur::ColourFormat::Rgba16F);
    };
    const fur::Image unit = renderScaled(1.0);
    for (double s : {1e-3, 1e4}) {
        const fur::Image image = renderScaled(s);
        const double db = furtest::psnr(image, unit);
        furtest::report("box of " + std::string(s < 1 ? "0.05" : "500000") + " units (scale " +
                            (s < 1 ? std::string("1e-3") : std::string("1e4")) + "), framed, vs scale 1",
                        furtest::decibels(db));
        EXPECT_GE(db, 40.0) << s;
        EXPECT_EQ(furtest::nonFinite(image), 0);
    }
}

} // namespace
