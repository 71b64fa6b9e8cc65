// diff: how far apart two images are, in the figures the accuracy tests and
// `fur bench` use, and optionally a picture of where they differ.

#include "commands.hpp"

#include <fur/base/error.hpp>
#include <fur/image/image_io.hpp>
#include <fur/image/image_metrics.hpp>

#include <cmath>
#include <iostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace furcli {

const char* const kDiffHelp = R"(usage: fur diff A.png B.png [--out DIFF.png] [--scale S] [--alpha]

Compares two images of the same size and prints, one per line:
  rmse:  root mean square error (values in [0,1] units)
  psnr:  peak signal-to-noise ratio in dB, "inf" when the images are identical
  ssim:  mean structural similarity of the luminance (1 = identical)
  max:   largest absolute channel difference
  mean:  mean absolute channel difference
Only RGB is compared unless --alpha is given. Grey and RGB files count as
opaque RGBA. --out writes |A - B| * S per channel (S defaults to 1) as a PNG.
Exit code 0 when the images were compared, whether or not they differ; 1 when
a file cannot be read or the sizes differ.
)";

namespace {

fur::Image loadForDiff(const std::string& path)
{
    fur::LoadedImage loaded = fur::loadDiffuseMap(path);
    for (const std::string& w : loaded.warnings)
        std::cerr << "fur diff: " << path << ": warning: " << w << "\n";
    return std::move(loaded.image);
}

std::string fixed(double value, int decimals)
{
    std::ostringstream s;
    s.setf(std::ios::fixed);
    s.precision(decimals);
    s << value;
    return s.str();
}

} // namespace

int diffCommand(Arguments& args)
{
    const auto out = args.option("--out");
    const auto scaleText = args.option("--scale");
    const bool alpha = args.flag("--alpha");
    const std::vector<std::string> files = args.positionals();
    if (files.size() != 2)
        throw UsageError("expected two images");
    double scale = 1.0;
    if (scaleText) {
        if (!out)
            throw UsageError("--scale applies to the --out image; give --out DIFF.png too");
        scale = parseNumber(*scaleText, "--scale");
        if (!(scale > 0.0) || !std::isfinite(scale))
            throw UsageError("--scale: must be a positive number, got '" + *scaleText + "'");
    }

    const fur::Image a = loadForDiff(files[0]);
    const fur::Image b = loadForDiff(files[1]);
    // Checked here so that the message names the files, not just the sizes.
    if (a.width != b.width || a.height != b.height)
        throw fur::Error(files[0] + " is " + std::to_string(a.width) + "x" + std::to_string(a.height) + ", " +
                         files[1] + " is " + std::to_string(b.width) + "x" + std::to_string(b.height) +
                         ": images of different sizes cannot be compared");

    const fur::ImageDifference d = fur::compareImages(a, b, alpha ? 4 : 3);
    std::cout << "rmse: " << fixed(d.rmse, 6) << "\n"
              << "psnr: " << (std::isinf(d.psnr) ? std::string("inf") : fixed(d.psnr, 2)) << " dB\n"
              << "ssim: " << fixed(d.ssim, 6) << "\n"
              << "max: " << fixed(d.maxAbs, 6) << "\n"
              << "mean: " << fixed(d.meanAbs, 6) << "\n";
    if (out) {
        fur::writePng(fur::differenceImage(a, b, scale), *out);
        std::cout << "wrote " << *out << "\n";
    }
    return 0;
}

} // namespace furcli
