#include "ompl_semantic/query/QueryConstructor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <optional>
#include <set>

#include <ompl/base/spaces/SE3StateSpace.h>

#include "ompl_semantic/environment/Occupancy.h"
#include "ompl_semantic/environment/YamlReader.h"
#include "ompl_semantic/ontology_rules/Value.h"
#include "ompl_semantic/query/GoalRegions.h"
#include "ompl_semantic/query/InsertDepth.h"
#include "ompl_semantic/query/PegFacts.h"
#include "ompl_semantic/validators/SweptMotionValidator.h"

namespace ompl_semantic
{
    namespace dl = datalog;

    namespace
    {
        dl::Value sym(const std::string &s)
        {
            return dl::Value::symbol(s);
        }
        dl::Value v3(const Eigen::Vector3d &v)
        {
            return dl::Value::vec3(v.x(), v.y(), v.z());
        }
        Eigen::Vector3d toEigen(const dl::Value &v)
        {
            const auto &a = v.vec();
            return {a[0], a[1], a[2]};
        }
        /** The ids of the rules of a knowledge file and of the files it imports, with where each is written. */
        void collectRuleIds(const std::filesystem::path &file, std::set<std::string> &seen,
                            std::vector<std::pair<std::string, FileLocation>> &ids)
        {
            if (!seen.insert(file.lexically_normal().string()).second)
                return;
            YAML::Node root;
            try
            {
                root = YAML::LoadFile(file.string());
            }
            catch (const std::exception &)
            {
                return;  // the knowledge loader reports it, located
            }
            if (!root.IsMap())
                return;
            if (root["rules"] && root["rules"].IsSequence())
                for (const auto &r : root["rules"])
                    if (r.IsMap() && r["id"] && r["id"].IsScalar())
                        ids.push_back({r["id"].as<std::string>(), locationOf(file.string(), r["id"])});
            if (root["imports"] && root["imports"].IsSequence())
                for (const auto &i : root["imports"])
                    if (i.IsScalar())
                        collectRuleIds(file.parent_path() / i.as<std::string>(), seen, ids);
        }
    }  // namespace

    void checkUserRuleIds(const std::vector<std::string> &files)
    {
        std::set<std::string> seen;
        std::vector<std::pair<std::string, FileLocation>> shipped;
        collectRuleIds(std::filesystem::path(dl::shippedKnowledgeDir()) / "all.yaml", seen, shipped);
        std::set<std::string> shippedIds;
        for (const auto &id : shipped)
            shippedIds.insert(id.first);
        for (const auto &f : files)
        {
            std::vector<std::pair<std::string, FileLocation>> own;
            std::set<std::string> ownSeen = seen;  // a user file importing the shipped ones is not a clash
            collectRuleIds(f, ownSeen, own);
            for (const auto &[id, where] : own)
                if (shippedIds.count(id))
                    throw InputError(where, "rule '" + id + "' has the id of a shipped rule: a knowledge file adds rules "
                                            "and cannot replace one (both would apply); give it another id. To replace "
                                            "the preference among several goal places, derive goal_preference(?a, ?p, "
                                            "?cost) (README: Several goal places)");
        }
    }

