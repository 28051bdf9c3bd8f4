#include "ompl_semantic/environment/YamlReader.h"
#include "ompl_semantic/ontology_rules/YamlDocuments.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/stat.h>

namespace ompl_semantic
{
    namespace
    {
        std::string quoted(const YAML::Node &node)
        {
            if (node.IsScalar())
                return "'" + node.Scalar() + "'";
            if (node.IsSequence())
                return "a list of " + std::to_string(node.size());
            if (node.IsMap())
                return "a mapping";
            return "nothing";
        }

        bool isYaml11Boolean(const YAML::Node &node)
        {
            // A plain (untagged, unquoted) scalar that YAML 1.1 parsers read as a boolean.
            if (!node.IsScalar() || node.Tag() != "?")
                return false;
            static const std::set<std::string> words = {"y",   "Y",     "yes", "Yes", "YES", "n",     "N",
                                                        "no",  "No",    "NO",  "on",  "On",  "ON",    "off",
                                                        "Off", "OFF",   "true", "True", "TRUE", "false",
                                                        "False", "FALSE"};
            return words.count(node.Scalar()) > 0;
        }
    }  // namespace

    namespace
    {
        /** Where the second document starts: its '---' marker, else its first node. */
        FileLocation secondDocumentLocation(const std::string &path, const std::string &text,
                                            const std::vector<YAML::Node> &docs)
        {
            // Document start markers: "---" at the start of a line, followed by a blank or the end.
            std::vector<std::pair<int, int>> markers;
            int line = 1;
            for (std::size_t i = 0; i < text.size(); ++i)
            {
                if ((i == 0 || text[i - 1] == '\n') && text.compare(i, 3, "---") == 0 &&
                    (i + 3 == text.size() || text[i + 3] == ' ' || text[i + 3] == '\n' || text[i + 3] == '\r' ||
                     text[i + 3] == '\t'))
                    markers.emplace_back(line, 1);
                if (text[i] == '\n')
                    ++line;
            }
            // Every document after the first has a marker; the first may or may not.
            if (markers.size() >= docs.size() - 1 && markers.size() >= 1)
            {
                const auto &m = markers[markers.size() - (docs.size() - 1)];
                return {path, m.first, m.second};
            }
            const YAML::Mark mark = docs[1].Mark();
            if (!mark.is_null() && mark.line >= 0)
                return {path, mark.line + 1, mark.column + 1};
            return {path};
        }

        /** YAML's special floats, which std::stod does not read. */
        bool isYamlInfinityOrNan(const std::string &s)
        {
            static const std::set<std::string> words = {".inf", ".Inf", ".INF", "+.inf", "+.Inf", "+.INF",
                                                        "-.inf", "-.Inf", "-.INF", ".nan", ".NaN", ".NAN"};
            return words.count(s) > 0;
        }
    }  // namespace

    FileLocation locationOf(const std::string &file, const YAML::Node &node)
    {
        const YAML::Mark mark = node.Mark();
        if (mark.is_null() || mark.line < 0)
            return {file, 0, 0};
        return {file, mark.line + 1, mark.column + 1};
    }

    YAML::Node loadYamlFile(const std::string &path)
    {
        struct stat st;
        if (stat(path.c_str(), &st) != 0)
            throw InputError({path}, "cannot open file: no such file");
        if (S_ISDIR(st.st_mode))
            throw InputError({path}, "cannot open file: it is a directory");
        std::ifstream in(path, std::ios::binary);
        if (!in)
            throw InputError({path}, "cannot open file for reading");
        std::stringstream buffer;
        buffer << in.rdbuf();
        const std::string text = buffer.str();
        // A binary file would otherwise be echoed back as a garbled "scene" scalar.
        {
            int line = 1, col = 1;
            for (unsigned char c : text)
            {
                if (c == '\n')
                {
                    ++line;
                    col = 1;
                    continue;
                }
                if (c == 0 || (c < 0x20 && c != '\t' && c != '\r') || c == 0x7f)
                {
                    char hex[8];
                    std::snprintf(hex, sizeof hex, "0x%02x", c);
                    throw InputError({path, line, col}, std::string("not a text file: control byte ") + hex +
                                                            " (a YAML file is UTF-8 text)");
                }
                ++col;
            }
        }
        // yaml-cpp reports a tab in indentation as a generic error; find it ourselves for a clear message.
        {
            int line = 1;
            bool atLineStart = true;
            int col = 1;
            for (char c : text)
            {
                if (c == '\n')
                {
                    ++line;
                    col = 1;
                    atLineStart = true;
                    continue;
                }
                if (atLineStart && c == '\t')
                    throw InputError({path, line, col}, "tab character in indentation (YAML allows spaces only)");
                if (c != ' ')
                    atLineStart = false;
                ++col;
            }
        }
        try
        {
            // LoadAll, not Load: Load silently drops every document after the first.
            const std::vector<YAML::Node> docs = ompl_semantic::datalog::loadYamlDocuments(text);
            if (docs.size() > 1)
                throw InputError(secondDocumentLocation(path, text, docs),
                                 "a second YAML document (after '---'): the file must hold exactly one document");
            if (docs.empty() || !docs.front().IsDefined() || docs.front().IsNull())
                throw InputError({path}, "file is empty");
            return docs.front();
        }
        catch (const YAML::Exception &e)
        {
            throw InputError({path, e.mark.line + 1, e.mark.column + 1}, "YAML syntax error: " + e.msg);
        }
    }

