#include "ActionReport.h"

#include <sstream>

#include "CampaignLog.h"
#include "ompl_semantic/query/ActionWords.h"
#include "ompl_semantic/experiments/Statistics.h"

namespace ompl_semantic::campaign
{
    namespace fs = std::filesystem;

    namespace
    {
        /** The recorded runs of each planner on the action \a id, in campaign order (planners without runs left
            out); counts them in \a parts. */
        std::vector<PlannerRuns> readActionRuns(const ReportContext &ctx, const std::string &id, ReportParts &parts)
        {
            const unsigned runs = ctx.fp.at("runs").get<unsigned>();
            std::vector<PlannerRuns> rows;
            for (const auto &p : ctx.fp.at("planners"))
            {
                PlannerRuns pr{p.at("name"), "", p.at("strategy").get<std::string>().empty(), {}};
                pr.runs = readPlannerRuns(ctx.dir, id, pr.name, runs);
                parts.present += pr.runs.size();
                if (pr.runs.size() < runs)
                    parts.missing.push_back(id + "/" + pr.name + " (" + std::to_string(runs - pr.runs.size()) + " of " +
                                            std::to_string(runs) + ")");
                if (!pr.runs.empty())
                {
                    pr.logged = pr.runs.front().at("logged_name");
                    rows.push_back(std::move(pr));
                }
            }
            return rows;
        }

        /** The rest of the action's heading (goal place, clearance) and the oracle's paragraph. Returns the
            oracle's time, NaN if the directory has none. */
        double writeOracle(std::ostream &body, const json &oracle, const std::string &id, json &clearance)
        {
            if (oracle.is_null())
            {
                body << "\n\n(no oracle measurement in this directory)\n\n";
                return std::nan("");
            }
            const double oracleTime = oracle.at("seconds").get<double>();
            const double pct = oracle.at("clearance_percent").is_number() ? oracle.at("clearance_percent").get<double>()
                                                                          : std::nan("");
            if (!std::isnan(pct))
                clearance[id] = pct;
            body << " (goal place " << oracle.at("goal_place").get<std::string>() << ", radial clearance "
                 << fixed(oracle.at("clearance").get<double>() * 1e3, 3) << " mm = " << fixed(pct, 2) << " %)\n\n"
                 << "Oracle (straight approach " << (oracle.at("approach_valid").get<bool>() ? "valid" : "in collision")
                 << ", straight insertion " << (oracle.at("insertion_valid").get<bool>() ? "valid" : "in collision")
                 << ") validated in " << fixed(oracleTime * 1e3, 2) << " ms (median of 5).\n\n";
            return oracleTime;
        }

        void writePhases(std::ostream &body, double modelTime, double knowledgeTime)
        {
            if (std::isnan(modelTime))
                return;
            body << "The environment model took " << fixed(modelTime, 3) << " s and the knowledge (rules) "
                 << fixed(knowledgeTime, 3) << " s, once per campaign; every run then builds its query. The times "
                 << "of the table are solve time only; *end to end* adds the model, the knowledge and the run's "
                 << "query: what one `plan` waits before the re-validation. The stock planners get the same "
                 << "query (its goal region), so theirs include it too; a stock OMPL program would not build the "
                 << "model, so compare their solve time with the strategies' end to end for the fair speed-up.\n\n";
        }

        /** reference median / \a s's median, marked ≥ when the reference's median is a lower bound. */
        std::string ratio(const PlannerStats *ref, const PlannerStats &s)
        {
            if (!ref)
                return "-";
            return (ref->censored() ? "≥" : "") + fixed(ref->median / s.median, 1);
        }

        /** "inner / corridor" of a strategy's steps with \a precision decimals; "-" for a stock planner. */
        std::string steps(double inner, double corridor, int precision)
        {
            return std::isnan(inner) ? std::string("-") : fixed(inner, precision) + " / " + fixed(corridor, precision);
        }