    void emitSceneFacts(const Environment &env, dl::KnowledgeBase &kb)
    {
        const Scene &scene = env.scene();
        const std::string src = "scene " + scene.file;
        for (const auto &b : scene.bodies)
        {
            const std::string s = src + ": body " + b.name;
            kb.addFact("instance_of", {sym(b.name), sym("RigidBody")}, s);
            kb.addFact("instance_of", {sym(b.name), sym(b.className)}, s);
            kb.addFact("has_shape", {sym(b.name), sym(b.shape)}, s);
            kb.addFact("has_mobility", {sym(b.name), sym(b.movable ? "movable" : "fixed")}, s);
            if (!b.colour.empty())
                kb.addFact("has_colour", {sym(b.name), sym(b.colour)}, s);
            if (!b.function.empty())
                kb.addFact("has_function", {sym(b.name), sym(b.function)}, s);
            const Eigen::Matrix3d R = b.pose.linear();
            const auto &e = b.elements;
            if (e.origin)
                kb.addFact("has_origin", {sym(b.name), v3(b.pose * *e.origin)}, s);
            if (e.centralAxis)
                kb.addFact("has_central_axis", {sym(b.name), v3(R * *e.centralAxis)}, s);
            if (e.pointingDirection)
                kb.addFact("has_pointing_direction", {sym(b.name), v3(R * *e.pointingDirection)}, s);
            if (e.openingDirection)
                kb.addFact("has_opening_direction", {sym(b.name), v3(R * *e.openingDirection)}, s);
            if (e.symmetricVector)
                kb.addFact("has_symmetric_vector", {sym(b.name), v3(R * *e.symmetricVector)}, s);
            if (b.section)
                kb.addFact("section_width", {sym(b.name), dl::Value::number(b.section->minWidth())}, s);
        }
        for (const auto &p : scene.places)
        {
            const std::string s = src + ": place " + p.name;
            kb.addFact("instance_of", {sym(p.name), sym("Place")}, s);
            if (p.kind == Place::Kind::Default)
                kb.addFact("default_place", {sym(p.name)}, s);
            if (p.complexity)
                kb.addFact("annotated_complexity", {sym(p.name), sym(*p.complexity)}, s);
            if (p.congestion)
                kb.addFact("has_congestion", {sym(p.name), sym(*p.congestion)}, s);
            if (!p.shape.empty())
                kb.addFact("has_shape", {sym(p.name), sym(p.shape)}, s);
            if (p.kind == Place::Kind::Hole && !p.onto)  // a shaft's place has the facts of mount (OntoGoals.h)
            {
                kb.addFact("instance_of", {sym(p.name), sym("Hole")}, s);
                kb.addFact("hole_of", {sym(p.name), sym(p.body)}, s);
                kb.addFact("has_space_in_container", {sym(p.body), sym(p.name)}, s);
                kb.addFact("has_central_axis", {sym(p.name), v3(p.openingDirection())}, s);
                kb.addFact("has_opening_direction", {sym(p.name), v3(p.openingDirection())}, s);
                kb.addFact("has_symmetric_vector", {sym(p.name), v3(p.symmetricVector())}, s);
                kb.addFact("has_origin", {sym(p.name), v3(p.floorCenter())}, s);
                if (p.throughHole)
                    kb.addFact("through_hole", {sym(p.name)}, s);
            }
            // Any body in the hole, fixed or movable, holds it already; a part around a shaft holds its place
            // (Occupancy.h): what an extract takes out.
            if (p.kind == Place::Kind::Hole)
                for (const auto &b : scene.bodies)
                    if (occupiesHole(b, p))
                        kb.addFact("occupies", {sym(b.name), sym(p.name)}, src + ": body " + b.name + " in " + p.name);
        }
        const auto &borders = env.freeSpace().borders();
        for (const auto &b : borders)
        {
            const std::string s = src + ": border " + b.name;
            kb.addFact("instance_of", {sym(b.name), sym("Border")}, s);
            if (b.opening)
            {
                kb.addFact("instance_of", {sym(b.name), sym("Opening")}, s);
                kb.addFact("has_opening", {sym(b.body), sym(b.name)}, s);
            }
            kb.addFact("connects", {sym(b.name), sym(scene.places[b.placeA].name), sym(scene.places[b.placeB].name)}, s);
            kb.addFact("has_opening_direction", {sym(b.name), v3(-b.normal)}, s);
            kb.addFact("has_center", {sym(b.name), v3(b.center)}, s);
        }
        emitPegFacts(env, kb);
        for (const auto &c : env.clearances())
        {
            if (c.sameShape)
                kb.addFact("radial_clearance", {sym(c.body), sym(c.place), dl::Value::number(c.section)},
                           src + ": measured clearance");
            kb.addFact("section_clearance", {sym(c.body), sym(c.place), dl::Value::number(c.section)},
                       src + ": measured clearance");
        }
    }

