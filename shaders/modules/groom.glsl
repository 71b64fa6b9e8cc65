// Grooming (FUR_GROOM, docs/grooming.md): the direction map and gravity bend
// the strand, a curve of unit direction integrated from the root, so bends
// keep its length (attribute 9, uDirectionMap).

#include "deformation.glsl"

#ifdef FUR_GROOM
layout(location = 9) in vec4 aTangent; // xyz along +u, w the handedness
uniform sampler2D uDirectionMap;       // red along +T, green along +B, 0.5 = none; the mesh's UVs
const int kGroomSteps = 8;             // midpoint rule over the strand
vec3 gTangent;                         // posed, orthogonal to gNormal
vec3 gGroomDirection;                  // the map's direction in the tangent plane (unit)
float gGroomTip;                       // the turn at the tip, radians

// The posed vertex's tangent frame and the map's direction there: after deform().
void groomFrame()
{
    vec3 t = aTangent.xyz;
#ifdef FUR_SKIN
    t = skinnedTangent(t);
#endif
    // Orthogonal to the posed normal (morph targets move normals, not
    // tangents; Gram-Schmidt puts it back in the tangent plane).
    vec3 fallback = abs(gNormal.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0);
    gTangent = safeNormalize(t - gNormal * dot(gNormal, t), safeNormalize(cross(gNormal, cross(fallback, gNormal)), fallback));
    vec3 bitangent = cross(gNormal, gTangent) * (aTangent.w < 0.0 ? -1.0 : 1.0);
    // Within 1.5/255 of 0.5 is no bend: 8-bit files cannot hold 0.5 (128 is
    // 0.502) nor 16-bit ones exactly, and a strand straight against gravity
    // falls whichever way the least bend tilts it. Beyond, the band shrinks
    // each component continuously (docs/grooming.md).
    vec2 m = textureLod(uDirectionMap, aUv, 0.0).rg * 2.0 - 1.0;
    const float kNeutral = 1.5 / 255.0;
    m = sign(m) * max(abs(m) - kNeutral, 0.0) / (1.0 - kNeutral);
    float magnitude = min(length(m), 1.0);
    gGroomDirection = magnitude > 0.0 ? normalize(m.x * gTangent + m.y * bitangent) : gTangent;
    gGroomTip = uGroomAngle * magnitude;
}

// The strand's unit direction at height s (fraction of its length): the
// normal turned towards the map's direction by gGroomTip s^profile, then
// towards gravity by strength s^stiffness of the angle left to it.
vec3 strandDirection(float s)
{
    float a = gGroomTip * heightWeight(s, uGroomProfile);
    vec3 d = cos(a) * gNormal + sin(a) * gGroomDirection;
    float pull = uGravityStrength * heightWeight(s, uStiffness);
    if (pull > 0.0) {
        float c = clamp(dot(d, uGravity), -1.0, 1.0);
        // Towards gravity in the plane of d and gravity; straight against it,
        // the plane is undefined: the strand falls over its tangent.
        vec3 towards = safeNormalize(uGravity - d * c, gTangent);
        float turn = pull * acos(c);
        d = cos(turn) * d + sin(turn) * towards;
    }
    return d;
}

// The root-to-point offset at fraction u of a strand furLength long: the
// integral of its direction (midpoint rule), so its length is kept.
vec3 groomedOffset(float u, float furLength)
{
    vec3 sum = vec3(0.0);
    for (int k = 0; k < kGroomSteps; ++k)
        sum += strandDirection((float(k) + 0.5) / float(kGroomSteps) * u);
    return sum * (u * furLength / float(kGroomSteps));
}
#endif
