#pragma once
// fur::Image (floats, top row first) to QImage for thumbnails and screenshots.
#include <fur/image/image.hpp>

#include <QImage>

namespace furstudio {

// 1-channel images become grey, 4-channel RGBA; values are clamped to [0, 1].
QImage toQImage(const fur::Image& image);

} // namespace furstudio
