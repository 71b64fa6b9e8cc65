#include "driver_pin.hpp"

#if defined(__SANITIZE_ADDRESS__) // gcc
#define FUR_PIN_GL_DRIVER 1
#elif defined(__has_feature) // clang
#if __has_feature(address_sanitizer)
#define FUR_PIN_GL_DRIVER 1
#endif
#endif

#ifdef FUR_PIN_GL_DRIVER
#include <cstring>
#include <dlfcn.h>
#include <link.h>
#endif

namespace fur::gl {

void keepDriverLoadedUnderSanitizers()
{
#ifdef FUR_PIN_GL_DRIVER
    dl_iterate_phdr(
        [](dl_phdr_info* info, std::size_t, void*) {
            const char* name = info->dlpi_name;
            if (name && (std::strstr(name, "/dri/") || std::strstr(name, "libgallium") ||
                         std::strstr(name, "libLLVM")))
                // RTLD_NODELETE on an object already loaded: a reference that
                // is never closed, and the object is never unmapped.
                dlopen(name, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
            return 0;
        },
        nullptr);
#endif
}

} // namespace fur::gl
