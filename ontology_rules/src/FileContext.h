#pragma once
// Internal: locations inside one YAML file (1-based file:line:col from yaml-cpp's 0-based marks and from offsets
// inside scalars).
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "Ast.h"

namespace ompl_semantic::datalog::detail
{
    /** Locations inside one YAML file: maps marks and offsets inside scalars to 1-based positions. */
    struct FileCtx
    {
        std::string file;
        std::string raw;
        std::vector<std::size_t> lineStarts;

        FileCtx(std::string f, std::string r) : file(std::move(f)), raw(std::move(r))
        {
            lineStarts.push_back(0);
            for (std::size_t i = 0; i < raw.size(); ++i)
                if (raw[i] == '\n')
                    lineStarts.push_back(i + 1);
        }

        SourceLocation at(const YAML::Mark &m) const
        {
            if (m.line < 0)
                return {file, 0, 0};
            return {file, m.line + 1, m.column + 1};
        }

        int indentOf(int line0) const
        {
            if (line0 < 0 || static_cast<std::size_t>(line0) >= lineStarts.size())
                return 0;
            std::size_t i = lineStarts[line0];
            int n = 0;
            while (i < raw.size() && raw[i] == ' ')
                ++i, ++n;
            return n;
        }

        /** Locator for the text of a scalar node (exact for single-line plain and quoted scalars and
            for literal blocks). */
        Locator locator(const YAML::Node &node) const
        {
            YAML::Mark m = node.Mark();
            char c = (m.pos >= 0 && static_cast<std::size_t>(m.pos) < raw.size()) ? raw[m.pos] : ' ';
            bool quoted = c == '"' || c == '\'';
            bool block = c == '|' || c == '>';
            std::string text = node.Scalar();
            int blockIndent = block ? indentOf(m.line + 1) : 0;
            std::string f = file;
            int line0 = m.line, col0 = m.column;
            return [=](std::size_t offset) {
                int k = 0;
                std::size_t lastNl = std::string::npos;
                for (std::size_t i = 0; i < offset && i < text.size(); ++i)
                    if (text[i] == '\n')
                        ++k, lastNl = i;
                int inLine = static_cast<int>(lastNl == std::string::npos ? offset : offset - lastNl - 1);
                if (line0 < 0)
                    return SourceLocation{f, 0, 0};
                if (block)
                    return SourceLocation{f, line0 + 2 + k, blockIndent + 1 + inLine};
                if (k == 0)
                    return SourceLocation{f, line0 + 1, col0 + 1 + (quoted ? 1 : 0) + inLine};
                return SourceLocation{f, line0 + 1 + k, indentOf(line0 + k) + 1 + inLine};
            };
        }
    };
}  // namespace ompl_semantic::datalog::detail
