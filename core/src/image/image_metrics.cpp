#include <fur/base/error.hpp>
#include <fur/image/image_metrics.hpp>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace fur {

namespace {

std::string sizeText(const Image& image)
{
    return std::to_string(image.width) + "x" + std::to_string(image.height) + "x" +
           std::to_string(image.channels);
}

void checkComparable(const Image& a, const Image& b, const char* place)
{
    if (a.width != b.width || a.height != b.height || a.channels != b.channels)
        throw Error::at(place, "", "image sizes differ: " + sizeText(a) + " vs " + sizeText(b));
    if (a.empty())
        throw Error::at(place, "", "images are empty (" + sizeText(a) + ")");
    if (a.pixels.size() != std::size_t(a.width) * a.height * a.channels || b.pixels.size() != a.pixels.size())
        throw Error::at(place, "", "pixel buffer does not match the image size " + sizeText(a));
}

// OIIO only reads through the buffer during compare; ImageBuf just has no
// const-wrapping constructor.
OIIO::ImageBuf wrap(const Image& image)
{
    const OIIO::ImageSpec spec(image.width, image.height, image.channels, OIIO::TypeDesc::FLOAT);
    return OIIO::ImageBuf(spec, const_cast<float*>(image.pixels.data()));
}

// The normalised 11-tap Gaussian (sigma 1.5) of Wang et al.; separable, so the
// 2D window is this applied along rows and then columns.
constexpr int kRadius = 5;
const std::array<double, 2 * kRadius + 1>& gaussianTaps()
{
    static const std::array<double, 2 * kRadius + 1> taps = [] {
        std::array<double, 2 * kRadius + 1> t{};
        double sum = 0.0;
        for (int i = -kRadius; i <= kRadius; ++i) {
            t[std::size_t(i + kRadius)] = std::exp(-double(i * i) / (2.0 * 1.5 * 1.5));
            sum += t[std::size_t(i + kRadius)];
        }
        for (double& v : t)
            v /= sum;
        return t;
    }();
    return taps;
}

// Gaussian-weighted local mean of `plane` (width x height); edges clamp so
// that border pixels are averaged over real values, not zero padding.
std::vector<double> blur(const std::vector<double>& plane, int width, int height)
{
    const auto& taps = gaussianTaps();
    std::vector<double> rows(plane.size()), out(plane.size());
    for (int y = 0; y < height; ++y) {
        const double* src = plane.data() + std::size_t(y) * width;
        for (int x = 0; x < width; ++x) {
            double sum = 0.0;
            for (int k = -kRadius; k <= kRadius; ++k)
                sum += taps[std::size_t(k + kRadius)] * src[std::clamp(x + k, 0, width - 1)];
            rows[std::size_t(y) * width + x] = sum;
        }
    }
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            double sum = 0.0;
            for (int k = -kRadius; k <= kRadius; ++k)
                sum += taps[std::size_t(k + kRadius)] *
                       rows[std::size_t(std::clamp(y + k, 0, height - 1)) * width + x];
            out[std::size_t(y) * width + x] = sum;
        }
    }
    return out;
}

// SSIM is defined on one channel; for colour images that is Rec. 709
// luminance, for masks (1-2 channels) the first channel.
std::vector<double> luminance(const Image& image, int channels)
{
    std::vector<double> y(std::size_t(image.width) * image.height);
    for (int py = 0; py < image.height; ++py) {
        for (int px = 0; px < image.width; ++px) {
            double v = image.at(px, py, 0);
            if (channels >= 3)
                v = 0.2126 * image.at(px, py, 0) + 0.7152 * image.at(px, py, 1) +
                    0.0722 * image.at(px, py, 2);
            y[std::size_t(py) * image.width + px] = v;
        }
    }
    return y;
}

double meanSsim(const Image& a, const Image& b, int channels)
{
    const int w = a.width, h = a.height;
    const std::vector<double> x = luminance(a, channels), y = luminance(b, channels);
    std::vector<double> xx(x.size()), yy(x.size()), xy(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        xx[i] = x[i] * x[i];
        yy[i] = y[i] * y[i];
        xy[i] = x[i] * y[i];
    }
    const std::vector<double> muX = blur(x, w, h), muY = blur(y, w, h);
    const std::vector<double> eXX = blur(xx, w, h), eYY = blur(yy, w, h), eXY = blur(xy, w, h);
    constexpr double c1 = 0.01 * 0.01, c2 = 0.03 * 0.03;
    double sum = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const double mx = muX[i], my = muY[i];
        const double varX = eXX[i] - mx * mx, varY = eYY[i] - my * my, cov = eXY[i] - mx * my;
        sum += ((2.0 * mx * my + c1) * (2.0 * cov + c2)) / ((mx * mx + my * my + c1) * (varX + varY + c2));
    }
    return sum / double(x.size());
}

} // namespace

