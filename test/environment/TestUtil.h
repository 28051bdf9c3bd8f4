#pragma once
// Helpers shared by the environment tests: per-test scratch directories and file writing.
#include <filesystem>
#include <map>
#include <memory>
#include <fstream>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "ompl_semantic/environment/Environment.h"

namespace ompl_semantic_test
{
    /** The environment of a scene, loaded once per process: building the octree is the expensive part. */
    inline const ompl_semantic::Environment &cachedEnvironment(const std::string &path)
    {
        static std::map<std::string, std::unique_ptr<ompl_semantic::Environment>> cache;
        auto &e = cache[path];
        if (!e)
            e = ompl_semantic::Environment::load(path);
        return *e;
    }

    /** A fresh directory under ::testing::TempDir(), removed when the object goes out of scope. */
    class ScratchDir
    {
    public:
        ScratchDir()
        {
            const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
            std::string name = std::string("ompl_semantic_env_") + (info ? info->test_suite_name() : "x") + "_" +
                               (info ? info->name() : "y") + "_" + std::to_string(std::random_device{}());
            for (auto &c : name)
                if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_')
                    c = '_';
            path_ = std::filesystem::path(::testing::TempDir()) / name;
            std::filesystem::create_directories(path_);
        }
        ~ScratchDir()
        {
            std::error_code ec;
            std::filesystem::remove_all(path_, ec);
        }
        std::string file(const std::string &name) const { return (path_ / name).string(); }
        std::string write(const std::string &name, const std::string &text) const
        {
            const std::string p = file(name);
            std::ofstream(p, std::ios::binary) << text;
            return p;
        }
        const std::filesystem::path &path() const { return path_; }

    private:
        std::filesystem::path path_;
    };

    inline std::string sourceDir() { return OMPL_SEMANTIC_SOURCE_DIR; }
    inline std::string sharedDir() { return OMPL_SEMANTIC_SHARED_DIR; }
    inline std::string penScene() { return sourceDir() + "/scenes/pen_penbox/scene.yaml"; }
    inline std::string sorterScene() { return sourceDir() + "/scenes/shape_sorter/scene.yaml"; }
}  // namespace ompl_semantic_test
