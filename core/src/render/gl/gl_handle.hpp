#pragma once
// Move-only ownership of one GL object name. Empty (name 0) is a valid state
// that needs no context, so members can be declared before a context exists.
// Frameworks' own names (Qt's framebuffer) are passed as plain GLuint
// (RenderTarget) and never held here.

#include <epoxy/gl.h>

#include <utility>

namespace fur::gl {

template <void (*Delete)(GLuint)> class Handle {
public:
    Handle() = default;
    explicit Handle(GLuint name) : m_name(name) {}
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    Handle(Handle&& other) noexcept : m_name(std::exchange(other.m_name, 0)) {}
    Handle& operator=(Handle&& other) noexcept
    {
        if (this != &other) {
            reset();
            m_name = std::exchange(other.m_name, 0);
        }
        return *this;
    }
    ~Handle() { reset(); }

    GLuint id() const { return m_name; }
    explicit operator bool() const { return m_name != 0; }
    void reset()
    {
        if (m_name != 0)
            Delete(m_name);
        m_name = 0;
    }

private:
    GLuint m_name = 0;
};

inline void deleteBuffer(GLuint n)
{
    glDeleteBuffers(1, &n);
}
inline void deleteVertexArray(GLuint n)
{
    glDeleteVertexArrays(1, &n);
}
inline void deleteTexture(GLuint n)
{
    glDeleteTextures(1, &n);
}
inline void deleteFramebuffer(GLuint n)
{
    glDeleteFramebuffers(1, &n);
}
inline void deleteRenderbuffer(GLuint n)
{
    glDeleteRenderbuffers(1, &n);
}
inline void deleteProgram(GLuint n)
{
    glDeleteProgram(n);
}
inline void deleteShader(GLuint n)
{
    glDeleteShader(n);
}
inline void deleteQuery(GLuint n)
{
    glDeleteQueries(1, &n);
}
inline void deleteSampler(GLuint n)
{
    glDeleteSamplers(1, &n);
}

using Buffer = Handle<deleteBuffer>;
using VertexArray = Handle<deleteVertexArray>;
using Texture = Handle<deleteTexture>;
using Framebuffer = Handle<deleteFramebuffer>;
using Renderbuffer = Handle<deleteRenderbuffer>;
using Program = Handle<deleteProgram>;
using Shader = Handle<deleteShader>;
using Query = Handle<deleteQuery>;
using Sampler = Handle<deleteSampler>;

// glGen* returns one new name through a pointer; every create function is
// that call wrapped in its owner.
template <class H, void (*Gen)(GLsizei, GLuint*)> H generate()
{
    GLuint n = 0;
    Gen(1, &n);
    return H(n);
}

inline void genBuffer(GLsizei c, GLuint* n)
{
    glGenBuffers(c, n);
}
inline void genVertexArray(GLsizei c, GLuint* n)
{
    glGenVertexArrays(c, n);
}
inline void genTexture(GLsizei c, GLuint* n)
{
    glGenTextures(c, n);
}
inline void genFramebuffer(GLsizei c, GLuint* n)
{
    glGenFramebuffers(c, n);
}
inline void genRenderbuffer(GLsizei c, GLuint* n)
{
    glGenRenderbuffers(c, n);
}

inline Buffer createBuffer()
{
    return generate<Buffer, genBuffer>();
}
inline VertexArray createVertexArray()
{
    return generate<VertexArray, genVertexArray>();
}
inline Texture createTexture()
{
    return generate<Texture, genTexture>();
}
inline void genSampler(GLsizei c, GLuint* n)
{
    glGenSamplers(c, n);
}
inline Sampler createSampler()
{
    return generate<Sampler, genSampler>();
}
inline Framebuffer createFramebuffer()
{
    return generate<Framebuffer, genFramebuffer>();
}
inline Renderbuffer createRenderbuffer()
{
    return generate<Renderbuffer, genRenderbuffer>();
}

} // namespace fur::gl
