#include "ompl_semantic/experiments/AtomicFile.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fcntl.h>
#include <unistd.h>

#include "ompl_semantic/environment/InputError.h"

namespace ompl_semantic::campaign
{
    namespace fs = std::filesystem;

    std::string readText(const fs::path &file)
    {
        std::ifstream in(file, std::ios::binary);
        if (!in)
            throw InputError({file.string()}, "cannot read the file");
        std::ostringstream s;
        s << in.rdbuf();
        return s.str();
    }

    void writeAtomically(const fs::path &file, const std::string &text)
    {
        const fs::path tmp = file.string() + ".tmp" + std::to_string(::getpid());
        const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd < 0)
            throw std::runtime_error("cannot write " + tmp.string() + ": " + std::strerror(errno));
        std::size_t done = 0;
        while (done < text.size())
        {
            const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
            if (n < 0 && errno == EINTR)
                continue;
            if (n <= 0)
            {
                const int err = errno;
                ::close(fd);
                throw std::runtime_error("cannot write " + tmp.string() + ": " + std::strerror(err));
            }
            done += static_cast<std::size_t>(n);
        }
        ::fsync(fd);
        ::close(fd);
        fs::rename(tmp, file);
    }
} // namespace ompl_semantic::campaign
