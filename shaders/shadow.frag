#version 330 core
// The shadow pass's fragment shader (FUR_SHADOW_CASTER): the depth alone,
// written by the fixed function; nothing is shaded.

void main()
{
}
