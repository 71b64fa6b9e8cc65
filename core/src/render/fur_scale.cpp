#include <fur/render/fur_scale.hpp>

#include <fur/mesh/fur_parts.hpp>
#include <fur/mesh/mesh.hpp>

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace fur {

double FurScale::resolve(const Mesh& mesh, const std::vector<std::uint32_t>& bareParts) const
{
    switch (mode) {
    case Mode::Fit: {
        const Bounds b = furredBounds(mesh, bareParts);
        const double r = b.empty() ? 0.0 : b.radius();
        return r > 0.0 && std::isfinite(r) ? r / kDemoBoxRadius : 1.0;
    }
    case Mode::RealSize:
        return kPresetUnitMetres / mesh.unitMetres;
    case Mode::Value:
        break;
    }
    return value;
}

std::optional<FurScale> parseFurScale(const std::string& text)
{
    if (text == "fit")
        return FurScale{FurScale::Mode::Fit, 1.0};
    if (text == "real")
        return FurScale{FurScale::Mode::RealSize, 1.0};
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || !(v > 0.0) || !std::isfinite(v))
        return std::nullopt;
    return FurScale{FurScale::Mode::Value, v};
}

std::string toString(const FurScale& scale)
{
    switch (scale.mode) {
    case FurScale::Mode::Fit:
        return "fit";
    case FurScale::Mode::RealSize:
        return "real";
    case FurScale::Mode::Value:
        break;
    }
    std::ostringstream s;
    s.precision(17);
    s << scale.value;
    return s.str();
}

FurScale defaultFurScale(const Mesh& mesh)
{
    return mesh.unitMetres == kPresetUnitMetres ? FurScale{FurScale::Mode::RealSize, 1.0} : FurScale{};
}

} // namespace fur
