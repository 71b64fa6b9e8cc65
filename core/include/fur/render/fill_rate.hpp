#pragma once
// The machine's fill-rate ceiling: how long a plain blended, textured fill
// takes per fragment, to compare the shell pass against (docs/design.md, "Accuracy and speed are measured").

namespace fur {

struct FillRate {
    double secondsPerFragment = 0.0; // median over the repeats
    long long fragments = 0;         // fragments drawn per repeat
};

// Draws whole-viewport layers (one texture fetch, the fur blend function, no
// depth test) into `framebuffer` until at least `fragments` fragments are
// covered, `repeats` times, each timed with glFinish. Needs a current
// OpenGL 3.3 context; restores the GL state it changes.
FillRate measureBlendedFill(unsigned int framebuffer, int width, int height, long long fragments,
                            int repeats = 5);

} // namespace fur