    void emitActionFacts(const ActionSpec &a, dl::KnowledgeBase &kb)
    {
        const std::string s = a.where.str();
        kb.addFact("instance_of", {sym(a.id), sym("PrimitiveAction")}, s);
        kb.addFact("action_identity", {sym(a.id), sym(a.identity)}, s);
        kb.addFact("manipulated_object", {sym(a.id), sym(a.object)}, s);
        if (!a.reference.empty())  // a move to a pose gets the place at the pose (emitTaskActionFacts)
            kb.addFact("reference_geometry", {sym(a.id), sym(a.reference)}, s);
        for (const auto &c : a.constraints)
            kb.addFact("spatial_constraint", {sym(a.id), sym(c.relation), sym(c.subject), sym(c.target)}, c.where.str());
    }

    void emitTopologicalCosts(const Environment &env, const ActionSpec &a, dl::KnowledgeBase &kb)
    {
        const Scene &scene = env.scene();
        const RigidBody *body = scene.body(a.object);
        if (!body)
            return;  // the query constructor reports it, at the action
        const FreeSpace &fs = env.freeSpace();
        const Eigen::Vector3d start = body->pose.translation();
        const int startPlace = fs.placeAt(start);
        if (startPlace < 0)
            return;
        for (std::size_t i = 0; i < scene.places.size(); ++i)
        {
            const Place &pl = scene.places[i];
            if (pl.kind != Place::Kind::Hole || (pl.body != a.reference && pl.name != a.reference))
                continue;
            const Eigen::Vector3d opening = pl.openingCenter();
            // Unit costs: for a hole whose one opening gives onto the start's place (every hole of a board the object
            // starts above) topologicalPath returns that border without searching the graph.
            const std::vector<int> path =
                fs.topologicalPath(start, startPlace, opening, static_cast<int>(i), [](int) { return 1.0; });
            if (path.empty())
                continue;
            double length = 0.0;
            Eigen::Vector3d at = start;
            for (int b : path)
                if (b >= 0)
                {
                    length += (fs.borders()[b].center - at).norm();
                    at = fs.borders()[b].center;
                }
            length += (opening - at).norm();
            kb.addFact("topological_cost", {sym(a.id), sym(pl.name), dl::Value::number(length)},
                       "topological graph of scene " + scene.file + ": " + std::to_string(path.size()) +
                           " border(s) from " + a.object + "'s start");
        }
    }

    dl::KnowledgeBase buildKnowledge(const Environment &env, const std::vector<ActionSpec> &actions,
                                     const std::vector<std::string> &extraFiles)
    {
        checkUserRuleIds(extraFiles);
        dl::KnowledgeBase kb;
        kb.loadFile((std::filesystem::path(dl::shippedKnowledgeDir()) / "all.yaml").string());
        for (const auto &f : extraFiles)
            kb.loadFile(f);
        emitSceneFacts(env, kb);
        emitPlaceFacts(env, kb);
        for (const auto &a : actions)
        {
            emitActionFacts(a, kb);
            emitTaskActionFacts(env, a, kb);
            emitTopologicalCosts(env, a, kb);
        }
        kb.evaluate();
        std::string errors;
        FileLocation first;
        std::vector<std::string> erroneous;  // locations of the errors
        for (const auto &d : kb.diagnostics())
        {
            if (d.severity != dl::Diagnostic::Severity::Error)
                continue;
            if (errors.empty())
                first = {d.location.file, d.location.line, d.location.column};
            errors += (errors.empty() ? "" : "\n") + d.str();
            erroneous.push_back(d.location.str());
        }
        // The warnings at the same place explain the errors (e.g. why each hole was rejected).
        for (const auto &d : kb.diagnostics())
            if (d.severity == dl::Diagnostic::Severity::Warning &&
                std::find(erroneous.begin(), erroneous.end(), d.location.str()) != erroneous.end())
                errors += "\n" + d.str();
        if (!errors.empty())
            throw InputError(first, "the knowledge base reports errors:\n" + errors);
        return kb;
    }

