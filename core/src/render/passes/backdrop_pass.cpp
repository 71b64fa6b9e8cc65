#include "render/passes/backdrop_pass.hpp"

#include "render/gl/shader_program.hpp"

#include <glm/gtc/type_ptr.hpp>

namespace fur {

bool showsBackdrop(const Preset& preset, const FrameParams& params, const RenderTarget& target, bool hasMesh)
{
    return hasMesh && target.width > 0 && target.height > 0 && params.clear && preset.shading.lit() &&
           params.stage.backdropImage() != nullptr;
}

void drawBackdrop(RendererState& state, const FrameParams& params, const RenderTarget& target,
                  FrameStats& stats)
{
    const Ambient& ambient = params.stage.ambient;
    const Image& image = *params.stage.backdropImage();
    RendererState::BackdropImage& b = state.backdrop;
    if (b.picture != ambient.picture || b.image != &image) {
        // Repeating round the azimuth, clamped at the poles; no mipmaps: a
        // mipmap chain's derivatives jump where u wraps, drawing the seam.
        b.texture = gl::uploadTexture(image, false, kWhiteTexel);
        glBindTexture(GL_TEXTURE_2D, b.texture.id());
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        b.picture = ambient.picture;
        b.image = &image;
        ++state.uploads.backdrops;
    }
    if (!b.program) {
        b.program = gl::buildProgram("backdrop shader", gl::embeddedShaderSource("viewport.vert"),
                                     gl::embeddedShaderSource("backdrop.frag"));
        b.emptyVertices = gl::createVertexArray();
    }
    const double aspect = double(target.width) / double(target.height);
    const glm::dmat4 rotation(glm::dmat3(params.camera.view()));
    const glm::mat4 rayFromClip(glm::inverse(params.camera.projection(aspect) * rotation));
    // The ray into the stage's frame (the mesh's up its +Z), then turned
    // back by the environment's rotation.
    const glm::dmat3 frame = stageFrame(state.mesh->up);
    const glm::mat3 stageFromWorld(turnAboutUp(-ambient.rotationDegrees) * glm::transpose(frame));

    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDepthMask(GL_FALSE);
    const GLuint p = b.program.id();
    glUseProgram(p);
    glUniform1i(glGetUniformLocation(p, "uEnvironment"), 0);
    glUniformMatrix4fv(glGetUniformLocation(p, "uRayFromClip"), 1, GL_FALSE, glm::value_ptr(rayFromClip));
    glUniform4f(glGetUniformLocation(p, "uViewport"), float(target.x), float(target.y), float(target.width),
                float(target.height));
    glUniformMatrix3fv(glGetUniformLocation(p, "uStageFromWorld"), 1, GL_FALSE,
                       glm::value_ptr(stageFromWorld));
    glUniform1f(glGetUniformLocation(p, "uIntensity"), float(ambient.intensity));
    // A graded frame keeps colours to half float's largest (as the lit
    // shaders' FUR_GRADED); any other clips at 1.
    glUniform1f(glGetUniformLocation(p, "uCeiling"), params.stage.graded() ? 65504.0f : 1.0f);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, b.texture.id());
    glBindSampler(0, 0);
    glBindVertexArray(b.emptyVertices.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDepthMask(GL_TRUE);
    ++stats.drawCalls;
}

} // namespace fur
