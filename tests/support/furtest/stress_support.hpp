#pragma once
// Helpers for the numerical stress tests: a framed camera for any mesh,
// finiteness checks on half-float renders (which can hold NaN, unlike
// RGBA8), and one line per measured figure, "[stress] case: figure", which
// docs/stress.md quotes.
#include <furtest/gl_fixture.hpp>

#include <fur/image/image_metrics.hpp>

#include <string>

namespace furtest {

// The default preset (Leopard) with the directional wind on: 1 unit of
// bend along +Y at the tips.
fur::Preset withDirectionalWind();
// The orbit camera framing `bounds` (yaw 0.5, pitch 0.6) for a width/height view.
fur::FrameParams framedView(const fur::Bounds& bounds, double aspect, double timeSeconds = 0.0);
// Non-finite values in the image.
long long nonFinite(const fur::Image& image);
// PSNR of a against b (+inf when identical).
double psnr(const fur::Image& a, const fur::Image& b);
// Prints "[stress] <name>: <figure>" and records it as a test property.
void report(const std::string& name, const std::string& figure);
std::string decibels(double psnr);

} // namespace furtest
