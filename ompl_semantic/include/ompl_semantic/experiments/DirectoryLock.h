#pragma once
// One process at a time writes a campaign directory (bench, merge, task campaigns).

#include <filesystem>

namespace ompl_semantic::campaign
{
    /** \brief An exclusive lock on a campaign directory (DIR/.lock, flock(2)) for the lifetime of the object: two
        `bench` or `merge` processes on one directory cannot interleave their writes. The kernel releases the lock
        when the process ends, however it ends (a kill included); the file holds the process id of the holder, so
        that a refused process can name it, and is emptied on a normal release, so that a lock file still naming
        a process that has ended says that process was killed (the new holder warns that it took the lock over). */
    class DirectoryLock
    {
    public:
        /** \brief Creates \a dir if needed and takes its lock.
            \throws InputError naming \a dir and the holder's process id if another process holds it. */
        explicit DirectoryLock(const std::filesystem::path &dir);
        ~DirectoryLock();
        DirectoryLock(const DirectoryLock &) = delete;
        DirectoryLock &operator=(const DirectoryLock &) = delete;

    private:
        int fd_ = -1;
    };
}  // namespace ompl_semantic::campaign
