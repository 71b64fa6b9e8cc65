#include <fur/base/error.hpp>

namespace fur {

Error Error::at(std::string_view source, std::string_view place, std::string_view reason)
{
    std::string message;
    for (std::string_view part : {source, place}) {
        if (!part.empty()) {
            message += part;
            message += ": ";
        }
    }
    message += reason;
    return Error(message);
}

} // namespace fur
