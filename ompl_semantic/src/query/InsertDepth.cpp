// How deep an insertion goes (issue 23): seated, full or a given depth, from the hole and the part's peg.
#include "ompl_semantic/query/InsertDepth.h"

#include <algorithm>
#include <cstdio>

namespace ompl_semantic
{
    namespace
    {
        std::string mm(double metres)
        {
            char buf[32];
            std::snprintf(buf, sizeof buf, "%.3f mm", metres * 1e3);
            return buf;
        }
    }  // namespace

    double seatedDepth(const PegInfo &peg, const Place &hole, std::string *stop)
    {
        const double holeDepth = hole.zMax - hole.zMin;
        double reach = std::min(peg.length, holeDepth);
        std::string what = peg.length < holeDepth ? "the peg's whole length in the hole" : "the hole's far opening";
        if (!hole.throughHole)
        {
            reach = holeDepth;
            what = "the hole's floor at " + mm(holeDepth);
        }
        // Through a through hole the tip may leave by the far opening: only the shoulder stops the part then.
        if (peg.shoulder && (hole.throughHole || peg.length < reach + 1e-12))
        {
            reach = peg.length;
            what = "the part's shoulder against the socket's face at " + mm(peg.length);
        }
        if (stop)
            *stop = what;
        return reach - std::min(1e-4, 0.05 * reach);
    }

    std::optional<DepthRange> actionDepths(const ActionSpec &action, const PegInfo &peg, const Place &hole)
    {
        if (action.depth.empty())
            return std::nullopt;
        std::string stop;
        const double seated = seatedDepth(peg, hole, &stop);
        double d = seated;
        if (action.depth == "full")
            d = std::min(peg.length, seated);
        else if (action.depth == "metres")
        {
            d = action.depthMetres;
            if (d > seated + 1e-12)
                throw InputError(action.depthWhere, "action '" + action.id + "': 'depth' " + mm(d) + " lies past what stops " +
                                                        action.object + " in " + hole.name + ": " + stop +
                                                        " (seated: " + mm(seated) + ")");
        }
        const double band = std::min(1e-4, 0.5 * d);
        return DepthRange{d - band, d};
    }
}  // namespace ompl_semantic