    ompl::base::SpaceInformationPtr makeSpaceInformation(const Environment &env, const std::string &body, double resolution)
    {
        auto space = workspaceSpace(env.scene());
        auto si = std::make_shared<ompl::base::SpaceInformation>(space);
        auto world = env.collisionWorld(body);
        si->setStateValidityChecker(std::make_shared<SceneValidityChecker>(si, world));
        space->setup();
        space->setLongestValidSegmentFraction(env.longestValidSegment(body) / space->getMaximumExtent());
        // Translations (key configuration, insertion, oracle, shortcuts) in one exact swept test; the rest by
        // conservative advancement.
        si->setMotionValidator(std::make_shared<SweptMotionValidator>(si, world, resolution > 0 ? resolution : env.motionResolution()));
        si->setup();
        return si;
    }

    namespace
    {
        std::optional<Eigen::Vector3d> bodyVector(const RigidBody &body, const std::string &element)
        {
            if (element == "pointing_direction")
                return body.elements.pointingDirection;
            if (element == "symmetric_vector")
                return body.elements.symmetricVector;
            if (element == "central_axis")
                return body.elements.centralAxis;
            if (element == "opening_direction")
                return body.elements.openingDirection;
            return std::nullopt;
        }

        /** One of the rules' constraints (goal_constraint, passage_constraint) on the body's \a element. */
        GeometricConstraint constraintOf(const RigidBody &body, const std::string &relation, const dl::Value &element,
                                         const dl::Value &target)
        {
            GeometricConstraint c;
            c.relation = relation;
            c.element = element.str();
            const auto bv = bodyVector(body, c.element);
            if (!bv)
                throw InputError(body.where, "body '" + body.name + "': the rules constrain its " + c.element +
                                                 ", which the scene does not define (add it under 'elements')");
            c.bodyVector = bv->normalized();
            c.targetVector = toEigen(target).normalized();
            c.worldVector = c.relation == "against" ? Eigen::Vector3d(-c.targetVector) : c.targetVector;
            return c;
        }

        Eigen::Vector3d pointingOf(const RigidBody &body)
        {
            return body.elements.pointingDirection.value_or(-Eigen::Vector3d::UnitZ()).normalized();
        }

        /** The orientation of entering a hole along its axis (\a into), as the constraints say; without an Against
            constraint one is added, for the body still has to enter along the axis. \a fit, the section fit in the
            hole, turns the symmetric vector's target by the roll of the best fit. */
        samplers::GoalOrientationSpec entryOrientation(const RigidBody &body, std::vector<GeometricConstraint> &constraints,
                                                       const Eigen::Vector3d &into, const Clearance *fit)
        {
            const std::optional<PegInfo> peg = matingPeg(body);
            const int order = peg ? peg->section.symmetryOrder() : 1;
            int primaryIndex = -1, secondaryIndex = -1;
            for (std::size_t i = 0; i < constraints.size(); ++i)
            {
                const auto &c = constraints[i];
                if (c.element == "pointing_direction" && primaryIndex < 0)
                    primaryIndex = static_cast<int>(i);
                else if (c.element == "symmetric_vector" && secondaryIndex < 0)
                    secondaryIndex = static_cast<int>(i);
            }
            if (primaryIndex < 0)
            {
                constraints.push_back({"against", "pointing_direction", pointingOf(body), -into, into});
                primaryIndex = static_cast<int>(constraints.size()) - 1;
            }
            const GeometricConstraint &primary = constraints[primaryIndex];
            samplers::GoalOrientationSpec o;
            o.primary = {primary.bodyVector, primary.worldVector};
            o.symmetryOrder = static_cast<unsigned>(order);
            if (secondaryIndex >= 0 && order != 0)
            {
                Eigen::Vector3d target = constraints[secondaryIndex].worldVector;
                if (fit)
                    target = Eigen::AngleAxisd(fit->roll, -into) * target;
                o.secondary = samplers::AxisConstraint{constraints[secondaryIndex].bodyVector, target};
            }
            return o;
        }

