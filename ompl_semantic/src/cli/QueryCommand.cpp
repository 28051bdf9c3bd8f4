// ompl-semantic query FILE... --ask 'ATOM' | --why 'FACT' [--json]: evaluates the shipped knowledge with
// the facts of a scene or experiment file (or plain knowledge files) and answers a query or explains a fact.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <iostream>

#include <nlohmann/json.hpp>

#include "Commands.h"
#include "ompl_semantic/environment/YamlReader.h"
#include "ompl_semantic/query/GoalRegions.h"
#include "ompl_semantic/query/OntoGoals.h"
#include "ompl_semantic/query/QueryConstructor.h"

namespace ompl_semantic::cli
{
    namespace
    {
        std::vector<std::string> files;
        std::vector<std::string> asks;
        std::vector<std::string> whys;
        bool asJson = false;
        bool noShipped = false;

        /** The files of the command line, sorted by kind: experiments (each with its scene's environment), scenes,
            knowledge files (an experiment's own come after it). */
        struct QueryInputs
        {
            std::vector<std::unique_ptr<Environment>> envs;
            std::vector<Experiment> experiments;
            std::vector<std::string> knowledgeFiles;
            std::vector<std::size_t> experimentEnv;  // the environment of each experiment
        };

        nlohmann::json proofJson(const datalog::ProofNode &n)
        {
            nlohmann::json j = {{"fact", n.fact}, {"rule", n.ruleId}, {"location", n.location.str()}};
            if (!n.conditions.empty())
                j["conditions"] = n.conditions;
            j["children"] = nlohmann::json::array();
            for (const auto &c : n.children)
                j["children"].push_back(proofJson(c));
            if (n.truncated)
                j["truncated"] = true;
            return j;
        }

        /** Each file is an experiment (it has `actions` or `scene`), a scene (`bodies` or `workspace`), or else
            knowledge. */
        QueryInputs readInputs()
        {
            QueryInputs in;
            for (const auto &f : files)
            {
                YAML::Node root;
                try
                {
                    root = loadYamlFile(f);
                }
                catch (const InputError &e)
                {
                    // A knowledge file with a YAML syntax error is reported by the knowledge loader, with the others.
                    if (e.problem().rfind("YAML syntax error", 0) != 0)
                        throw;
                }
                if (root.IsMap() && (root["actions"] || root["scene"]))
                {
                    in.experiments.push_back(loadExperiment(f));
                    in.envs.push_back(Environment::load(in.experiments.back().scenePath));
                    in.experimentEnv.push_back(in.envs.size() - 1);
                    for (const auto &k : in.experiments.back().knowledge)
                        in.knowledgeFiles.push_back(k);
                }
                else if (root.IsMap() && (root["bodies"] || root["workspace"]))
                    in.envs.push_back(Environment::load(f));
                else
                    in.knowledgeFiles.push_back(f);
            }
            return in;
        }

        /** The shipped ontology (unless --no-shipped), the knowledge files, the facts of every scene and action;
            evaluated. False (with the diagnostics on stderr) if the knowledge has errors. */
        bool evaluateKnowledge(const QueryInputs &in, datalog::KnowledgeBase &kb)
        {
            if (!noShipped)
                checkUserRuleIds(in.knowledgeFiles);
            if (!noShipped)
                kb.loadFile((std::filesystem::path(datalog::shippedKnowledgeDir()) / "all.yaml").string());
            for (const auto &k : in.knowledgeFiles)
                kb.loadFile(k);
            // The facts `plan` gives the rules, so that extract, put, move and mount are answered as they are planned
            // (each action on the scene as the file gives it: a task's later actions see no earlier move).
            for (const auto &e : in.envs)
            {
                emitSceneFacts(*e, kb);
                emitPlaceFacts(*e, kb);  // hole openings, box places, shaft places
            }
            for (std::size_t i = 0; i < in.experiments.size(); ++i)
                for (const auto &a : in.experiments[i].actions)
                {
                    emitActionFacts(a, kb);
                    emitTopologicalCosts(*in.envs[in.experimentEnv[i]], a, kb);
                    emitTaskActionFacts(*in.envs[in.experimentEnv[i]], a, kb);  // put, move, mount
                }
            try
            {
                kb.evaluate();
            }
            catch (const datalog::DatalogError &)
            {
                // The derived-fact limit: the diagnostic is also in kb.diagnostics(), printed below.
            }
            bool errors = !kb.evaluated();
            for (const auto &d : kb.diagnostics())
            {
                std::cerr << d.str() << "\n";
                errors = errors || d.severity == datalog::Diagnostic::Severity::Error;
            }
            return !errors;
        }

