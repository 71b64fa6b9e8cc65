#version 330 core
// All M prefiltered layers read by one drawn shell (FUR_PREFILTERED with
// FUR_PREFILTERED_STACK M): the shell stands for the whole fur, at its mean
// height, where one prefiltered shell would; fur.frag walks the span to
// each layer and filters by each group's share. The mesh's triangles drawn
// once. Modules: shaders/modules/.

#include "hidden_shells.glsl"
#include "prefiltered_shell.glsl"

void main()
{
    float hairLength = shellRoot();
    placePrefilteredShell(gl_InstanceID + uFirstShell, 0, uAuthored, hairLength);
#ifdef FUR_HIDDEN_SHELL_CULL
    clipHiddenShell();
#endif
}