        /** Goal region: on the hole's axis, aligned as the candidate's constraints say. */
        InsertionRegion goalRegion(const ActionSpec &action, const RigidBody &body, const Place &hole, GoalCandidate &c,
                                   const Clearance *fit)
        {
            InsertionRegion r;
            const Eigen::Vector3d p = pointingOf(body);
            // A non-convex peg fits best off the hole's centroid axis: the goal's axis is where the fit puts it.
            r.openingCenter = hole.openingCenter() + (fit ? fit->worldOffset(hole) : Eigen::Vector3d::Zero());
            r.into = -hole.openingDirection();
            // The peg's tip leads; a part's peg may lie off the body's axis, so the region knows its direction too.
            const std::optional<PegInfo> peg = matingPeg(body);
            r.leadBody = peg ? peg->tip : Eigen::Vector3d(p * body.extentAlong(p));
            if (peg && !peg->ofWholeBody)
                r.pointingBody = peg->direction;
            const double holeDepth = hole.zMax - hole.zMin;
            const double bodyLength = std::max(peg ? peg->length : body.length, 1e-3);
            r.maxDepth = std::min(holeDepth, bodyLength) * 0.9;
            r.minDepth = std::min(holeDepth, bodyLength) * 0.5;
            if (peg)
                if (const auto d = actionDepths(action, *peg, hole))
                {
                    r.minDepth = d->min;
                    r.maxDepth = d->max;
                }
            r.tolerance = std::max(c.clearance, 1e-4);
            r.angleTolerance = std::max(c.clearance / std::max(body.mesh.radius(), 1e-3), 1e-3);
            r.orientation = entryOrientation(body, c.constraints, r.into, fit);
            return r;
        }

        /** The start state; \throws InputError when it is in collision or outside the workspace. */
        void addStart(PathPlanningQuery &q, const ompl::base::SpaceInformationPtr &si, const RigidBody &body)
        {
            const ompl::base::StateSpacePtr &space = si->getStateSpace();
            ompl::base::State *start = space->allocState();
            poseToState(q.start, start);
            if (!si->isValid(start))
            {
                space->freeState(start);
                throw InputError(body.where, "body '" + body.name + "': the start pose is in collision or outside the workspace");
            }
            q.addStartState(start);
            space->freeState(start);
        }

        /** Why \a goal, a region of \a place without a collision-free configuration, has none, as far as one sample
            tells: the body it meets, and when that body has a hole on the same axis (a bore above the goal hole),
            that hole and the object's clearance in it. Empty if the sample meets nothing (it lies in a solid). */
        std::string whatBlocksTheGoal(const Environment &env, const ompl::base::SpaceInformationPtr &si,
                                      const InsertionGoal &goal, const std::string &object, const Place &place)
        {
            ompl::base::State *s = si->allocState();
            goal.sampleGoal(s);
            const std::string other = collidingBody(env, object, stateToPose(s));
            si->freeState(s);
            if (other.empty())
                return "";
            const Eigen::Vector3d axis = place.openingDirection(), at = place.openingCenter();
            for (const auto &p : env.scene().places)
            {
                if (p.body != other || p.kind != Place::Kind::Hole || p.onto || !p.section)
                    continue;
                const Eigen::Vector3d off = p.openingCenter() - at;
                const bool coaxial = std::abs(p.openingDirection().dot(axis)) > std::cos(M_PI / 180.0) &&
                                     (off - off.dot(axis) * axis).norm() < std::max(1e-3, 0.5 * p.section->minWidth());
                const Clearance *fit = env.clearance(object, p.name);
                if (coaxial && fit && fit->section <= 0.0)
                {
                    char buf[64];
                    std::snprintf(buf, sizeof buf, "%.3f mm", fit->section * 1e3);
                    return "; it meets " + other + ", whose hole " + p.name + " on the same axis is too narrow for " +
                           object + " (section clearance " + buf + ")";
                }
            }
            return "; a goal sample meets " + other;
        }