    MapReader::MapReader(const std::string &file, const YAML::Node &node, std::string what)
      : file_(file), node_(node), what_(std::move(what))
    {
        if (!node.IsMap())
            throw InputError(locationOf(file, node), what_ + ": expected a mapping, got " + quoted(node));
        for (const auto &kv : node)
        {
            if (!kv.first.IsScalar())
                throw InputError(locationOf(file, kv.first), what_ + ": keys must be plain names");
            const std::string key = kv.first.Scalar();
            if (entries_.count(key))
                throw InputError(locationOf(file, kv.first), what_ + ": duplicate key '" + key + "'");
            entries_[key] = kv.second;
            order_.push_back(key);
        }
    }

    bool MapReader::has(const std::string &key) const
    {
        return entries_.count(key) > 0;
    }

    namespace
    {
        std::size_t editDistance(const std::string &a, const std::string &b)
        {
            std::vector<std::size_t> row(b.size() + 1);
            for (std::size_t j = 0; j <= b.size(); ++j)
                row[j] = j;
            for (std::size_t i = 1; i <= a.size(); ++i)
            {
                std::size_t diag = row[0];
                row[0] = i;
                for (std::size_t j = 1; j <= b.size(); ++j)
                {
                    const std::size_t up = row[j];
                    row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
                    diag = up;
                }
            }
            return row[b.size()];
        }
    }  // namespace

    YAML::Node MapReader::required(const std::string &key)
    {
        auto it = entries_.find(key);
        if (it == entries_.end())
        {
            // A typo of the required key is the likelier problem: point at it rather than at the mapping.
            for (const auto &kv : node_)
            {
                const std::string other = kv.first.Scalar();
                if (!used_.count(other) && key.size() >= 4 && editDistance(other, key) <= 2)
                    throw InputError(locationOf(file_, kv.first),
                                     what_ + ": unknown key '" + other + "' (did you mean '" + key + "'?)");
            }
            throw InputError(location(), what_ + ": missing required key '" + key + "'");
        }
        used_.insert(key);
        return it->second;
    }

    YAML::Node MapReader::optional(const std::string &key)
    {
        auto it = entries_.find(key);
        if (it == entries_.end())
            return YAML::Node(YAML::NodeType::Undefined);
        used_.insert(key);
        return it->second;
    }

    void MapReader::fail(const YAML::Node &at, const std::string &message) const
    {
        throw InputError(locationOf(file_, at), what_ + ": " + message);
    }

    double MapReader::number(const std::string &key)
    {
        return toNumber(file_, required(key), what_ + ": '" + key + "'");
    }

    double MapReader::number(const std::string &key, double fallback)
    {
        return has(key) ? number(key) : fallback;
    }

    double MapReader::positive(const std::string &key)
    {
        YAML::Node n = required(key);
        double v = toNumber(file_, n, what_ + ": '" + key + "'");
        if (!(v > 0.0))
            fail(n, "'" + key + "' must be positive, got " + n.Scalar());
        return v;
    }

    double MapReader::positive(const std::string &key, double fallback)
    {
        return has(key) ? positive(key) : fallback;
    }

    int MapReader::integer(const std::string &key, int fallback, int minimum, int maximum)
    {
        if (!has(key))
            return fallback;
        YAML::Node n = required(key);
        double v = toNumber(file_, n, what_ + ": '" + key + "'");
        if (v != std::floor(v) || v < minimum || v > maximum)
            fail(n, "'" + key + "' must be an integer in [" + std::to_string(minimum) + ", " +
                        std::to_string(maximum) + "], got " + n.Scalar());
        return static_cast<int>(v);
    }

    bool MapReader::boolean(const std::string &key, bool fallback)
    {
        if (!has(key))
            return fallback;
        YAML::Node n = required(key);
        if (n.IsScalar())
        {
            if (n.Scalar() == "true")
                return true;
            if (n.Scalar() == "false")
                return false;
        }
        fail(n, "'" + key + "' must be true or false, got " + quoted(n));
    }

    std::string MapReader::name(const std::string &key)
    {
        return toName(file_, required(key), what_ + ": '" + key + "'");
    }

    std::string MapReader::name(const std::string &key, const std::string &fallback)
    {
        return has(key) ? name(key) : fallback;
    }

