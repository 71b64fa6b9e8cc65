#include "base/text_file.hpp"

#include <fur/base/error.hpp>

#include <fstream>
#include <sstream>

namespace fur {

std::string readTextFile(const std::string& path, std::string_view what)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw Error::at(path, "", "cannot open the " + std::string(what) + " for reading");
    std::ostringstream s;
    s << in.rdbuf();
    if (in.bad())
        throw Error::at(path, "", "read error");
    return s.str();
}

} // namespace fur