        /** Keeps, in rank order, the candidates whose region holds a collision-free goal configuration (each with its
            own InsertionGoal); the others are dropped with the reason. With several, a place without one is left out,
            not the whole query. \throws InputError when none is left. */
        void keepCandidatesWithAGoalPose(PathPlanningQuery &q, const Environment &env,
                                         const ompl::base::SpaceInformationPtr &si, const ActionSpec &action,
                                         std::vector<GoalCandidate> candidates, std::uint_fast32_t seed)
        {
            const ompl::base::StateSpacePtr &space = si->getStateSpace();
            ompl::base::State *probe = space->allocState();
            std::string firstFailure;
            for (std::size_t i = 0; i < candidates.size(); ++i)
            {
                GoalCandidate &c = candidates[i];
                c.goal = std::make_shared<InsertionGoal>(si, c.region, static_cast<std::uint_fast32_t>(seed + i));
                if (c.goal->sampleValid(probe, 2000))
                {
                    q.candidates.push_back(std::move(c));
                    continue;
                }
                const Place *place = env.scene().place(c.place);
                const std::string why = "no collision-free goal configuration of " + action.object + " in " + c.place +
                                        " (2000 aligned samples tried)" +
                                        (place ? whatBlocksTheGoal(env, si, *c.goal, action.object, *place) : "");
                if (firstFailure.empty())
                    firstFailure = why;
                q.droppedCandidates.push_back(c.place + ": " + why);
            }
            space->freeState(probe);
            if (q.candidates.empty())
            {
                std::string more;
                for (std::size_t i = 1; i < q.droppedCandidates.size(); ++i)
                    more += "; " + q.droppedCandidates[i];
                throw InputError(action.where, "action '" + action.id + "': " + firstFailure + more);
            }
        }

        /** The single-place fields are the first candidate's; the goal is its region, or the union of all. */
        void setGoal(PathPlanningQuery &q, const ompl::base::SpaceInformationPtr &si, std::uint_fast32_t seed)
        {
            const GoalCandidate &first = q.candidates.front();
            q.goalPlace = first.place;
            q.goalPlaceIndex = first.placeIndex;
            q.constraints = first.constraints;
            q.region = first.region;
            q.clearance = first.clearance;
            q.goalPlaceProof = first.proof;
            q.topologicalPath = first.topologicalPath;
            if (q.candidates.size() == 1)
                q.setGoal(first.goal);
            else
            {
                std::vector<std::shared_ptr<InsertionGoal>> members;
                for (const auto &c : q.candidates)
                    members.push_back(c.goal);
                q.setGoal(std::make_shared<UnionGoal>(si, std::move(members), static_cast<std::uint_fast32_t>(seed ^ 0x5bd1e995u)));
            }
        }
    }  // namespace

    const RigidBody &QueryConstructor::movableObject(const ActionSpec &action) const
    {
        const Scene &scene = env_.scene();
        const RigidBody *body = scene.body(action.object);
        if (!body)
            throw InputError(action.where, "action '" + action.id + "': no body named '" + action.object + "'");
        if (!body->movable)
            throw InputError(action.where, "action '" + action.id + "': body '" + action.object + "' is fixed, not movable");
        if (!action.target && !scene.body(action.reference) && !scene.place(action.reference))
            throw InputError(action.where, "action '" + action.id + "': no body or place named '" + action.reference + "'");
        return *body;
    }