        void writePlannerTable(std::ostream &body, const std::vector<PlannerStats> &stats, double oracleTime)
        {
            const PlannerStats *g = nullptr, *bestStock = nullptr;
            for (const auto &s : stats)
            {
                if (s.name == "G")
                    g = &s;
                if (s.stock && (!bestStock || s.median < bestStock->median))
                    bestStock = &s;
            }
            if (bestStock)
                body << "Best stock planner: " << bestStock->name << " (median " << fixed(bestStock->median, 3)
                     << " s, " << bestStock->solved << "/" << bestStock->n << " solved"
                     << (bestStock->censored() ? "; a lower bound" : "") << ").\n\n";
            body << "| planner | solved | median time (s) | quartiles (s) | x oracle | speed-up over G | speed-up over "
                    "best stock | unsolved: out of time / out of memory / stopped early | median inner-planner / "
                    "corridor steps | max inner-planner / corridor steps | median samples | median collision checks "
                    "| median path length | max overshoot of the time limit (ms) | median end to end (s) |\n"
                 << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
            for (const auto &s : stats)
                body << "| " << s.name << " | " << s.solved << "/" << s.n << " | " << fixed(s.median, 3) << " | "
                     << fixed(s.q1, 3) << " - " << fixed(s.q3, 3) << " | " << fixed(s.median / oracleTime, 1) << " | "
                     << ratio(g, s) << " | " << ratio(bestStock, s) << " | " << s.outOfTime << " / " << s.outOfMemory
                     << " / " << s.stoppedEarly << " | " << steps(s.innerSteps, s.corridorSteps, 1) << " | "
                     << steps(s.maxInnerSteps, s.maxCorridorSteps, 0) << " | " << fixed(s.samples, 0) << " | "
                     << fixed(s.checks, 0) << " | " << fixed(s.length, 3) << " | " << fixed(s.overshoot * 1e3, 1)
                     << " | " << fixed(s.endToEnd, 3) << " |\n";
        }

        void writeRevalidation(std::ostream &body, const std::vector<PlannerStats> &stats)
        {
            int checked = 0, rejected = 0;
            for (const auto &s : stats)
            {
                checked += s.revalidated + s.rejected;
                rejected += s.rejected;
            }
            body << "\nRe-validation: " << checked << " solved paths re-checked by the discrete validator at 10x "
                 << "resolution (independent of the swept validator that planned them); " << rejected
                 << " failed and are counted as not solved";
            for (const auto &s : stats)
                if (s.rejected > 0)
                    body << " (" << s.name << ": " << s.rejected << ")";
            body << ".\n";
        }
    } // namespace

    void reportAction(const ReportContext &ctx, const json &action, ReportParts &parts)
    {
        const std::string id = action.at("id");
        json oracle;
        if (fs::exists(ctx.dir / "oracle" / (id + ".json")))
            oracle = readJson(ctx.dir / "oracle" / (id + ".json"));
        const std::vector<PlannerRuns> rows = readActionRuns(ctx, id, parts);
        std::ostringstream body;
        body << "\n## " << id << ": "
             << describeAction(action.at("identity").get<std::string>(), action.at("object").get<std::string>(),
                               action.at("reference").get<std::string>());
        if (rows.empty())
        {
            parts.body += body.str() + "\n\nNo finished runs.\n";
            return;
        }
        const double oracleTime = writeOracle(body, oracle, id, parts.clearance);

        const fs::path logFile = ctx.dir / (id + ".log");
        writeActionLog(logFile, id, ctx.fp, rows, *ctx.logSetup);
        parts.logs.push_back(logFile.string());
        const double time = ctx.fp.at("time").get<double>(), memory = ctx.fp.at("memory").get<double>();
        std::vector<PlannerStats> stats;
        for (const auto &pr : rows)
            stats.push_back(summarise(pr, time, memory, ctx.modelTime, ctx.knowledgeTime));

        writePhases(body, ctx.modelTime, ctx.knowledgeTime);
        writePlannerTable(body, stats, oracleTime);
        writeRevalidation(body, stats);
        // For the first solved run of each planner: its path and the scene with the object drawn along it.
        for (const auto &s : stats)
            if (!s.path.empty())
                if (auto problem =
                        ctx.trajectories->write(id + "_" + s.name, action.at("object").get<std::string>(), s.path))
                    body << "\n(no trajectory for " << s.name << ": " << *problem << ")\n";
        parts.body += body.str();
    }
} // namespace ompl_semantic::campaign
