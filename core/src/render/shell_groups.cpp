#include <fur/render/shell_groups.hpp>

#include <algorithm>

namespace fur {

int shellGroupBegin(int k, int authored, int drawn)
{
    if (drawn <= 0)
        return 0;
    // ceil(k N / M) in integers: no rounding at exact multiples.
    const long long n = (long long)k * authored;
    return int((n + drawn - 1) / drawn);
}

std::vector<float> authoredShellColours(const ColourRamp& ramp, int authored)
{
    std::vector<float> rgba;
    rgba.reserve(std::size_t(std::max(authored, 0)) * 4);
    for (int j = 0; j < authored; ++j) {
        const glm::dvec4 c = ramp.sample(double(j) / authored);
        for (int i = 0; i < 4; ++i)
            rgba.push_back(float(c[i]));
    }
    return rgba;
}

} // namespace fur