    std::vector<std::string> QueryConstructor::goalPlaces(const ActionSpec &action, const RigidBody &body) const
    {
        const auto places = kb_.query("goal_place(" + action.id + ", ?p)");
        if (places.empty())
        {
            std::string tried;
            for (const auto &p : env_.scene().places)
                if (p.kind == Place::Kind::Hole && p.body == action.reference)
                {
                    const Clearance *c = env_.clearance(action.object, p.name);
                    tried += (tried.empty() ? "" : ", ") + p.name + " (" + p.shape +
                             (c ? ", clearance " + std::to_string(c->section * 1e3) + " mm" : std::string()) + ")";
                }
            throw InputError(action.where, "action '" + action.id + "': " + action.identity + " " + action.object + " (" +
                                               body.shape + ") into " + action.reference + ": no goal place fits" +
                                               (tried.empty() ? std::string(" (the reference has no holes)")
                                                              : " (tried " + tried + ")"));
        }
        std::vector<std::string> names;
        for (const auto &a : places)
            names.push_back(a[0].second.str());
        if (names.size() > 1 && action.severalGoals == "refuse")
        {
            std::string list;
            for (const auto &name : names)
                list += (list.empty() ? "" : ", ") + name;
            throw InputError(action.where, "action '" + action.id + "': the rules give several goal places (" + list +
                                               "); add a spatial constraint that selects one (several_goals: refuse)");
        }
        return names;
    }

    std::vector<GoalCandidate> QueryConstructor::rankedCandidates(const ActionSpec &action, const RigidBody &body) const
    {
        std::vector<GoalCandidate> ranked;
        for (const std::string &name : goalPlaces(action, body))
        {
            GoalCandidate c;
            c.place = name;
            c.rankCost = std::numeric_limits<double>::quiet_NaN();
            try
            {
                for (const auto &r : kb_.query("goal_rank(" + action.id + ", " + name + ", ?c)"))
                    if (std::isnan(c.rankCost) || r[0].second.number() < c.rankCost)
                        c.rankCost = r[0].second.number();
            }
            catch (const std::exception &)
            {
                // a knowledge base without goal_rank: every place unranked
            }
            ranked.push_back(std::move(c));
        }
        // Rank order: goal_rank's cost, smallest first; ties and places the rules did not rank by name (unranked last).
        std::sort(ranked.begin(), ranked.end(), [](const GoalCandidate &x, const GoalCandidate &y) {
            if (std::isnan(x.rankCost) != std::isnan(y.rankCost))
                return !std::isnan(x.rankCost);
            if (!std::isnan(x.rankCost) && x.rankCost != y.rankCost)
                return x.rankCost < y.rankCost;
            return x.place < y.place;
        });
        return ranked;
    }

    void QueryConstructor::completeCandidate(const ActionSpec &action, const RigidBody &body, GoalCandidate &c) const
    {
        const Scene &scene = env_.scene();
        const Place *goal = scene.place(c.place);
        if (!goal || (goal->kind != Place::Kind::Hole && action.identity == "insert"))
            throw InputError(action.where, "action '" + action.id + "': goal place '" + c.place +
                                               "' is not the inside of a hole; an insert needs one (put or move an "
                                               "object into a region place)");
        for (std::size_t i = 0; i < scene.places.size(); ++i)
            if (scene.places[i].name == c.place)
                c.placeIndex = static_cast<int>(i);
        try
        {
            c.proof = kb_.why("goal_place(" + action.id + ", " + c.place + ")");
        }
        catch (const std::exception &)
        {
        }
        for (const char *rel : {"against", "same_direction"})
            for (const auto &a : kb_.query("goal_constraint(" + action.id + ", " + c.place + ", " + rel + ", ?e, ?v)"))
                c.constraints.push_back(constraintOf(body, rel, a[0].second, a[1].second));
        if (action.identity != "insert")
        {
            // extract, put, move: their region (GoalRegions.h); the rules' constraints are kept for the record.
            const ActionGoal g = actionGoal(env_, kb_, action, *goal);
            c.region = g.region;
            c.clearance = g.clearance;
            return;
        }
        const Clearance *clear = env_.clearance(action.object, c.place);
        c.clearance = clear ? clear->section : 0.0;
        c.region = goalRegion(action, body, *goal, c, clear);
    }

