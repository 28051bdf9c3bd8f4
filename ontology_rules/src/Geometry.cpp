// Built-in host predicates on vec3 values: dot, angle, distance, neg, norm.
#include <cmath>

#include "Impl.h"

namespace ompl_semantic::datalog::detail
{
    namespace
    {
        using Args = std::vector<std::optional<Value>>;
        using Tuples = std::vector<std::vector<Value>>;

        bool vec(const std::optional<Value> &v, std::array<double, 3> &out)
        {
            if (!v || !v->isVec3())
                return false;
            out = v->vec();
            return true;
        }
        double dot3(const std::array<double, 3> &a, const std::array<double, 3> &b)
        {
            return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        }
    }  // namespace

    void registerGeometry(KnowledgeBase &kb)
    {
        // dot(?u, ?v, ?d): d = u . v (u, v bound)
        kb.registerHostPredicate("dot", 3, [](const Args &a) -> Tuples {
            std::array<double, 3> u, v;
            if (!vec(a[0], u) || !vec(a[1], v))
                return {};
            return {{*a[0], *a[1], Value::number(dot3(u, v))}};
        });
        // angle(?u, ?v, ?rad): angle in [0, pi] between non-zero u and v (u, v bound)
        kb.registerHostPredicate("angle", 3, [](const Args &a) -> Tuples {
            std::array<double, 3> u, v;
            if (!vec(a[0], u) || !vec(a[1], v))
                return {};
            double nu = std::sqrt(dot3(u, u)), nv = std::sqrt(dot3(v, v));
            if (nu == 0.0 || nv == 0.0)
                return {};
            double c = std::max(-1.0, std::min(1.0, dot3(u, v) / (nu * nv)));
            return {{*a[0], *a[1], Value::number(std::acos(c))}};
        });
        // distance(?p, ?q, ?d): Euclidean distance (p, q bound)
        kb.registerHostPredicate("distance", 3, [](const Args &a) -> Tuples {
            std::array<double, 3> p, q;
            if (!vec(a[0], p) || !vec(a[1], q))
                return {};
            double dx = p[0] - q[0], dy = p[1] - q[1], dz = p[2] - q[2];
            return {{*a[0], *a[1], Value::number(std::sqrt(dx * dx + dy * dy + dz * dz))}};
        });
        // neg(?u, ?v): v = -u (either bound)
        kb.registerHostPredicate("neg", 2, [](const Args &a) -> Tuples {
            std::array<double, 3> u;
            if (vec(a[0], u))
                return {{*a[0], Value::vec3(-u[0], -u[1], -u[2])}};
            if (vec(a[1], u))
                return {{Value::vec3(-u[0], -u[1], -u[2]), *a[1]}};
            return {};
        });
        // norm(?u, ?n): Euclidean length (u bound)
        kb.registerHostPredicate("norm", 2, [](const Args &a) -> Tuples {
            std::array<double, 3> u;
            if (!vec(a[0], u))
                return {};
            return {{*a[0], Value::number(std::sqrt(dot3(u, u)))}};
        });
    }
}  // namespace ompl_semantic::datalog::detail
