// The mount action's facts and goal region: a part with a bore onto a fixed shaft (docs/onto.md).
#include "ompl_semantic/query/OntoGoals.h"

#include <algorithm>
#include <cmath>

namespace ompl_semantic
{
    namespace dl = datalog;

    namespace
    {
        /** The seated gap: the part stops this far before it touches what the shaft stands on. */
        constexpr double kSeatGap = 1e-4;

        dl::Value sym(const std::string &s)
        {
            return dl::Value::symbol(s);
        }

        /** The shaft places that a mount onto \a reference may end in: those of the shaft body, or the place. */
        std::vector<const Place *> shaftPlaces(const Scene &scene, const std::string &reference)
        {
            std::vector<const Place *> out;
            for (const auto &p : scene.places)
                if (p.onto && (p.body == reference || p.name == reference))
                    out.push_back(&p);
            return out;
        }

        /** The lead depth the part may reach: the shaft's length plus the bore's, past which it is off the shaft. */
        double travelLimit(const RigidBody &shaft, const HoleInfo &bore)
        {
            return shaft.length + std::abs(bore.top - bore.floor);
        }
    }  // namespace

    void emitShaftPlaceFacts(const Environment &env, dl::KnowledgeBase &kb)
    {
        const Scene &scene = env.scene();
        for (const auto &p : scene.places)
            if (p.onto)
            {
                const std::string s = "scene " + scene.file + ": place " + p.name;
                kb.addFact("instance_of", {sym(p.name), sym("ShaftPlace")}, s);
                kb.addFact("shaft_of", {sym(p.name), sym(p.body)}, s);
                // Off the shaft is over its tip: the direction an extract withdraws a part along.
                const Eigen::Vector3d up = p.openingDirection();
                kb.addFact("has_opening_direction", {sym(p.name), dl::Value::vec3(up.x(), up.y(), up.z())}, s);
            }
    }

    void emitMountFacts(const Environment &env, const ActionSpec &a, dl::KnowledgeBase &kb)
    {
        const Scene &scene = env.scene();
        const RigidBody &part = *scene.body(a.object);
        const std::string s = a.where.str();
        for (const auto &h : part.holes)
            kb.addFact("bore_of", {sym(part.name), sym(h.cut.name)}, "scene " + scene.file + ": body " + part.name);
        for (const Place *p : shaftPlaces(scene, a.reference))
        {
            const RigidBody &shaft = *scene.body(p->body);
            for (const auto &h : part.holes)
            {
                const BoreFit f = boreFit(h, shaft);
                kb.addFact("bore_fit", {sym(a.id), sym(h.cut.name), sym(p->name), dl::Value::number(f.clearance)},
                           "sections of " + part.name + "'s " + h.cut.name + " and " + shaft.name);
                kb.addFact("bore_roll", {sym(a.id), sym(h.cut.name), sym(p->name), dl::Value::number(f.rollOrder)}, s);
            }
            const BoreFit best = bestBoreFit(part, shaft);
            if (!best.bore || best.clearance <= 0.0)
                continue;
            const double travel = seatTravel(env, part, ontoRegion(part, best, *p), travelLimit(shaft, *best.bore));
            kb.addFact("shaft_travel", {sym(a.id), sym(p->name), dl::Value::number(travel)},
                       "collision probe of " + part.name + " down " + shaft.name);
        }
    }

    InsertionRegion ontoRegion(const RigidBody &part, const BoreFit &fit, const Place &shaft)
    {
        const HoleInfo &h = *fit.bore;
        const Eigen::Vector3d up = shaft.openingDirection();
        InsertionRegion r;
        r.openingCenter = shaft.openingCenter();
        r.into = -up;
        // A through bore leads with its far opening (floor), its mouth toward the tip; a blind one with its mouth.
        const double z = h.cut.through ? h.floor : h.top;
        r.leadBody = h.frame * Eigen::Vector3d(h.cut.center.x(), h.cut.center.y(), z);
        const Eigen::Vector3d axis = h.frame.linear().col(2);
        r.orientation.primary = {axis, h.cut.through ? up : Eigen::Vector3d(-up)};
        r.orientation.symmetryOrder = static_cast<unsigned>(fit.rollOrder);
        if (fit.rollOrder != 0)
        {
            const Eigen::Vector3d boreSym = h.frame.linear() * Eigen::Vector3d(std::cos(h.rotation), std::sin(h.rotation), 0);
            r.orientation.secondary =
                samplers::AxisConstraint{boreSym, Eigen::AngleAxisd(-fit.roll, up) * shaft.symmetricVector()};
        }
        r.tolerance = std::max(fit.clearance, 1e-4);
        r.angleTolerance = std::max(fit.clearance / std::max(part.mesh.radius(), 1e-3), 1e-3);
        return r;
    }

    double seatTravel(const Environment &env, const RigidBody &part, const InsertionRegion &region, double limit)
    {
        const auto world = env.collisionWorld(part.name);
        const Eigen::Quaterniond q = region.orientation.targetRotations().front();
        auto clear = [&](double depth) { return world->isValid(region.pose(depth, q)); };
        if (!clear(0.0))
            return 0.0;
        const double step = 5e-4;
        double lo = 0.0;
        for (double d = step; d <= limit; d += step)
        {
            if (clear(d))
            {
                lo = d;
                continue;
            }
            double hi = d;
            while (hi - lo > 1e-5)
                (clear(0.5 * (lo + hi)) ? lo : hi) = 0.5 * (lo + hi);
            return lo;
        }
        return limit;
    }

    ActionGoal mountGoal(const Environment &env, const dl::KnowledgeBase &kb, const ActionSpec &a, const Place &shaft)
    {
        const Scene &scene = env.scene();
        const RigidBody &part = *scene.body(a.object);
        const RigidBody &shaftBody = *scene.body(shaft.body);
        const auto rows = kb.query("mount_bore(" + a.id + ", " + shaft.name + ", ?h)");
        const HoleInfo *bore = nullptr;
        for (const auto &h : part.holes)
            if (!rows.empty() && h.cut.name == rows.front()[0].second.str())
                bore = &h;
        const std::string what = "action '" + a.id + "': mount " + a.object + " onto " + shaft.name + ": ";
        if (!bore)
            throw InputError(a.where, what + "the rules give no bore of " + a.object + " that fits");
        const BoreFit fit = boreFit(*bore, shaftBody);
        InsertionRegion r = ontoRegion(part, fit, shaft);
        const double travel = seatTravel(env, part, r, travelLimit(shaftBody, *bore));
        if (travel <= 2.0 * kSeatGap)
            throw InputError(a.where, what + "the part touches something with its bore at the tip (no travel)");
        r.maxDepth = travel - kSeatGap;
        r.minDepth = travel - 2.0 * kSeatGap;
        return {r, fit.clearance};
    }
}  // namespace ompl_semantic
