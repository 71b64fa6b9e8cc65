#pragma once
// Move-only ownership of one GL object name. Empty (name 0) is a valid state
// that needs no context, so members can be declared before a context exists.
// wrap() adopts a name owned elsewhere (Qt's framebuffer) without deleting it.

#include <epoxy/gl.h>

#include <utility>

namespace fur::gl {

template <void (*Delete)(GLuint)> class Handle {
public:
    Handle() = default;
    explicit Handle(GLuint name) : m_name(name), m_owned(true) {}
    static Handle wrap(GLuint name)
    {
        Handle h;
        h.m_name = name;
        h.m_owned = false;
        return h;
    }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    Handle(Handle&& other) noexcept
        : m_name(std::exchange(other.m_name, 0)), m_owned(std::exchange(other.m_owned, false)) {}
    Handle& operator=(Handle&& other) noexcept
    {
        if (this != &other) {
            reset();
            m_name = std::exchange(other.m_name, 0);
            m_owned = std::exchange(other.m_owned, false);
        }
        return *this;
    }
    ~Handle() { reset(); }

    GLuint id() const { return m_name; }
    explicit operator bool() const { return m_name != 0; }
    // Gives up ownership; the caller deletes the name.
    GLuint release()
    {
        m_owned = false;
        return std::exchange(m_name, 0);
    }
    void reset()
    {
        if (m_name != 0 && m_owned)
            Delete(m_name);
        m_name = 0;
        m_owned = false;
    }

private:
    GLuint m_name = 0;
    bool m_owned = false;
};

inline void deleteBuffer(GLuint n) { glDeleteBuffers(1, &n); }
inline void deleteVertexArray(GLuint n) { glDeleteVertexArrays(1, &n); }
inline void deleteTexture(GLuint n) { glDeleteTextures(1, &n); }
inline void deleteFramebuffer(GLuint n) { glDeleteFramebuffers(1, &n); }
inline void deleteRenderbuffer(GLuint n) { glDeleteRenderbuffers(1, &n); }
inline void deleteProgram(GLuint n) { glDeleteProgram(n); }
inline void deleteShader(GLuint n) { glDeleteShader(n); }
inline void deleteQuery(GLuint n) { glDeleteQueries(1, &n); }

using Buffer = Handle<deleteBuffer>;
using VertexArray = Handle<deleteVertexArray>;
using Texture = Handle<deleteTexture>;
using Framebuffer = Handle<deleteFramebuffer>;
using Renderbuffer = Handle<deleteRenderbuffer>;
using Program = Handle<deleteProgram>;
using Shader = Handle<deleteShader>;
using Query = Handle<deleteQuery>;

inline Buffer createBuffer()
{
    GLuint n = 0;
    glGenBuffers(1, &n);
    return Buffer(n);
}
inline VertexArray createVertexArray()
{
    GLuint n = 0;
    glGenVertexArrays(1, &n);
    return VertexArray(n);
}
inline Texture createTexture()
{
    GLuint n = 0;
    glGenTextures(1, &n);
    return Texture(n);
}
inline Framebuffer createFramebuffer()
{
    GLuint n = 0;
    glGenFramebuffers(1, &n);
    return Framebuffer(n);
}
inline Renderbuffer createRenderbuffer()
{
    GLuint n = 0;
    glGenRenderbuffers(1, &n);
    return Renderbuffer(n);
}

} // namespace fur::gl
