// The facts and goal regions of the primitive actions other than insert: extract, put, move (docs/tasks.md).
#include <cmath>

#include "ompl_semantic/query/GoalRegions.h"
#include "ompl_semantic/query/OntoGoals.h"
#include "ompl_semantic/environment/WorkspaceBounds.h"

namespace ompl_semantic
{
    namespace dl = datalog;

    namespace
    {
        dl::Value vec(const Eigen::Vector3d &v)
        {
            return dl::Value::vec3(v.x(), v.y(), v.z());
        }

        /** The border at the top opening of hole place \a index: of its openings, the one nearest openingCenter(). */
        int topOpening(const FreeSpace &fs, const Place &hole, int index)
        {
            int best = -1;
            double bestDistance = INFINITY;
            for (int b : fs.bordersOf(index))
            {
                const Border &bd = fs.borders()[static_cast<std::size_t>(b)];
                const double d = (bd.center - hole.openingCenter()).norm();
                if (bd.opening && d < bestDistance)
                {
                    best = b;
                    bestDistance = d;
                }
            }
            return best;
        }

        /** The hole the rules say an extract takes the object out of. */
        const Place &extractedHole(const Environment &env, const dl::KnowledgeBase &kb, const ActionSpec &a)
        {
            const auto rows = kb.query("extracted_from(" + a.id + ", ?h)");
            const Place *hole = rows.empty() ? nullptr : env.scene().place(rows.front()[0].second.str());
            if (!hole)
                throw InputError(a.where, "action '" + a.id + "': extract " + a.object + ": the rules give no hole it is in");
            return *hole;
        }

        ActionGoal moveGoal(const Environment &env, const ActionSpec &a, const RigidBody &object)
        {
            checkMoveTarget(env, a, false);
            const Eigen::Isometry3d pose = moveTargetPose(object, *a.target);
            return {moveRegion(object, pose, 0.5 * env.motionResolution()), env.motionResolution()};
        }
    }  // namespace

    std::string collidingBody(const Environment &env, const std::string &object, const Eigen::Isometry3d &pose)
    {
        // The collision world names an obstacle as "FILE: body 'NAME'".
        const std::string what = env.collisionWorld(object)->collidingObstacle(pose);
        for (const auto &b : env.scene().bodies)
        {
            const std::string tail = "body '" + b.name + "'";
            if (what.size() >= tail.size() && what.compare(what.size() - tail.size(), tail.size(), tail) == 0)
                return b.name;
        }
        return "";
    }

    void checkMoveTarget(const Environment &env, const ActionSpec &a, bool fixedBodiesOnly)
    {
        const RigidBody &object = *env.scene().body(a.object);
        const Eigen::Isometry3d pose = moveTargetPose(object, *a.target);
        const std::string what = "action '" + a.id + "': move " + a.object + ": the goal pose ";
        if (const auto out = outsideWorkspace(env.scene().workspace, object.mesh.transformed(pose).bounds()))
            throw InputError(a.target->where, what + "puts it (partly) outside the workspace, " + *out);
        if (env.collisionWorld(a.object)->isValid(pose))
            return;
        const std::string other = collidingBody(env, a.object, pose);
        if (other.empty())  // no surface touches: it lies inside a solid
            throw InputError(a.target->where, what + "is in collision (inside another body's solid)");
        if (!fixedBodiesOnly || !env.scene().body(other)->movable)
            throw InputError(a.target->where, what + "is in collision with " + other);
    }

    void emitPlaceFacts(const Environment &env, dl::KnowledgeBase &kb)
    {
        const Scene &scene = env.scene();
        const std::string src = "scene " + scene.file;
        for (std::size_t i = 0; i < scene.places.size(); ++i)
        {
            const Place &p = scene.places[i];
            if (p.kind == Place::Kind::Hole)
            {
                const int b = topOpening(env.freeSpace(), p, static_cast<int>(i));
                if (b >= 0)
                    kb.addFact("top_opening", {dl::Value::symbol(p.name), dl::Value::symbol(env.freeSpace().borders()[b].name)},
                               src + ": place " + p.name);
            }
            if (p.kind == Place::Kind::Box)
            {
                kb.addFact("region_size", {dl::Value::symbol(p.name), dl::Value::number(p.size.x()),
                                           dl::Value::number(p.size.y()), dl::Value::number(p.size.z())},
                           src + ": place " + p.name);
                kb.addFact("region_up", {dl::Value::symbol(p.name), vec(p.openingDirection())}, src + ": place " + p.name);
            }
        }
        emitShaftPlaceFacts(env, kb);
    }

    void emitTaskActionFacts(const Environment &env, const ActionSpec &a, dl::KnowledgeBase &kb)
    {
        const RigidBody *object = env.scene().body(a.object);
        if (!object)
            return;  // the query constructor reports it, at the action
        if (a.identity == "mount")
            return emitMountFacts(env, a, kb);
        const std::string s = a.where.str();
        const Place *region = env.scene().place(a.reference);
        if (a.identity == "put" && region && region->kind == Place::Kind::Box)
        {
            if (a.upright)
                kb.addFact("upright", {dl::Value::symbol(a.id)}, s);
            const PutPosture posture = putPosture(*object, a, *region);
            kb.addFact("put_extent", {dl::Value::symbol(a.id), dl::Value::number(2.0 * posture.footprintRadius),
                                      dl::Value::number(posture.height)}, s);
            kb.addFact("put_kept_extent", {dl::Value::symbol(a.id), dl::Value::number(2.0 * posture.keptHalfExtents.x()),
                                           dl::Value::number(2.0 * posture.keptHalfExtents.y()),
                                           dl::Value::number(posture.height)}, s);
        }
        if (a.identity == "move" && a.target)
        {
            const int place = env.freeSpace().placeAt(moveTargetPose(*object, *a.target).translation());
            kb.addFact("reference_geometry", {dl::Value::symbol(a.id), dl::Value::symbol(env.scene().places[place].name)},
                       a.target->where.str());
        }
    }

    ActionGoal actionGoal(const Environment &env, const dl::KnowledgeBase &kb, const ActionSpec &a, const Place &goal)
    {
        const RigidBody &object = *env.scene().body(a.object);
        if (a.identity == "extract")
        {
            const Place &hole = extractedHole(env, kb, a);
            const Clearance *fit = env.clearance(a.object, hole.name);
            const double clearance = fit && fit->section > 0 ? fit->section : env.motionResolution();
            return {extractRegion(object, hole, clearance), clearance};
        }
        if (a.identity == "move" && a.target)
            return moveGoal(env, a, object);
        if (a.identity == "mount")
            return mountGoal(env, kb, a, goal);
        // put, or a move into a place: the box's footprint; a move keeps the object's posture and may float.
        ActionSpec asked = a;
        if (a.identity == "move")
            asked.rest = false;
        const auto region = goal.kind == Place::Kind::Box ? putRegion(object, goal, asked, env.motionResolution())
                                                          : std::nullopt;
        if (!region)
            throw InputError(a.where, "action '" + a.id + "': " + a.identity + " " + a.object + " into " + goal.name +
                                          ": the place cannot hold it (a box place larger than the object is needed)");
        return {*region, env.motionResolution()};
    }
}  // namespace ompl_semantic
