// Fewer shells drawn than authored (FUR_SHELL_GROUPS, FUR_PREFILTERED): drawn
// shell k stands for its group of authored shells (shell_groups.hpp), placed
// from the authored shells' own positions.

#include "shell_position.glsl"

noperspective out vec2 vGroupSpan; // window pixels from the group's outermost shell to its innermost

// First authored shell of drawn shell k's group: ceil(k N / M) (shell_groups.hpp).
int groupBegin(int k)
{
    int drawn = int(uShellCount);
    return (k * uAuthored + drawn - 1) / drawn;
}

// Authored shell j (or a height between two) as the demo places it:
// (j + 1) x the authored spacing out, with the coefficient j / N.
vec3 authoredShellPosition(float j, float hairLength)
{
    float authored = float(uAuthored);
    float spacing = uAuthoredSpacing * hairLength;
    return shellPosition((j + 1.0) * spacing, j / authored, hairLength, authored * spacing);
}

// Window pixels from clip position `outer` to `inner`; zero where either
// is behind the eye.
vec2 windowSpan(vec4 outer, vec4 inner)
{
    return outer.w > 0.0 && inner.w > 0.0 ? (inner.xy / inner.w - outer.xy / outer.w) * uViewportHalf
                                          : vec2(0.0);
}