ImageDifference compareImages(const Image& a, const Image& b, int channels)
{
    checkComparable(a, b, "compareImages");
    if (channels < 1 || channels > a.channels)
        throw Error::at("compareImages", "",
                        "cannot compare " + std::to_string(channels) + " channels of " + sizeText(a) +
                            " images");

    const OIIO::ImageBuf bufA = wrap(a), bufB = wrap(b);
    const OIIO::ROI roi(0, a.width, 0, a.height, 0, 1, 0, channels);
    // CompareResults::error means "some value exceeded the fail threshold";
    // with infinite thresholds it is set only when OIIO could not compare.
    constexpr float kNever = std::numeric_limits<float>::infinity();
    const OIIO::ImageBufAlgo::CompareResults r = OIIO::ImageBufAlgo::compare(bufA, bufB, kNever, kNever, roi);
    if (r.error || bufA.has_error() || bufB.has_error())
        throw Error::at("compareImages", "OpenImageIO", "compare failed");

    ImageDifference d;
    d.rmse = r.rms_error;
    d.maxAbs = r.maxerror;
    d.meanAbs = r.meanerror;
    // OIIO 2.4 already reports +inf when nothing differs, but the header's
    // promise should not rest on one library version's choice.
    d.psnr = d.rmse > 0.0 ? r.PSNR : std::numeric_limits<double>::infinity();
    d.ssim = meanSsim(a, b, channels);
    return d;
}

std::vector<unsigned char> differingPixels(const Image& a, const Image& b, double threshold, int channels)
{
    checkComparable(a, b, "differingPixels");
    if (channels < 1 || channels > a.channels)
        throw Error::at("differingPixels", "",
                        "cannot compare " + std::to_string(channels) + " channels of " + sizeText(a) +
                            " images");
    std::vector<unsigned char> region(std::size_t(a.width) * std::size_t(a.height), 0);
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x)
            for (int c = 0; c < channels; ++c)
                if (!(std::abs(double(a.at(x, y, c)) - double(b.at(x, y, c))) <= threshold))
                    region[std::size_t(y) * std::size_t(a.width) + std::size_t(x)] = 1;
    return region;
}

ImageDifference compareImagesWithin(const Image& a, const Image& b, const std::vector<unsigned char>& region,
                                    int channels)
{
    checkComparable(a, b, "compareImagesWithin");
    if (channels < 1 || channels > a.channels)
        throw Error::at("compareImagesWithin", "",
                        "cannot compare " + std::to_string(channels) + " channels of " + sizeText(a) +
                            " images");
    if (region.size() != std::size_t(a.width) * std::size_t(a.height))
        throw Error::at("compareImagesWithin", "",
                        "the region has " + std::to_string(region.size()) + " pixels, the images " +
                            std::to_string(std::size_t(a.width) * std::size_t(a.height)));
    double squares = 0.0, sum = 0.0, largest = 0.0;
    std::size_t values = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            if (!region[std::size_t(y) * std::size_t(a.width) + std::size_t(x)])
                continue;
            for (int c = 0; c < channels; ++c) {
                const double d = std::abs(double(a.at(x, y, c)) - double(b.at(x, y, c)));
                squares += d * d;
                sum += d;
                largest = std::max(largest, d);
                ++values;
            }
        }
    ImageDifference d;
    if (values == 0) {
        d.psnr = std::numeric_limits<double>::infinity();
        return d;
    }
    d.rmse = std::sqrt(squares / double(values));
    d.meanAbs = sum / double(values);
    d.maxAbs = largest;
    d.psnr = d.rmse > 0.0 ? 20.0 * std::log10(1.0 / d.rmse) : std::numeric_limits<double>::infinity();
    return d;
}

FurPixelDifference compareFurPixels(const Image& a, const Image& b, const float background[3],
                                    double threshold, int channels)
{
    checkComparable(a, b, "compareFurPixels");
    const std::size_t count = std::size_t(a.width) * std::size_t(a.height);
    std::vector<unsigned char> region(count, 0);
    std::vector<double> largest;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            bool unlike = false;
            double d = 0.0;
            for (int c = 0; c < std::min(channels, 3); ++c) {
                unlike = unlike || std::abs(double(a.at(x, y, c)) - background[c]) > threshold ||
                         std::abs(double(b.at(x, y, c)) - background[c]) > threshold;
                d = std::max(d, std::abs(double(a.at(x, y, c)) - double(b.at(x, y, c))));
            }
            if (unlike) {
                region[std::size_t(y) * std::size_t(a.width) + std::size_t(x)] = 1;
                largest.push_back(d);
            }
        }
    FurPixelDifference out;
    out.within = compareImagesWithin(a, b, region, channels);
    out.pixels = largest.size();
    if (!largest.empty()) {
        // Nearest rank: the smallest value at or above 99.9 % of them.
        const std::size_t rank = std::size_t(std::ceil(0.999 * double(largest.size()))) - 1;
        std::nth_element(largest.begin(), largest.begin() + std::ptrdiff_t(rank), largest.end());
        out.p999 = largest[rank];
    }
    return out;
}

Image differenceImage(const Image& a, const Image& b, double scale)
{
    checkComparable(a, b, "differenceImage");
    Image out(a.width, a.height, 4);
    for (int y = 0; y < a.height; ++y) {
        for (int x = 0; x < a.width; ++x) {
            for (int c = 0; c < 3; ++c) {
                // Masks (1-2 channels) show their single value as grey.
                const int source = a.channels >= 3 ? c : 0;
                const double d = std::abs(double(a.at(x, y, source)) - double(b.at(x, y, source))) * scale;
                // A NaN in a render is a difference a person must see: full brightness.
                out.at(x, y, c) = std::isnan(d) ? 1.0f : float(std::clamp(d, 0.0, 1.0));
            }
            out.at(x, y, 3) = 1.0f;
        }
    }
    return out;
}

} // namespace fur
