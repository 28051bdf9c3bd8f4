#pragma once
// Shared helpers of the fuzz targets: a private scratch directory and the input written to a file in it
// (the scene and experiment loaders read paths, not strings).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <unistd.h>

namespace ompl_semantic::fuzz
{
    /** \brief A directory of this process under $TMPDIR (or /tmp), created on first use and empty apart from
        what the targets write: relative paths in an input (meshes, imports) resolve against it. */
    inline const std::string &scratchDir()
    {
        static const std::string dir = [] {
            const char *tmp = std::getenv("TMPDIR");
            std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/ompl_semantic_fuzz.XXXXXX";
            if (!mkdtemp(pattern.data()))
            {
                std::perror("mkdtemp");
                std::abort();
            }
            return pattern;
        }();
        return dir;
    }

    /** \brief Writes the input to scratchDir()/name and returns the path (aborts if it cannot: that is a
        broken harness, not a finding). */
    inline std::string writeInput(const std::uint8_t *data, std::size_t size, const std::string &name)
    {
        const std::string path = scratchDir() + "/" + name;
        std::FILE *f = std::fopen(path.c_str(), "wb");
        if (!f || (size && std::fwrite(data, 1, size, f) != size) || std::fclose(f) != 0)
        {
            std::perror(path.c_str());
            std::abort();
        }
        return path;
    }
}  // namespace ompl_semantic::fuzz
