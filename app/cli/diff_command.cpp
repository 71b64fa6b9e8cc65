// diff: how far apart two images are, in the figures the accuracy tests and
// `fur bench` use, and optionally a picture of where they differ.

#include "commands.hpp"

#include <fur/base/error.hpp>
#include <fur/image/image_io.hpp>
#include <fur/image/image_metrics.hpp>

#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace furcli {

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

// A PSNR as the command prints it: two decimals and "dB", "inf" for no difference.
std::string decibels(double psnr)
{
    return (std::isinf(psnr) ? std::string("inf") : fixed(psnr, 2)) + " dB";
}

struct DiffOptions {
    std::vector<std::string> files;
    std::string out;
    double scale = 1.0;
    bool alpha = false;
    std::vector<double> background; // empty: no fur-pixel figures
};

int diff(const DiffOptions& o)
{
    const std::vector<std::string>& files = o.files;
    const bool alpha = o.alpha;

    const fur::Image a = loadForDiff(files[0]);
    const fur::Image b = loadForDiff(files[1]);
    // Checked here so that the message names the files, not just the sizes.
    if (a.width != b.width || a.height != b.height)
        throw fur::Error(files[0] + " is " + std::to_string(a.width) + "x" + std::to_string(a.height) + ", " +
                         files[1] + " is " + std::to_string(b.width) + "x" + std::to_string(b.height) +
                         ": images of different sizes cannot be compared");

    const fur::ImageDifference d = fur::compareImages(a, b, alpha ? 4 : 3);
    std::cout << "rmse: " << fixed(d.rmse, 6) << "\n"
              << "psnr: " << decibels(d.psnr) << "\n"
              << "ssim: " << fixed(d.ssim, 6) << "\n"
              << "max: " << fixed(d.maxAbs, 6) << "\n"
              << "mean: " << fixed(d.meanAbs, 6) << "\n";
    if (!o.background.empty()) {
        // The oracle's measure: only where either image differs from the background.
        const float background[3] = {float(o.background[0]), float(o.background[1]), float(o.background[2])};
        const fur::FurPixelDifference f = fur::compareFurPixels(a, b, background, 1.5 / 255.0, alpha ? 4 : 3);
        std::cout << "fur-pixels: " << f.pixels << "\n"
                  << "fur-psnr: " << decibels(f.within.psnr) << "\n"
                  << "fur-p99.9: " << fixed(f.p999 * 255.0, 1) << "/255\n";
    }
    if (!o.out.empty()) {
        fur::writePng(fur::differenceImage(a, b, o.scale), o.out);
        std::cout << "wrote " << o.out << "\n";
    }
    return 0;
}

} // namespace

Command addDiffCommand(CLI::App& fur)
{
    auto o = std::make_shared<DiffOptions>();
    CLI::App* app = fur.add_subcommand("diff", "compare two images (RMSE, PSNR, SSIM)");
    app->footer(R"(Compares two images of the same size and prints, one per line:
  rmse:  root mean square error (values in [0,1] units)
  psnr:  peak signal-to-noise ratio in dB, "inf" when the images are identical
  ssim:  mean structural similarity of the luminance (1 = identical)
  max:   largest absolute channel difference
  mean:  mean absolute channel difference
With --background R,G,B also, over the pixels where either image differs from that colour:
  fur-pixels: how many pixels that is
  fur-psnr:   PSNR over them
  fur-p99.9:  the 99.9th percentile of a pixel's largest channel difference, in 1/255
Only RGB is compared unless --alpha is given. Grey and RGB files count as opaque RGBA.
Exit code 0 when the images were compared, whether or not they differ; 1 when a file
cannot be read or the sizes differ.)");
    app->add_option("images", o->files, "the two images")->required()->expected(2)->type_name("A.png B.png");
    CLI::Option* out =
        app->add_option("--out", o->out, "write |A - B| x SCALE per channel as a PNG")->type_name("DIFF.png");
    app->add_option("--scale", o->scale, "how much --out amplifies the difference")
        ->check(CLI::PositiveNumber & finiteCheck())
        ->needs(out)
        ->capture_default_str();
    app->add_flag("--alpha", o->alpha, "compare alpha too");
    app->add_option("--background", o->background,
                    "also compare only the fur pixels: where either image differs from this colour (by over "
                    "1.5/255 in a channel), as the accuracy tests do")
        ->expected(3)
        ->delimiter(',')
        ->check(CLI::Range(0.0, 1.0))
        ->type_name("R,G,B");
    return {app, [o] { return diff(*o); }};
}

} // namespace furcli
