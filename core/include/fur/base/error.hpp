#pragma once
// One exception type for every failure the core reports to its callers.
// The message always names where the problem is (a file, a JSON path, a GL
// object) and why, so the editor and the CLI can show it unchanged.

#include <stdexcept>
#include <string>
#include <string_view>

namespace fur {

class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;

    // "<source>: <place>: <reason>", leaving out the parts that are empty.
    static Error at(std::string_view source, std::string_view place, std::string_view reason);
};

} // namespace fur
