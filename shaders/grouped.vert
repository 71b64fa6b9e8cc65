#version 330 core
// Fewer shells drawn than authored, composited (FUR_SHELL_GROUPS): drawn
// shell k stands for authored shells [begin, end) and lies where the
// outermost of them does; the fragment shader walks the others along the
// span to the innermost one (shell_groups.hpp). Modules: shaders/modules/.

#include "hidden_shells.glsl"
#include "lighting.glsl"
#include "shell_groups.glsl"

flat out int vGroupBegin; // the authored shells this drawn shell stands for
flat out int vGroupEnd;

void main()
{
    float hairLength = shellRoot();
    int shellIndex = gl_InstanceID + uFirstShell;
    int begin = groupBegin(shellIndex);
    int end = groupBegin(shellIndex + 1);
    vec3 vertex = authoredShellPosition(float(end - 1), hairLength);
    gl_Position = uModelViewProjection * vec4(vertex, 1.0);
    vGroupSpan = windowSpan(gl_Position, uModelViewProjection * vec4(authoredShellPosition(float(begin), hairLength), 1.0));
    vGroupBegin = begin;
    vGroupEnd = end;
    vColour = vec4(1.0);
#ifdef FUR_LIT
    // Lit once per fragment where the drawn shell lies (docs/shading.md).
    float authored = float(uAuthored);
    float outerHeight = float(end - 1) / authored;
    passLighting(vertex, strandTangent(outerHeight, float(end) / authored, hairLength, authored * (uAuthoredSpacing * hairLength)),
                 outerHeight);
#ifdef FUR_SELF_SHADOW
    passSelfShadow(vertex, authored * (uAuthoredSpacing * hairLength), outerHeight);
#endif
#ifdef FUR_SHADOW_MAP
    passShadowHeight(vertex, authored * (uAuthoredSpacing * hairLength) * (1.0 - outerHeight));
#endif
#endif
#ifdef FUR_HIDDEN_SHELL_CULL
    clipHiddenShell();
#endif
}
