#pragma once
// One check for every framebuffer the core assembles: the bound
// GL_FRAMEBUFFER must be complete, or fur::Error names its owner and which
// of the owner's framebuffers it is.

#include <fur/base/error.hpp>

#include <epoxy/gl.h>

#include <string>
#include <string_view>

namespace fur::gl {

inline void checkFramebufferComplete(std::string_view owner, std::string_view which)
{
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        throw Error::at(owner, which, "incomplete, status 0x" + std::to_string(status));
}

} // namespace fur::gl
