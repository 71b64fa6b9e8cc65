// Proof that leak checking in the asan run is real: this program renders a
// frame on the GL stack (so Mesa's own leaks are suppressed as usual), then
// leaks an allocation of its own. Under LeakSanitizer with the project's
// suppressions it must fail reporting exactly that leak, which ctest checks.
#include <fur/mesh/shapes.hpp>
#include <fur/preset/builtin_presets.hpp>
#include <fur/render/offscreen.hpp>
#include <fur/render/renderer.hpp>

#include <cstdio>

namespace {
// Out of line and through a volatile pointer, so nothing optimises the leak away.
[[gnu::noinline]] int* leakOnPurpose()
{
    return new int[64]{1};
}
int* volatile g_lost = nullptr;
} // namespace

int main()
{
    fur::OffscreenContext context;
    fur::Renderer renderer;
    renderer.setPreset(fur::defaultPreset());
    renderer.setMesh(fur::makeRoundedBox());
    fur::OffscreenFramebuffer framebuffer(64, 64);
    renderer.render({}, {framebuffer.framebuffer(), 0, 0, 64, 64});
    g_lost = leakOnPurpose();
    g_lost = nullptr; // the only pointer to it is gone: a leak
    std::printf("rendered and leaked 256 bytes\n");
    return 0;
}
