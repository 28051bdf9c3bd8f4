#include "Oracle.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <ompl/base/ScopedState.h>

#include "ompl_semantic/experiments/AtomicFile.h"
#include "RunRecord.h"
#include "ompl_semantic/experiments/Statistics.h"
#include "ompl_semantic/environment/CollisionWorld.h"
#include "ompl_semantic/environment/Environment.h"
#include "ompl_semantic/query/QueryConstructor.h"

namespace ompl_semantic::campaign
{
    namespace ob = ompl::base;

    void measureOracle(const std::filesystem::path &out, const ActionSpec &action, const ob::SpaceInformationPtr &si,
                       QueryConstructor &ppqc, const Environment &env, std::uint32_t seed)
    {
        PathPlanningQueryPtr query = ppqc.construct(action, si, seed);
        const InsertionRegion &r = query->region;
        const auto targets = r.orientation.targetRotations();
        ob::ScopedState<> above(si), inside(si);
        poseToState(r.pose(-std::max(2.0 * query->clearance, 1e-3), targets.front()), above.get());
        poseToState(r.pose(r.maxDepth, targets.front()), inside.get());
        std::vector<double> times;
        bool approachValid = false, insertionValid = false;
        for (int k = 0; k < 5; ++k)
        {
            const auto to = std::chrono::steady_clock::now();
            approachValid = si->checkMotion(query->getStartState(0), above.get());
            insertionValid = si->isValid(above.get()) && si->checkMotion(above.get(), inside.get());
            times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - to).count());
        }
        const Clearance *c = env.clearance(action.object, query->goalPlace);
        json o = {{"action", action.id},
                  {"seconds", median(times)},
                  {"approach_valid", approachValid},
                  {"insertion_valid", insertionValid},
                  {"goal_place", query->goalPlace},
                  {"clearance", query->clearance},
                  {"clearance_percent", c ? 100.0 * c->relative() : std::nan("")}};
        std::filesystem::create_directories(out / "oracle");
        writeAtomically(out / "oracle" / (action.id + ".json"), o.dump(2) + "\n");
    }
} // namespace ompl_semantic::campaign
