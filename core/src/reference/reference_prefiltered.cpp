#include "reference/reference_prefiltered.hpp"

#include <fur/image/image.hpp>

#include <algorithm>
#include <cmath>

namespace fur::reference {

glm::dvec4 compositeGroup(const glm::dvec4& diffuse, double mask,
                          const std::vector<glm::dvec4>& authoredColours, std::pair<int, int> group)
{
    glm::dvec3 premultiplied(0.0);
    double alpha = 0.0;
    for (int j = group.first; j <= group.second; ++j) {
        const glm::dvec4 c = diffuse * authoredColours[std::size_t(j)];
        const double a = std::clamp(c.a * mask, 0.0, 1.0);
        premultiplied = glm::clamp(glm::dvec3(c), 0.0, 1.0) * a + premultiplied * (1.0 - a);
        alpha = a + alpha * (1.0 - a);
    }
    return {premultiplied, alpha};
}

std::vector<MipmappedTexture> prefilteredLayers(const Image& diffuseImage, const Image& maskImage,
                                                const ShellSet& shells,
                                                const std::vector<glm::dvec4>& authoredColours)
{
    const MipmappedTexture diffuse = MipmappedTexture::boxFiltered(diffuseImage);
    const MipmappedTexture mask = MipmappedTexture::boxFiltered(maskImage);
    const int width = std::max(diffuse.level(0).width(), mask.level(0).width());
    const int height = std::max(diffuse.level(0).height(), mask.level(0).height());
    // A level's texel as the footprint: log2 of the source's texels it spans.
    const auto lodOf = [](const MipmappedTexture& t, int w, int h) {
        return std::log2(std::max(double(t.level(0).width()) / w, double(t.level(0).height()) / h));
    };
    std::vector<MipmappedTexture> layers;
    layers.reserve(shells.groups.size());
    for (const std::pair<int, int>& group : shells.groups) {
        std::vector<Texture> levels;
        for (int w = width, h = height;; w = std::max(w / 2, 1), h = std::max(h / 2, 1)) {
            const double diffuseLod = lodOf(diffuse, w, h), maskLod = lodOf(mask, w, h);
            // An 8-bit image: Texture rounds it to k/255 as the RGBA8 level stores it.
            Image level(w, h, 4);
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) {
                    const glm::dvec2 uv((x + 0.5) / w, (y + 0.5) / h);
                    const glm::dvec4 c = compositeGroup(diffuse.sample(uv, diffuseLod),
                                                        mask.sample(uv, maskLod).r, authoredColours, group);
                    for (int k = 0; k < 4; ++k)
                        level.at(x, y, k) = float(c[k]);
                }
            levels.emplace_back(level);
            if (w == 1 && h == 1)
                break;
        }
        layers.emplace_back(std::move(levels));
    }
    return layers;
}

} // namespace fur::reference
