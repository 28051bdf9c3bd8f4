#include "ompl_semantic/experiments/DirectoryLock.h"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <string>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <ompl/util/Console.h>

#include "ompl_semantic/environment/InputError.h"

namespace fs = std::filesystem;

namespace ompl_semantic::campaign
{
    namespace
    {
        /** The process id written in the lock file, or 0. */
        long holderOf(int fd)
        {
            char text[32] = {};
            const ssize_t n = ::pread(fd, text, sizeof(text) - 1, 0);
            return n > 0 ? std::strtol(text, nullptr, 10) : 0;
        }
    }  // namespace

    DirectoryLock::DirectoryLock(const fs::path &dir)
    {
        fs::create_directories(dir);
        const fs::path file = dir / ".lock";
        fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
        if (fd_ < 0)
            throw InputError({file.string()}, std::string("cannot open the campaign directory's lock: ") + std::strerror(errno));
        if (::flock(fd_, LOCK_EX | LOCK_NB) != 0)
        {
            const long holder = holderOf(fd_);
            ::close(fd_);
            fd_ = -1;
            throw InputError({dir.string()}, "the campaign directory is in use by another process" +
                                                 (holder > 0 ? " (process " + std::to_string(holder) + ")" : std::string()) +
                                                 ": wait for it to end, or use another --out (lock " + file.string() + ")");
        }
        const long previous = holderOf(fd_);
        if (previous > 0 && previous != ::getpid() && ::kill(static_cast<pid_t>(previous), 0) != 0 && errno == ESRCH)
            OMPL_WARN("%s: took over the lock of process %ld, which ended without releasing it (killed?); runs it did not "
                      "finish are not in the directory",
                      dir.c_str(), previous);
        const std::string pid = std::to_string(::getpid()) + "\n";
        if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size()))
            OMPL_WARN("%s: could not write the process id into the lock file", file.c_str());
    }

    DirectoryLock::~DirectoryLock()
    {
        if (fd_ < 0)
            return;
        if (::ftruncate(fd_, 0) != 0)
        {
            // The lock is released anyway; the next holder only warns of a take-over that was not one.
        }
        ::flock(fd_, LOCK_UN);
        ::close(fd_);
    }
}  // namespace ompl_semantic::campaign
