#version 330 core
// A plain blended textured fill: one texture fetch and a blend per fragment,
// the least a shell fragment can cost.
in vec2 vUv;
uniform sampler2D uTexture;
out vec4 fragColour;
void main()
{
    fragColour = vec4(texture(uTexture, vUv).rgb, 0.5);
}
