#include "map_inset.hpp"

#include <algorithm>

namespace furstudio {

QImage mapInsetImage(const fur::Image& map, MapInset which, int size)
{
    if (which == MapInset::None || map.width <= 0 || map.height <= 0 || map.channels <= 0 || size <= 0)
        return {};
    QImage image(size, size, QImage::Format_RGB32);
    const auto byte = [](float v) { return int(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); };
    for (int y = 0; y < size; ++y) {
        const int ty = std::min(int((y + 0.5) * map.height / size), map.height - 1);
        auto* row = reinterpret_cast<QRgb*>(image.scanLine(y));
        for (int x = 0; x < size; ++x) {
            const int tx = std::min(int((x + 0.5) * map.width / size), map.width - 1);
            if (which == MapInset::Length || map.channels < 2) {
                const int v = byte(map.at(tx, ty, 0));
                row[x] = qRgb(v, v, v);
            } else {
                row[x] = qRgb(byte(map.at(tx, ty, 0)), byte(map.at(tx, ty, 1)), 128);
            }
        }
    }
    return image;
}

} // namespace furstudio
