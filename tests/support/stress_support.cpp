#include <furtest/stress_support.hpp>

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <sstream>

namespace furtest {

fur::Preset withDirectionalWind()
{
    fur::Preset p = fur::defaultPreset();
    p.wind.strength = 1.0;
    p.wind.direction = {0.0, 1.0, 0.0};
    return p;
}

fur::FrameParams framedView(const fur::Bounds& bounds, double aspect, double timeSeconds)
{
    fur::FrameParams params;
    fur::OrbitCamera orbit;
    orbit.yaw = 0.5;
    orbit.pitch = 0.6;
    orbit.frame(bounds, aspect);
    params.camera = orbit.toCamera(bounds);
    params.timeSeconds = timeSeconds;
    return params;
}

long long nonFinite(const fur::Image& image)
{
    long long n = 0;
    for (float v : image.pixels)
        n += std::isfinite(v) ? 0 : 1;
    return n;
}

double psnr(const fur::Image& a, const fur::Image& b)
{
    return fur::compareImages(a, b).psnr;
}

std::string decibels(double value)
{
    if (std::isinf(value))
        return "identical";
    std::ostringstream s;
    s.precision(1);
    s << std::fixed << value << " dB";
    return s.str();
}

void report(const std::string& name, const std::string& figure)
{
    std::printf("[stress] %s: %s\n", name.c_str(), figure.c_str());
    std::fflush(stdout);
    ::testing::Test::RecordProperty(name, figure);
}

} // namespace furtest
