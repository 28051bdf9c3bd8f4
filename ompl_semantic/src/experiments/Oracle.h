#pragma once
// Internal to the campaign rooms (src/experiments): the oracle of an action, DIR/oracle/ACTION.json.

#include <cstdint>
#include <filesystem>

#include <ompl/base/SpaceInformation.h>

namespace ompl_semantic
{
    class Environment;
    class QueryConstructor;
    struct ActionSpec;
} // namespace ompl_semantic

namespace ompl_semantic::campaign
{
    /** \brief The oracle: validating the known-good path (straight approach to the aligned pose above the
        opening, then the straight insertion) at the planning resolution, the median of five; written to
        \a out/oracle/ACTION.json with the goal place and its clearance. */
    void measureOracle(const std::filesystem::path &out, const ActionSpec &action,
                       const ompl::base::SpaceInformationPtr &si, QueryConstructor &ppqc, const Environment &env,
                       std::uint32_t seed);
} // namespace ompl_semantic::campaign
