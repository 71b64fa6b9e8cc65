#version 330 core
// The environment behind the lit fur (fur/lighting/environment_backdrop.hpp):
// each pixel shows the radiance its eye ray meets, the equirectangular image
// read where the ray points in the stage's frame (its +Z the mesh's up) once
// turned back by the environment's rotation,
// times the ambient's intensity. Drawn after the clear, before the base;
// kept above 1 where the frame is graded (the resolve applies the exposure).
uniform sampler2D uEnvironment;
uniform mat4 uRayFromClip; // clip space to eye-relative world space (the view's translation left out)
uniform vec4 uViewport;    // the target's corner and size in pixels
uniform mat3 uStageFromWorld; // into the stage's frame, then turned back by the rotation
uniform float uIntensity;
uniform float uCeiling; // 1 where the frame is not graded: the backdrop clips at white as any colour
out vec4 outColour;

const float kPi = 3.14159265358979;

void main()
{
    vec2 ndc = (gl_FragCoord.xy - uViewport.xy) / uViewport.zw * 2.0 - 1.0;
    // Two points on the pixel's ray, so a perspective and a parallel view alike give its direction.
    vec4 near = uRayFromClip * vec4(ndc, -1.0, 1.0);
    vec4 far = uRayFromClip * vec4(ndc, 1.0, 1.0);
    vec3 d = normalize(far.xyz / far.w - near.xyz / near.w);
    d = uStageFromWorld * d;
    float u = -atan(d.y, d.x) / (2.0 * kPi); // clockwise seen from above, as a panorama from inside
    u = u < 0.0 ? u + 1.0 : u;
    float v = acos(clamp(d.z, -1.0, 1.0)) / kPi;
    vec3 radiance = textureLod(uEnvironment, vec2(u, v), 0.0).rgb * uIntensity;
    outColour = vec4(clamp(radiance, 0.0, uCeiling), 1.0);
}
