// A shell's place in the fur: the drawn shells' spacing and count, the
// length scale, the bends' stiffness, and the length map.

uniform float uShellSpacing; // thickness * N / M: the authored fur length over M shells
uniform float uShellCount;   // M, the shells drawn
uniform int uFirstShell;     // added to gl_InstanceID (0 for the single instanced draw)
uniform float uLengthScale;
#if defined(FUR_WIND) || defined(FUR_MOTION) || defined(FUR_GROOM)
uniform float uStiffness; // the bends' weight: pow(h, stiffness)
#endif
#ifdef FUR_LENGTH_TEXTURE
uniform sampler2D uLengthMap;
#endif