    std::vector<PassageSpec> QueryConstructor::passages(const ActionSpec &action, const RigidBody &body,
                                                        const std::vector<GoalCandidate> &candidates) const
    {
        const Scene &scene = env_.scene();
        auto isCandidate = [&](int placeIndex) {
            for (const auto &c : candidates)
                if (c.placeIndex == placeIndex)
                    return true;
            return false;
        };
        std::vector<PassageSpec> out;
        for (std::size_t i = 0; i < scene.places.size(); ++i)
        {
            const Place &pl = scene.places[i];
            if (pl.kind != Place::Kind::Hole || !pl.throughHole || isCandidate(static_cast<int>(i)))
                continue;
            const auto rows = kb_.query("passage_constraint(" + action.id + ", " + pl.name + ", ?r, ?e, ?v)");
            if (rows.empty())
                continue;
            PassageSpec ps;
            ps.place = pl.name;
            ps.placeIndex = static_cast<int>(i);
            for (const auto &a : rows)
                ps.constraints.push_back(constraintOf(body, a[0].second.str(), a[1].second, a[2].second));
            const Clearance *fit = env_.clearance(action.object, pl.name);
            ps.clearance = fit ? fit->section : 0.0;
            ps.axis = pl.openingDirection();
            ps.topCenter = pl.openingCenter();
            ps.bottomCenter = pl.floorCenter();
            ps.length = pl.zMax - pl.zMin;
            // The roll of the best fit only where the rules fix the roll (same shape); otherwise it stays free.
            ps.orientation = entryOrientation(body, ps.constraints, -ps.axis, fit);
            out.push_back(std::move(ps));
        }
        return out;
    }

    void QueryConstructor::placeSemantics(PathPlanningQuery &q) const
    {
        try
        {
            for (const auto &a : kb_.query("complexity(?p, ?c)"))
                q.placeComplexity[a[0].second.str()] = a[1].second.str();
            for (const auto &a : kb_.query("has_congestion(?p, ?c)"))
                q.placeCongestion[a[0].second.str()] = a[1].second.str();
        }
        catch (const std::exception &)
        {
            // a knowledge base without these relations: every place costs the same
        }
    }

    void QueryConstructor::topologicalPaths(PathPlanningQuery &q) const
    {
        const FreeSpace &fs = env_.freeSpace();
        q.startPlaceIndex = fs.placeAt(q.start.translation());
        for (auto &c : q.candidates)
            c.topologicalPath = fs.topologicalPath(q.start.translation(), q.startPlaceIndex,
                                                   c.region.openingCenter + c.region.into * c.region.maxDepth,
                                                   c.placeIndex, [](int) { return 1.0; });
    }

    PathPlanningQueryPtr QueryConstructor::construct(const ActionSpec &action, const ompl::base::SpaceInformationPtr &si,
                                                     std::uint_fast32_t seed) const
    {
        const RigidBody &body = movableObject(action);
        auto q = std::make_shared<PathPlanningQuery>(si);
        q->action = action;
        q->object = action.object;
        q->start = body.pose;
        // Everything about each goal place, in rank order: its constraints (its own and the action's shared ones),
        // the region on its axis, the clearance, the proof.
        std::vector<GoalCandidate> candidates = rankedCandidates(action, body);
        for (GoalCandidate &c : candidates)
            completeCandidate(action, body, c);
        q->passages = passages(action, body, candidates);
        placeSemantics(*q);
        addStart(*q, si, body);
        keepCandidatesWithAGoalPose(*q, env_, si, action, std::move(candidates), seed);
        topologicalPaths(*q);
        setGoal(*q, si, seed);
        return q;
    }
}  // namespace ompl_semantic
