// One process at a time writes a campaign directory (experiments/DirectoryLock): a second holder is refused naming
// the first's process id, a lock is free again after its holder ends however it ends, and a lock left by a killed
// holder is taken over with a warning; `bench` on a directory in use exits 2 naming the process that uses it.
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <ompl/util/Console.h>

#include "ompl_semantic/environment/InputError.h"
#include "ompl_semantic/experiments/DirectoryLock.h"

namespace fs = std::filesystem;
using ompl_semantic::InputError;
using ompl_semantic::campaign::DirectoryLock;

namespace
{
    fs::path scratch(const std::string &name)
    {
        const fs::path dir = fs::path(::testing::TempDir()) / ("ompl_semantic_lock_" + std::to_string(::getpid())) / name;
        fs::remove_all(dir);
        return dir;
    }

    /** Keeps OMPL's warnings while it lives. */
    class Warnings : public ompl::msg::OutputHandler
    {
    public:
        Warnings() : previous_(ompl::msg::getOutputHandler()) { ompl::msg::useOutputHandler(this); }
        ~Warnings() override { ompl::msg::useOutputHandler(previous_); }
        void log(const std::string &text, ompl::msg::LogLevel level, const char *, int) override
        {
            if (level == ompl::msg::LOG_WARN)
                text_ += text + "\n";
        }
        const std::string &text() const { return text_; }

    private:
        ompl::msg::OutputHandler *previous_;
        std::string text_;
    };
}  // namespace

TEST(DirectoryLock, ASecondHolderIsRefusedNamingTheFirstsProcessId)
{
    const fs::path dir = scratch("busy");
    const DirectoryLock first(dir);
    try
    {
        const DirectoryLock second(dir);
        FAIL() << "a second lock on one directory must be refused";
    }
    catch (const InputError &e)
    {
        const std::string what = e.what();
        EXPECT_NE(what.find("in use by another process (process " + std::to_string(::getpid()) + ")"), std::string::npos)
            << what;
        EXPECT_NE(what.find(dir.string()), std::string::npos) << what;
    }
}

TEST(DirectoryLock, AReleasedLockIsTakenAgainWithoutAWarning)
{
    const fs::path dir = scratch("released");
    {
        const DirectoryLock first(dir);
    }
    Warnings w;
    EXPECT_NO_THROW(DirectoryLock again(dir));
    EXPECT_EQ(w.text(), "");
}

TEST(DirectoryLock, TheLockOfAKilledHolderIsTakenOverWithAWarning)
{
    const fs::path dir = scratch("killed");
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0)
    {
        new DirectoryLock(dir);  // never released: the process ends as a kill would end it
        ::_exit(0);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    Warnings w;
    EXPECT_NO_THROW(DirectoryLock taken(dir));
    EXPECT_NE(w.text().find("took over the lock of process " + std::to_string(child)), std::string::npos) << w.text();
}

TEST(DirectoryLock, BenchOnADirectoryInUseExitsTwoNamingTheProcess)
{
    const fs::path dir = scratch("bench");
    const fs::path file = scratch("files") / "campaign.yaml";
    fs::create_directories(file.parent_path());
    std::ofstream(file) << "scene: " << OMPL_SEMANTIC_SOURCE_DIR << "/scenes/shape_sorter/scene.yaml\n"
                        << "actions:\n  - {id: insert_o4, identity: insert, object: O4, reference: O1}\n"
                        << "campaign:\n  runs: 1\n  time: 1\n  planners:\n    - {strategy: GTO}\n";
    const DirectoryLock held(dir);
    FILE *p = ::popen((std::string(OMPL_SEMANTIC_CLI) + " bench " + file.string() + " --quiet --out " + dir.string() +
                       " 2>&1").c_str(), "r");
    ASSERT_NE(p, nullptr);
    std::string output;
    std::array<char, 4096> buf{};
    while (fgets(buf.data(), buf.size(), p))
        output += buf.data();
    const int status = WEXITSTATUS(::pclose(p));
    EXPECT_EQ(status, 2) << output;
    EXPECT_NE(output.find("in use by another process (process " + std::to_string(::getpid()) + ")"), std::string::npos)
        << output;
    EXPECT_FALSE(fs::exists(dir / "runs")) << "nothing is written into a directory in use";
}
