#pragma once
// How far apart two images are: the figures the accuracy tests and the
// benchmark report.

#include <fur/image/image.hpp>

namespace fur {

struct ImageDifference {
    double rmse = 0.0; // root mean square error over the compared channels, values in [0,1] units
    double psnr = 0.0; // 20 log10(1 / rmse) dB; +infinity for identical images
    double ssim =
        1.0; // mean structural similarity of the luminance (Wang et al. 2004, 11x11 Gaussian, sigma 1.5)
    double maxAbs = 0.0;  // largest absolute channel difference
    double meanAbs = 0.0; // mean absolute channel difference
};

// Compares the first `channels` channels (3: RGB, alpha ignored) of two
// images of the same size. Throws fur::Error when sizes or channel counts
// differ.
ImageDifference compareImages(const Image& a, const Image& b, int channels = 3);

// Where two images of the same size differ: one value per pixel (row-major,
// top row first), 1 where any of the first `channels` differs by more than
// `threshold`, else 0. Throws as compareImages.
std::vector<unsigned char> differingPixels(const Image& a, const Image& b, double threshold,
                                           int channels = 3);

// compareImages over the pixels `region` marks (non-zero; one per pixel, as
// differingPixels gives them): RMSE, PSNR, largest and mean difference of
// the first `channels`; SSIM stays 1 (a window measure, not defined on a
// scatter of pixels). An empty region differs nowhere (PSNR +infinity).
// Throws as compareImages, and when `region` has another pixel count.
ImageDifference compareImagesWithin(const Image& a, const Image& b, const std::vector<unsigned char>& region,
                                    int channels = 3);

// The oracle's measure (fur/reference/reference_renderer.hpp): two renders
// compared over the pixels where either differs from `background` (any of
// the first `channels` by more than `threshold`), so a frame that is mostly
// background cannot hide an error in its fur. `within` is
// compareImagesWithin over those pixels; `p999` the 99.9th percentile of a
// pixel's largest channel difference there (nearest rank), so a few pixels
// far off cannot hide behind many close ones either.
struct FurPixelDifference {
    ImageDifference within;
    double p999 = 0.0;
    std::size_t pixels = 0; // how many pixels were compared
};
FurPixelDifference compareFurPixels(const Image& a, const Image& b, const float background[3],
                                    double threshold = 1.5 / 255.0, int channels = 3);

// |a - b| * scale per RGB channel (clamped to [0,1]), alpha 1: for a person
// to see where two renders differ.
Image differenceImage(const Image& a, const Image& b, double scale = 1.0);

} // namespace fur
