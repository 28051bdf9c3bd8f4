#include "CampaignDatabase.h"

#include <cstdlib>

#include <unistd.h>

namespace ompl_semantic::campaign
{
    namespace fs = std::filesystem;

    std::string shellQuoted(const std::string &s)
    {
        std::string q = "'";
        for (char c : s)
            q += c == '\'' ? std::string("'\\''") : std::string(1, c);
        return q + "'";
    }

    bool writeDatabase(const fs::path &dir, const std::vector<std::string> &logs)
    {
        const fs::path db = dir / "results.db", dbTmp = dir / ("results.db.tmp" + std::to_string(::getpid()));
        const fs::path statistics = dir / "statistics.txt";
        fs::remove(dbTmp);
        std::string cmd = "ompl_benchmark_statistics";
        for (const auto &l : logs)
            cmd += " " + shellQuoted(l);
        cmd += " -d " + shellQuoted(dbTmp.string()) + " > " + shellQuoted(statistics.string()) + " 2>&1";
        if (std::system(cmd.c_str()) != 0 || !fs::exists(dbTmp))
            return false;
        fs::rename(dbTmp, db);
        return true;
    }
} // namespace ompl_semantic::campaign
