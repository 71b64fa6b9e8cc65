#include "render/gl/gpu_texture.hpp"
#include "render/gl/shader_program.hpp"
#include "render/gl/state_guard.hpp"

#include <fur/render/fill_rate.hpp>
#include <fur/texture/texture_generator.hpp>

#include <algorithm>
#include <chrono>
#include <vector>

namespace fur {

FillRate measureBlendedFill(unsigned int framebuffer, int width, int height, long long fragments, int repeats)
{
    const gl::StateGuard guard;
    const gl::Program program = gl::buildProgram("fill-rate shader", gl::embeddedShaderSource("fill.vert"),
                                                 gl::embeddedShaderSource("fill.frag"));
    // A real texture (a leopard pattern) so the fetch is not from a 1x1 cache line.
    GeneratorSpec spec;
    spec.name = "leopard";
    const float white[4] = {1, 1, 1, 1};
    const gl::Texture texture = gl::uploadTexture(generateTexture(spec), false, white);
    const gl::VertexArray empty = gl::createVertexArray();

    const long long perLayer = std::max(1LL, (long long)width * height);
    const int layers = int(std::max(1LL, (fragments + perLayer - 1) / perLayer));
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
    glViewport(0, 0, width, height);
    glUseProgram(program.id());
    glUniform1i(glGetUniformLocation(program.id(), "uTexture"), 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, texture.id());
    glBindVertexArray(empty.id());
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);

    std::vector<double> seconds;
    glDrawArraysInstanced(GL_TRIANGLES, 0, 3, 1); // warm-up: shader compile, texture residency
    glFinish();
    for (int r = 0; r < std::max(1, repeats); ++r) {
        const auto start = std::chrono::steady_clock::now();
        glDrawArraysInstanced(GL_TRIANGLES, 0, 3, layers);
        glFinish();
        seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    std::nth_element(seconds.begin(), seconds.begin() + long(seconds.size() / 2), seconds.end());
    FillRate result;
    result.fragments = perLayer * layers;
    result.secondsPerFragment = seconds[seconds.size() / 2] / double(result.fragments);
    return result;
}

} // namespace fur
