#pragma once

#include <stdexcept>
#include <string>

namespace ompl_semantic
{
    /** \brief A location in an input file; line and column are 1-based, 0 when unknown. */
    struct FileLocation
    {
        std::string file;
        int line = 0;
        int column = 0;

        /** \brief "file:line:col", or "file" when the position is unknown. */
        std::string str() const
        {
            if (line <= 0)
                return file;
            return file + ":" + std::to_string(line) + ":" + std::to_string(column);
        }
    };

    /** \brief Bad input (a scene, experiment or mesh file): thrown before planning, with the location
        of the problem. The message reads "file:line:col: what is wrong"; the CLI prints it and exits 2. */
    class InputError : public std::runtime_error
    {
    public:
        InputError(FileLocation where, const std::string &what)
          : std::runtime_error(where.str() + ": " + what), where_(std::move(where)), what_(what)
        {
        }

        const FileLocation &where() const { return where_; }
        /** \brief The message without the location. */
        const std::string &problem() const { return what_; }

    private:
        FileLocation where_;
        std::string what_;
    };
}  // namespace ompl_semantic
