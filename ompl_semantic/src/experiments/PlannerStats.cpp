#include "PlannerStats.h"

#include <algorithm>

#include "ompl_semantic/experiments/Statistics.h"

namespace ompl_semantic::campaign
{
    namespace
    {
        /** The runs' values of each figure, before their medians are taken. */
        struct Samples
        {
            std::vector<double> t, samples, checks, length, inner, corridor, waited;
        };

        /** Adds one run to \a s and \a v. */
        void addRun(const json &rec, double time, double memory, PlannerStats &s, Samples &v)
        {
            const auto run = rec.at("properties").get<ompl::tools::Benchmark::RunProperties>();
            const bool ok = number(run, "solved BOOLEAN") > 0 && number(run, "approximate solution BOOLEAN") <= 0;
            s.solved += ok ? 1 : 0;
            ++s.n;
            if (const double r = number(run, "revalidated BOOLEAN"); !std::isnan(r))
                (r > 0 ? s.revalidated : s.rejected) += 1;
            v.t.push_back(ok ? number(run, "time REAL") : time);
            if (!std::isnan(number(run, "query time REAL")))
                v.waited.push_back(number(run, "query time REAL") + v.t.back());
            // Why an unsolved run failed: it used its time, or it gave up (or was refused) before the limit.
            // The memory limit: OMPL's Benchmark stops the planner when the process has grown by `memory` MB
            // since the run began ("memory REAL" is the resident set at the end).
            const double grown = number(run, "memory REAL") - number(run, "memory at start REAL");
            if (!ok)
                (number(run, "time REAL") >= 0.99 * time ? s.outOfTime
                 : grown >= 0.95 * memory                ? s.outOfMemory
                                                         : s.stoppedEarly) += 1;
            if (!std::isnan(number(run, "inner planner steps INTEGER")))
            {
                v.inner.push_back(number(run, "inner planner steps INTEGER"));
                const double c = number(run, "corridor steps INTEGER");
                v.corridor.push_back(std::isnan(c) ? 0.0 : c);
            }
            // Overshoot: how far past the limit a run that reached it returned, solved or not.
            if (const double over = number(run, "time REAL") - time; over >= 0.0)
                s.overshoot = std::isnan(s.overshoot) ? over : std::max(s.overshoot, over);
            if (!std::isnan(number(run, "samples INTEGER")))
                v.samples.push_back(number(run, "samples INTEGER"));
            if (!std::isnan(number(run, "collision checks INTEGER")))
                v.checks.push_back(number(run, "collision checks INTEGER"));
            if (ok)
                v.length.push_back(number(run, "solution length REAL"));
            if (ok && s.path.empty() && rec.contains("path"))
                s.path = rec.at("path").get<std::string>();
        }
    } // namespace

    PlannerStats summarise(const PlannerRuns &pr, double time, double memory, double modelTime, double knowledgeTime)
    {
        PlannerStats s;
        s.name = pr.name;
        s.stock = pr.stock;
        Samples v;
        for (const auto &rec : pr.runs)
            addRun(rec, time, memory, s, v);
        s.median = median(v.t);
        if (!v.waited.empty())
            s.endToEnd = modelTime + knowledgeTime + median(v.waited);
        s.q1 = quantile(v.t, 0.25);
        s.q3 = quantile(v.t, 0.75);
        s.samples = median(v.samples);
        s.checks = median(v.checks);
        s.length = median(v.length);
        if (!v.inner.empty())
        {
            s.innerSteps = median(v.inner);
            s.corridorSteps = median(v.corridor);
            s.maxInnerSteps = maximum(v.inner);
            s.maxCorridorSteps = maximum(v.corridor);
        }
        return s;
    }
} // namespace ompl_semantic::campaign
