// The colour ramp: stops sorted by position on the CPU.

#include "uniform_blocks.glsl"


vec4 sampleRamp(float t)
{
    if (t < uRampPosition[0])
        return uRampColour[0];
    int last = uRampCount - 1;
    if (t >= uRampPosition[last])
        return uRampColour[last];
    // First stop above t; coincident stops are skipped as on the CPU.
    int b = 1;
    while (b < last && !(t < uRampPosition[b]))
        ++b;
    int a = b - 1;
    if (uRampMode == 1)
        return uRampColour[a];
    float f = (t - uRampPosition[a]) / (uRampPosition[b] - uRampPosition[a]);
    if (uRampMode == 2)
        f = f * f * (3.0 - 2.0 * f);
    return mix(uRampColour[a], uRampColour[b], f);
}
