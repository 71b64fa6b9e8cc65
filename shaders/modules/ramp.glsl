// The colour ramp: stops sorted by position on the CPU.

const int kMaxStops = 16;
uniform int uRampCount;
uniform int uRampMode; // 0 linear, 1 constant, 2 smooth
uniform float uRampPosition[kMaxStops];
uniform vec4 uRampColour[kMaxStops];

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
