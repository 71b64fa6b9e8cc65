#include <fur/base/atomic_file.hpp>
#include <fur/base/error.hpp>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace fur {

namespace {

std::string systemReason(const char* what)
{
    return std::string(what) + ": " + std::strerror(errno);
}

} // namespace

void writeFileAtomically(const std::string& path, std::string_view content)
{
    namespace fs = std::filesystem;
    const fs::path target(path);
    const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
    // mkstemp: a unique name, so two saves never share a temporary file.
    std::string temp = (folder / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
    const int fd = ::mkstemp(temp.data());
    if (fd < 0)
        throw Error::at(path, "", systemReason("cannot create a temporary file in its folder"));

    auto failWith = [&](const std::string& reason) {
        ::close(fd);
        ::unlink(temp.c_str());
        throw Error::at(path, "", reason);
    };
    const char* data = content.data();
    std::size_t left = content.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, data, left);
        if (n < 0) {
            if (errno == EINTR)
                continue;
            failWith(systemReason("write failed"));
        }
        data += n;
        left -= std::size_t(n);
    }
    // Keep the permissions an existing file had (mkstemp creates 0600).
    struct stat st {};
    const mode_t mode = ::stat(path.c_str(), &st) == 0 ? (st.st_mode & 07777) : mode_t(0644);
    if (::fchmod(fd, mode) != 0)
        failWith(systemReason("cannot set permissions"));
    if (::fsync(fd) != 0)
        failWith(systemReason("flush to disk failed"));
    if (::close(fd) != 0) {
        ::unlink(temp.c_str());
        throw Error::at(path, "", systemReason("close failed"));
    }
    if (::rename(temp.c_str(), path.c_str()) != 0) {
        const std::string reason = systemReason("cannot replace the file");
        ::unlink(temp.c_str());
        throw Error::at(path, "", reason);
    }
    // The rename itself must reach the disk too.
    const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY);
    if (dir >= 0) {
        ::fsync(dir);
        ::close(dir);
    }
}

} // namespace fur
