#version 330 core
// Fewer shells drawn than authored, prefiltered (FUR_PREFILTERED, instead of
// FUR_SHELL_GROUPS): each drawn shell is its group's prefiltered layer, at
// the group's mean height (fur/render/prefiltered_shells.hpp). Modules:
// shaders/modules/.

#include "hidden_shells.glsl"
#include "prefiltered_shell.glsl"

void main()
{
    float hairLength = shellRoot();
    int shellIndex = gl_InstanceID + uFirstShell;
    placePrefilteredShell(shellIndex, groupBegin(shellIndex), groupBegin(shellIndex + 1), hairLength);
#ifdef FUR_HIDDEN_SHELL_CULL
    clipHiddenShell();
#endif
}
