#pragma once
// Reading and replacing the files of a campaign directory (also the task reports' files, tasks/).

#include <filesystem>
#include <string>

namespace ompl_semantic::campaign
{
    /** \brief The whole file. \throws InputError naming the file when it cannot be read. */
    std::string readText(const std::filesystem::path &file);

    /** \brief Writes \a text to a temporary file beside \a file, flushes it to disk, then renames it over \a file,
        so that a crash leaves either the old file or the new one, never half of one.
        \throws std::runtime_error when the temporary file cannot be written. */
    void writeAtomically(const std::filesystem::path &file, const std::string &text);
} // namespace ompl_semantic::campaign
