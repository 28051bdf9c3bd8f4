#include "ompl_semantic/tasks/TaskReport.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "ompl_semantic/experiments/AtomicFile.h"

namespace ompl_semantic::tasks
{
    namespace
    {
        nlohmann::json actionJson(const TaskStep &step)
        {
            const ActionOutcome &o = step.outcome;
            nlohmann::json j;
            j["action"] = o.action;
            j["identity"] = o.identity;
            j["object"] = o.object;
            j["seed"] = o.seed;
            j["solved"] = o.solved;
            j["status"] = o.status;
            if (!o.failure.empty())
                j["failure"] = o.failure;
            if (!o.proof.empty())
                j["explanation"] = o.proof;
            j["goal_place"] = o.goalPlace;
            j["borders"] = o.borders;
            j["steps"] = o.steps;
            j["times"] = {{"knowledge", o.knowledgeTime}, {"query", o.queryTime}, {"solve", o.solveTime},
                          {"revalidation", o.revalidationTime}};
            j["path_length"] = o.pathLength;
            j["path_states"] = o.path.size();
            if (!std::isnan(o.minClearance))
                j["min_clearance"] = o.minClearance;
            if (o.solved)
                j["scene_update"] = {{"cells_kept", step.update.cellsKept},
                                     {"cells_classified", step.update.cellsClassified},
                                     {"clearances_measured", step.update.clearancesMeasured},
                                     {"full_rebuild", step.update.fullRebuild},
                                     {"seconds", step.update.seconds}};
            return j;
        }

        using campaign::writeAtomically;

        std::string poseLine(const Eigen::Isometry3d &p)
        {
            const Eigen::Quaterniond q(p.linear());
            char line[256];
            std::snprintf(line, sizeof line, "%.9g %.9g %.9g %.9g %.9g %.9g %.9g\n", p.translation().x(),
                          p.translation().y(), p.translation().z(), q.x(), q.y(), q.z(), q.w());
            return line;
        }

        /** The scene as the task leaves it, every object drawn at its poses along its moves (every third of them
            interpolated at 20 per motion). */
        void writeTrajectory(const TaskOutcome &outcome, const std::string &file)
        {
            TriangleMesh all;
            for (const auto &b : outcome.finalEnvironment->scene().bodies)
                all.append(b.mesh.transformed(b.pose));
            for (const auto &s : outcome.steps)
            {
                const RigidBody *body = outcome.initialEnvironment->scene().body(s.outcome.object);
                const auto &path = s.outcome.path;
                for (std::size_t i = 0; i + 1 < path.size(); ++i)
                    for (int k = 0; k < 20; k += 3)
                    {
                        const double t = k / 20.0;
                        Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
                        p.translation() = (1 - t) * path[i].translation() + t * path[i + 1].translation();
                        p.linear() = Eigen::Quaterniond(path[i].linear())
                                         .slerp(t, Eigen::Quaterniond(path[i + 1].linear()))
                                         .toRotationMatrix();
                        all.append(body->mesh.transformed(p));
                    }
            }
            saveMeshFile(all, file, "obj");
        }
    }  // namespace

    nlohmann::json taskJson(const TaskSpec &spec, const TaskOutcome &o)
    {
        nlohmann::json j;
        j["task"] = spec.experiment.file;
        j["scene"] = spec.experiment.scenePath;
        j["strategy"] = spec.experiment.strategy;
        j["planner"] = spec.experiment.planner;
        j["seed"] = spec.experiment.seed;
        j["solved"] = o.solved;
        j["order"] = o.order;
        j["reordered"] = o.reordered;
        if (!o.firstFailure.empty())
            j["first_failure"] = {{"action", o.firstFailure}, {"why", o.firstFailureWhy}};
        if (!o.reorderWhy.empty())
            j["reorder_why"] = o.reorderWhy;
        j["actions"] = nlohmann::json::array();
        for (const auto &s : o.steps)
            j["actions"].push_back(actionJson(s));
        double updates = 0.0;
        for (const auto &s : o.steps)
            updates += s.outcome.solved ? s.update.seconds : 0.0;
        j["times"] = {{"model", o.modelSeconds},
                      {"planning", o.planningSeconds},
                      {"scene_updates", updates},
                      {"full_rebuild_once", o.fullRebuildSeconds}};
        j["actions_planned"] = o.actionsPlanned;
        return j;
    }

    void printTaskReport(std::ostream &out, const TaskSpec &spec, const TaskOutcome &o)
    {
        std::string order;
        for (const auto &id : o.order)
            order += (order.empty() ? "" : ", ") + id;
        out << "task " << spec.experiment.file << ": " << (o.solved ? "solved" : "NOT solved") << ", "
            << o.steps.size() << " action(s) in the order " << (order.empty() ? "-" : order) << "\n";
        for (const auto &s : o.steps)
        {
            const ActionOutcome &a = s.outcome;
            char line[512];
            std::snprintf(line, sizeof line, "  %-16s %-7s %-10s %-22s solve %.3f s, path %.4f m, clearance %s", a.action.c_str(),
                          a.identity.c_str(), a.object.c_str(), a.status.c_str(), a.solveTime, a.pathLength,
                          std::isnan(a.minClearance) ? "-" : (std::to_string(a.minClearance * 1e3) + " mm").c_str());
            out << line << (a.goalPlace.empty() ? "" : ", goal place " + a.goalPlace) << "\n";
            for (const auto &st : a.steps)
                out << "      " << st << "\n";
            if (!a.failure.empty())
                out << "      failure: " << a.failure << "\n";
            if (a.solved)
                out << "      scene update " << s.update.seconds << " s (" << s.update.cellsClassified
                    << " cells classified, " << s.update.cellsKept << " kept)\n";
        }
        if (!o.firstFailure.empty())
            out << "first failure in the file's order: " << o.firstFailure << ": " << o.firstFailureWhy << "\n";
        if (!o.reorderWhy.empty())
            out << "re-ordered: " << o.reorderWhy << "\n";
        out << "planning " << o.planningSeconds << " s over " << o.actionsPlanned << " planned action(s); model "
            << o.modelSeconds << " s; one full rebuild " << o.fullRebuildSeconds << " s\n";
    }

    std::vector<std::string> writeTaskFiles(const std::string &dir, const TaskSpec &spec, const TaskOutcome &o)
    {
        namespace fs = std::filesystem;
        fs::create_directories(dir);
        std::vector<std::string> written;
        std::string combined;
        for (const auto &s : o.steps)
        {
            if (!s.outcome.solved)
                continue;
            std::string text;
            for (const auto &p : s.outcome.path)
                text += poseLine(p);
            const fs::path file = fs::path(dir) / (s.outcome.action + ".path");
            writeAtomically(file, text);
            written.push_back(file.string());
            combined += "# " + s.outcome.action + " " + s.outcome.object + " " + std::to_string(s.outcome.path.size()) + "\n" + text;
        }
        writeAtomically(fs::path(dir) / "task.path", combined);
        written.push_back((fs::path(dir) / "task.path").string());
        writeAtomically(fs::path(dir) / "report.json", taskJson(spec, o).dump(2) + "\n");
        written.push_back((fs::path(dir) / "report.json").string());
        if (o.finalEnvironment)
        {
            writeTrajectory(o, (fs::path(dir) / "task_trajectory.obj").string());
            written.push_back((fs::path(dir) / "task_trajectory.obj").string());
        }
        return written;
    }
}  // namespace ompl_semantic::tasks
