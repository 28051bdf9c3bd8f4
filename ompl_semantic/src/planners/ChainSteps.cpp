// MultiLevelPlanner's steps through chains of coaxial bores (issue 22), beside MultiLevelPlanner.cpp.
#include "ompl_semantic/planners/BoreChain.h"
#include "ompl_semantic/planners/MultiLevelPlanner.h"

#include "CandidateRun.h"

namespace ompl_semantic
{
    namespace ob = ompl::base;

    const InsertionRegion *MultiLevelPlanner::chainEntry(const CandidateRun &run, const Step &st, int &place) const
    {
        const Border &bd = env_->freeSpace().borders()[st.border];
        const int next = bd.placeA == st.place ? bd.placeB : bd.placeA;
        // The hole whose opening the key is aligned at: a through hole entered (borderKey set the entry) or the goal
        // hole of an insertion (an extract's key is where the object already is).
        const InsertionRegion *entered = nullptr;
        if (run.entry && run.entry->passage->placeIndex == next)
            entered = &run.entry->region;
        else if (next == run.target.placeIndex && bd.opening && run.q.action.identity != "extract")
            entered = &run.target.region;
        if (!entered || BoreChain(si_, env_->scene()).before(*entered, next).empty())
            return nullptr;
        place = next;
        return entered;
    }

    bool MultiLevelPlanner::chainStep(const ob::PlannerTerminationCondition &ptc, CandidateRun &run, const Step &st,
                                      const InsertionRegion &entered, int enteredPlace, const ob::State *key,
                                      std::string &words, std::string &tried)
    {
        if (ptc)
            return false;
        auto approach = [&](const ob::State *chainKey, std::string &how) {
            return keyStep(ptc, run.object, st.place, run.current.get(), chainKey, *run.path, how);
        };
        std::string how;
        if (BoreChain(si_, env_->scene())
                .reachThrough(entered, enteredPlace, key, approach, *run.path, run.current.get(), how))
        {
            words = how;
            addToProperty("bore chain steps INTEGER", 1);
            return true;
        }
        tried += "no straight motion to the key configuration at border " +
                 env_->freeSpace().borders()[st.border].name + "; " + how + "; ";
        return false;
    }
}  // namespace ompl_semantic
