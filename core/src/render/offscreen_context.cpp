#include "render/gl/driver_pin.hpp"

#include <fur/base/error.hpp>
#include <fur/render/offscreen.hpp>

#include <epoxy/egl.h>

#include <cstdio>
#include <string>
#include <vector>

namespace fur {

namespace {

std::string eglErrorName(EGLint e)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "EGL error 0x%04X", unsigned(e));
    return buffer;
}

bool hasExtension(const char* list, const char* name)
{
    if (!list)
        return false;
    const std::string all = std::string(" ") + list + " ";
    return all.find(std::string(" ") + name + " ") != std::string::npos;
}

} // namespace

struct OffscreenContext::Impl {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
    std::string platform;
};

OffscreenContext::OffscreenContext() : m_impl(std::make_unique<Impl>())
{
    const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    std::string tried;
    const auto tryDisplay = [&](EGLDisplay display, const char* name) {
        if (m_impl->display != EGL_NO_DISPLAY)
            return;
        tried += std::string(tried.empty() ? "" : ", ") + name;
        EGLint major = 0, minor = 0;
        if (display != EGL_NO_DISPLAY && eglInitialize(display, &major, &minor)) {
            m_impl->display = display;
            m_impl->platform = name;
        }
    };
    if (hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless"))
        tryDisplay(eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr),
                   "surfaceless");
    if (m_impl->display == EGL_NO_DISPLAY && hasExtension(clientExtensions, "EGL_EXT_platform_device")) {
        EGLDeviceEXT devices[8];
        EGLint count = 0;
        if (eglQueryDevicesEXT(8, devices, &count) && count > 0)
            tryDisplay(eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[0], nullptr), "device");
    }
    if (m_impl->display == EGL_NO_DISPLAY)
        tryDisplay(eglGetDisplay(EGL_DEFAULT_DISPLAY), "default");
    if (m_impl->display == EGL_NO_DISPLAY)
        throw Error::at("EGL", "display",
                        "no EGL display could be initialised (tried " + tried +
                            "): " + eglErrorName(eglGetError()));

    if (!eglBindAPI(EGL_OPENGL_API))
        throw Error::at("EGL", "eglBindAPI",
                        "desktop OpenGL is not available: " + eglErrorName(eglGetError()));
    const EGLint configAttributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                       EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configCount = 0;
    // Surfaceless contexts need no config; use one when there is one.
    eglChooseConfig(m_impl->display, configAttributes, &config, 1, &configCount);
    const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                        3,
                                        EGL_CONTEXT_MINOR_VERSION,
                                        3,
                                        EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                        EGL_NONE};
    m_impl->context = eglCreateContext(m_impl->display, configCount > 0 ? config : EGL_NO_CONFIG_KHR,
                                       EGL_NO_CONTEXT, contextAttributes);
    if (m_impl->context == EGL_NO_CONTEXT) {
        const EGLint e = eglGetError();
        eglTerminate(m_impl->display);
        throw Error::at("EGL", m_impl->platform,
                        "cannot create an OpenGL 3.3 core context: " + eglErrorName(e));
    }
    makeCurrent();
    gl::keepDriverLoadedUnderSanitizers();
}

OffscreenContext::~OffscreenContext()
{
    eglMakeCurrent(m_impl->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(m_impl->display, m_impl->context);
    eglTerminate(m_impl->display);
}

void OffscreenContext::makeCurrent()
{
    if (!eglMakeCurrent(m_impl->display, EGL_NO_SURFACE, EGL_NO_SURFACE, m_impl->context))
        throw Error::at("EGL", "eglMakeCurrent", eglErrorName(eglGetError()));
}

const std::string& OffscreenContext::platform() const
{
    return m_impl->platform;
}

} // namespace fur
