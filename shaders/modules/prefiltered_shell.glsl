// A drawn shell that reads prefiltered layers (FUR_PREFILTERED,
// fur/render/prefiltered_shells.hpp): placed at its group's mean height.

#include "shell_groups.glsl"

flat out float vPrefilteredLayer; // the drawn shell: its layer of the 2D array

// Drawn shell `layer` standing for authored shells [begin, end), seen along
// the normal: placed at the group's mean height, as its authored shells j at
// (j + 1) spacings with the coefficient j / N average (the least parallax
// to any of them), with the window span they cover (fur.frag reads the
// layer filtered over it).
void placePrefilteredShell(int layer, int begin, int end, float hairLength)
{
    vGroupSpan = windowSpan(uModelViewProjection * vec4(authoredShellPosition(float(end - 1), hairLength), 1.0),
                            uModelViewProjection * vec4(authoredShellPosition(float(begin), hairLength), 1.0));
    float mean = 0.5 * float(begin + end - 1); // the mean j
    gl_Position = uModelViewProjection * vec4(authoredShellPosition(mean, hairLength), 1.0);
    vPrefilteredLayer = float(layer);
    vColour = vec4(1.0);
}