    std::string MapReader::oneOf(const std::string &key, const std::vector<std::string> &allowed,
                                 const std::string &fallback)
    {
        if (!has(key))
        {
            if (fallback.empty())
                required(key);
            return fallback;
        }
        YAML::Node n = required(key);
        std::string v = toName(file_, n, what_ + ": '" + key + "'");
        for (const auto &a : allowed)
            if (a == v)
                return v;
        std::string list;
        for (const auto &a : allowed)
            list += (list.empty() ? "" : ", ") + a;
        fail(n, "unknown " + key + " '" + v + "' (known: " + list + ")");
    }

    Eigen::Vector3d MapReader::vec3(const std::string &key)
    {
        return toVec3(file_, required(key), what_ + ": '" + key + "'");
    }

    Eigen::Vector3d MapReader::vec3(const std::string &key, const Eigen::Vector3d &fallback)
    {
        return has(key) ? vec3(key) : fallback;
    }

    Eigen::Vector3d MapReader::unitVec3(const std::string &key)
    {
        YAML::Node n = required(key);
        Eigen::Vector3d v = toVec3(file_, n, what_ + ": '" + key + "'");
        if (v.norm() < 1e-9)
            fail(n, "'" + key + "' must be a non-zero vector");
        return v.normalized();
    }

    void MapReader::finish() const
    {
        for (const auto &key : order_)
            if (!used_.count(key))
            {
                for (const auto &kv : node_)
                    if (kv.first.Scalar() == key)
                        throw InputError(locationOf(file_, kv.first), what_ + ": unknown key '" + key + "'");
            }
    }

    double toNumber(const std::string &file, const YAML::Node &node, const std::string &what)
    {
        if (!node.IsScalar())
            throw InputError(locationOf(file, node), what + " must be a number, got " + quoted(node));
        const std::string &s = node.Scalar();
        if (isYamlInfinityOrNan(s) && node.Tag() != "!")
            throw InputError(locationOf(file, node), what + " must be finite, got '" + s + "'");
        std::size_t used = 0;
        double v = 0.0;
        if (!s.empty() && !std::isspace(static_cast<unsigned char>(s.front())))
        {
            char *end = nullptr;
            errno = 0;
            v = std::strtod(s.c_str(), &end);
            used = static_cast<std::size_t>(end - s.c_str());
            // "1e999": a number, but not a representable one (an underflow to 0 or a denormal is kept).
            if (used == s.size() && errno == ERANGE && std::isinf(v))
                throw InputError(locationOf(file, node), what + " must be finite, got '" + s + "'");
        }
        if (used == 0 || used != s.size() || node.Tag() == "!")
            throw InputError(locationOf(file, node), what + " must be a number, got '" + s + "'");
        if (!std::isfinite(v))
            throw InputError(locationOf(file, node), what + " must be finite, got '" + s + "'");
        return v;
    }

    std::string toName(const std::string &file, const YAML::Node &node, const std::string &what)
    {
        if (!node.IsScalar() || node.Scalar().empty())
            throw InputError(locationOf(file, node), what + " must be a name, got " + quoted(node));
        if (isYaml11Boolean(node))
            throw InputError(locationOf(file, node), what + ": '" + node.Scalar() +
                                                          "' is a boolean in YAML 1.1; quote it if it is a name");
        return node.Scalar();
    }

    namespace
    {
        std::vector<double> numbers(const std::string &file, const YAML::Node &node, const std::string &what,
                                    std::size_t n, const std::string &form)
        {
            if (!node.IsSequence() || node.size() != n)
                throw InputError(locationOf(file, node),
                                 what + " must be a list of " + std::to_string(n) + " numbers " + form + ", got " +
                                     quoted(node));
            std::vector<double> out;
            for (std::size_t i = 0; i < n; ++i)
                out.push_back(toNumber(file, node[i], what + "[" + std::to_string(i) + "]"));
            return out;
        }
    }  // namespace

    Eigen::Vector3d toVec3(const std::string &file, const YAML::Node &node, const std::string &what)
    {
        auto v = numbers(file, node, what, 3, "[x, y, z]");
        return {v[0], v[1], v[2]};
    }

    Eigen::Vector2d toVec2(const std::string &file, const YAML::Node &node, const std::string &what)
    {
        auto v = numbers(file, node, what, 2, "[x, y]");
        return {v[0], v[1]};
    }

    Eigen::Quaterniond toQuaternion(const std::string &file, const YAML::Node &node, const std::string &what)
    {
        auto v = numbers(file, node, what, 4, "[w, x, y, z]");
        Eigen::Quaterniond q(v[0], v[1], v[2], v[3]);
        const double norm = q.norm();
        if (std::abs(norm - 1.0) > 1e-6)
        {
            std::ostringstream msg;
            msg << what << " is not a unit quaternion (norm " << norm << "; write [w, x, y, z] with w^2+x^2+y^2+z^2 = 1)";
            throw InputError(locationOf(file, node), msg.str());
        }
        return q.normalized();
    }
}  // namespace ompl_semantic