        /** The answers of \a queries, one line each as `?x = value, ?y = value` (or `true`) unless --json. */
        nlohmann::json answerQueries(const datalog::KnowledgeBase &kb, const std::vector<std::string> &queries)
        {
            nlohmann::json answers = nlohmann::json::object();
            for (const auto &a : queries)
            {
                nlohmann::json list = nlohmann::json::array();
                for (const auto &answer : kb.query(a))
                {
                    std::string line;
                    nlohmann::json ja = nlohmann::json::object();
                    for (const auto &[var, value] : answer)
                    {
                        line += (line.empty() ? "" : ", ") + ("?" + var) + " = " + value.str();
                        ja[var] = value.str();
                    }
                    if (!asJson)
                        std::cout << (line.empty() ? "true" : line) << "\n";
                    list.push_back(ja);
                }
                answers[a] = list;
            }
            return answers;
        }

        /** The order in which the query constructor tries the goal places of \a action (goal_rank, smallest cost
            first; a place ranked twice counts with its smallest cost); printed as `goal ranking of ACTION: 1. P5
            (0.2138), 2. ...` when there are several, unless --json. */
        nlohmann::json rankGoals(const datalog::KnowledgeBase &kb, const ActionSpec &action)
        {
            std::map<std::string, double> best;
            for (const auto &r : kb.query("goal_rank(" + action.id + ", ?p, ?c)"))
            {
                auto it = best.emplace(r[0].second.str(), r[1].second.number()).first;
                it->second = std::min(it->second, r[1].second.number());
            }
            std::vector<std::pair<double, std::string>> ranked;
            for (const auto &[place, cost] : best)
                ranked.push_back({cost, place});
            std::sort(ranked.begin(), ranked.end());
            nlohmann::json list = nlohmann::json::array();
            std::string line;
            for (std::size_t k = 0; k < ranked.size(); ++k)
            {
                list.push_back({{"place", ranked[k].second}, {"cost", ranked[k].first}});
                char buf[64];
                std::snprintf(buf, sizeof buf, "%.4g", ranked[k].first);
                line += (line.empty() ? "" : ", ") + std::to_string(k + 1) + ". " + ranked[k].second + " (" + buf + ")";
            }
            if (!asJson && ranked.size() > 1)
                std::cout << "goal ranking of " << action.id << ": " << line << "\n";
            return list;
        }

        /** The answers (the files' declared queries when neither --ask nor --why is given, then the goal ranking of
            every action), and the proof of each --why. \throws datalog::DatalogError on a bad query or fact. */
        void answer(const datalog::KnowledgeBase &kb, const QueryInputs &in, nlohmann::json &j)
        {
            auto askAll = asks;
            if (askAll.empty() && whys.empty())
                for (const auto &q : kb.queries())
                    askAll.push_back(q.text);
            j["answers"] = answerQueries(kb, askAll);
            if (asks.empty() && whys.empty() && !noShipped)
            {
                j["goal_ranking"] = nlohmann::json::object();
                for (const auto &e : in.experiments)
                    for (const auto &a : e.actions)
                        j["goal_ranking"][a.id] = rankGoals(kb, a);
            }
            j["proofs"] = nlohmann::json::object();
            for (const auto &w : whys)
            {
                if (asJson)
                    j["proofs"][w] = proofJson(kb.proof(w));
                else
                    std::cout << kb.why(w);
            }
        }
    }  // namespace

    void addQueryCommand(CLI::App &app)
    {
        CLI::App *cmd = app.add_subcommand("query", "Evaluate the knowledge of scene, experiment or knowledge files; answer queries, explain facts");
        cmd->add_option("files", files, "scene, experiment or knowledge files (YAML)")->required();
        cmd->add_option("--ask", asks, "a query atom or conjunction, e.g. 'goal_place(?a, ?p)'");
        cmd->add_option("--why", whys, "a ground fact to explain, e.g. 'goal_place(insert_pen, P2)'");
        cmd->add_flag("--json", asJson, "print one JSON object");
        cmd->add_flag("--no-shipped", noShipped, "do not load the shipped ontology (plain knowledge files only)");
    }

    int runQuery()
    {
        const QueryInputs in = readInputs();
        datalog::KnowledgeBase kb;
        // Rules that report errors (a denial: "O2 is in no hole of O1") still answer --ask and --why when the
        // evaluation ran, so that what led to the denial can be looked at; the exit status stays 2.
        const bool clean = evaluateKnowledge(in, kb);
        if (!clean && (!kb.evaluated() || (asks.empty() && whys.empty())))
            return 2;
        nlohmann::json j;
        j["derived_facts"] = kb.derivedFactCount();
        j["answers"] = nlohmann::json::object();
        try
        {
            answer(kb, in, j);
        }
        catch (const datalog::DatalogError &e)
        {
            std::cerr << e.what() << "\n";
            return 2;
        }
        if (asJson)
            std::cout << j.dump(2) << "\n";
        return clean ? 0 : 2;
    }
}  // namespace ompl_semantic::cli
