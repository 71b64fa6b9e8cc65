#include "qimage_conversion.hpp"

#include <algorithm>
#include <cmath>

namespace furstudio {

namespace {
uchar toByte(float v)
{
    if (!(v > 0.0f)) // NaN too
        return 0;
    return uchar(std::lround(std::min(v, 1.0f) * 255.0f));
}
} // namespace

QImage toQImage(const fur::Image& image)
{
    if (image.empty())
        return {};
    QImage out(image.width, image.height, QImage::Format_RGBA8888);
    for (int y = 0; y < image.height; ++y) {
        uchar* row = out.scanLine(y);
        for (int x = 0; x < image.width; ++x) {
            uchar* px = row + 4 * x;
            if (image.channels >= 3) {
                for (int c = 0; c < 3; ++c)
                    px[c] = toByte(image.at(x, y, c));
                px[3] = image.channels == 4 ? toByte(image.at(x, y, 3)) : 255;
            } else {
                px[0] = px[1] = px[2] = toByte(image.at(x, y, 0));
                px[3] = image.channels == 2 ? toByte(image.at(x, y, 1)) : 255;
            }
        }
    }
    return out;
}

} // namespace furstudio
