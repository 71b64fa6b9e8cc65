#version 330 core
// A full-viewport triangle per instance, for the fill-rate ceiling benchmark.
out vec2 vUv;
void main()
{
    vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)); // (0,0) (2,0) (0,2)
    vUv = p + vec2(float(gl_InstanceID) * 0.013);
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
