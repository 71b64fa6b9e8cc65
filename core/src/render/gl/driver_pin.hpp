#pragma once
// Sanitizer builds only (a no-op otherwise): keeps the loaded GL driver
// (Mesa's DRI/gallium driver and its LLVM) mapped until the process ends.
// eglTerminate or closing Qt's GLX display unloads the driver, and what it
// leaked then reaches LeakSanitizer at exit without symbols, so
// tests/sanitizers/lsan.supp could not name it and leak checking would have
// to be off for every program that draws.
namespace fur::gl {

void keepDriverLoadedUnderSanitizers();

} // namespace fur::gl
