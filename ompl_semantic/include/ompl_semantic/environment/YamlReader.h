#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <yaml-cpp/yaml.h>

#include "ompl_semantic/environment/InputError.h"

namespace ompl_semantic
{
    /** \brief Parses a YAML file and turns yaml-cpp's exceptions into InputError with a 1-based location.
        \throws InputError if the file cannot be read or is not valid YAML. */
    YAML::Node loadYamlFile(const std::string &path);

    /** \brief The 1-based location of a node (yaml-cpp's marks start at 0). */
    FileLocation locationOf(const std::string &file, const YAML::Node &node);

    /** \brief Strict reader of one YAML mapping: every key must be consumed or finish() reports it as
        unknown; duplicate keys are rejected; values are converted with errors that name the key and quote
        the bad value. A missing key has no mark, so its error points at the enclosing mapping. */
    class MapReader
    {
    public:
        /** \param what names the mapping in messages, e.g. "body 'o3'". \throws InputError if node is not a map. */
        MapReader(const std::string &file, const YAML::Node &node, std::string what);

        bool has(const std::string &key) const;
        /** \throws InputError naming the key when it is missing. */
        YAML::Node required(const std::string &key);
        /** \brief The node, or an undefined node when absent. */
        YAML::Node optional(const std::string &key);

        double number(const std::string &key);
        double number(const std::string &key, double fallback);
        double positive(const std::string &key);
        double positive(const std::string &key, double fallback);
        int integer(const std::string &key, int fallback, int minimum, int maximum);
        bool boolean(const std::string &key, bool fallback);
        std::string name(const std::string &key);
        std::string name(const std::string &key, const std::string &fallback);
        std::string oneOf(const std::string &key, const std::vector<std::string> &allowed, const std::string &fallback);
        Eigen::Vector3d vec3(const std::string &key);
        Eigen::Vector3d vec3(const std::string &key, const Eigen::Vector3d &fallback);
        Eigen::Vector3d unitVec3(const std::string &key);

        /** \throws InputError on the first key that was never read. */
        void finish() const;

        const std::string &file() const { return file_; }
        const YAML::Node &node() const { return node_; }
        const std::string &what() const { return what_; }
        FileLocation location() const { return locationOf(file_, node_); }
        [[noreturn]] void fail(const YAML::Node &at, const std::string &message) const;

    private:
        std::string file_;
        YAML::Node node_;
        std::string what_;
        std::map<std::string, YAML::Node> entries_;
        std::vector<std::string> order_;
        mutable std::set<std::string> used_;
    };

    /** \name Conversions of single nodes; \a what names the value in the message. */
    ///@{
    double toNumber(const std::string &file, const YAML::Node &node, const std::string &what);
    std::string toName(const std::string &file, const YAML::Node &node, const std::string &what);
    Eigen::Vector3d toVec3(const std::string &file, const YAML::Node &node, const std::string &what);
    Eigen::Vector2d toVec2(const std::string &file, const YAML::Node &node, const std::string &what);
    /** \brief A quaternion written [w, x, y, z]; must have unit length within 1e-6. */
    Eigen::Quaterniond toQuaternion(const std::string &file, const YAML::Node &node, const std::string &what);
    ///@}
}  // namespace ompl_semantic
