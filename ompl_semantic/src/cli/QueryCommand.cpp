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
        datalog::KnowledgeBase kb;
        std::vector<std::unique_ptr<Environment>> envs;
        std::vector<Experiment> experiments;
        std::vector<std::string> knowledgeFiles;
        std::vector<std::size_t> experimentEnv;  // the environment of each experiment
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
                experiments.push_back(loadExperiment(f));
                envs.push_back(Environment::load(experiments.back().scenePath));
                experimentEnv.push_back(envs.size() - 1);
                for (const auto &k : experiments.back().knowledge)
                    knowledgeFiles.push_back(k);
            }
            else if (root.IsMap() && (root["bodies"] || root["workspace"]))
                envs.push_back(Environment::load(f));
            else
                knowledgeFiles.push_back(f);
        }
        if (!noShipped)
            checkUserRuleIds(knowledgeFiles);
        if (!noShipped)
            kb.loadFile((std::filesystem::path(datalog::shippedKnowledgeDir()) / "all.yaml").string());
        for (const auto &k : knowledgeFiles)
            kb.loadFile(k);
        for (const auto &e : envs)
            emitSceneFacts(*e, kb);
        for (std::size_t i = 0; i < experiments.size(); ++i)
            for (const auto &a : experiments[i].actions)
            {
                emitActionFacts(a, kb);
                emitTopologicalCosts(*envs[experimentEnv[i]], a, kb);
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
        if (errors)
            return 2;
        nlohmann::json j;
        j["derived_facts"] = kb.derivedFactCount();
        j["answers"] = nlohmann::json::object();
        auto askAll = asks;
        if (askAll.empty() && whys.empty())
            for (const auto &q : kb.queries())
                askAll.push_back(q.text);
        try
        {
            for (const auto &a : askAll)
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
                j["answers"][a] = list;
            }
            // The order in which the query constructor tries the goal places of each action (goal_rank).
            if (asks.empty() && whys.empty() && !noShipped)
            {
                j["goal_ranking"] = nlohmann::json::object();
                for (const auto &e : experiments)
                    for (const auto &a : e.actions)
                    {
                        std::map<std::string, double> best;  // a place ranked twice counts with its smallest cost
                        for (const auto &r : kb.query("goal_rank(" + a.id + ", ?p, ?c)"))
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
                            line += (line.empty() ? "" : ", ") + std::to_string(k + 1) + ". " + ranked[k].second +
                                    " (" + buf + ")";
                        }
                        j["goal_ranking"][a.id] = list;
                        if (!asJson && ranked.size() > 1)
                            std::cout << "goal ranking of " << a.id << ": " << line << "\n";
                    }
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
        catch (const datalog::DatalogError &e)
        {
            std::cerr << e.what() << "\n";
            return 2;
        }
        if (asJson)
            std::cout << j.dump(2) << "\n";
        return 0;
    }
}  // namespace ompl_semantic::cli
