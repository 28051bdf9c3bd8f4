#include "ompl_semantic/features/Features.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include <Eigen/Eigenvalues>

#include "ompl_semantic/features/detail/AxisSlices.h"

namespace ompl_semantic
{
    namespace features
    {
        using detail::AxisSlices;
        using detail::findLoop;
        using detail::fmt3;
        using detail::innermost;
        using detail::sameLoop;
        using detail::sliceAlong;

        namespace
        {
            Eigen::Vector3d canonical(Eigen::Vector3d a)
            {
                a.normalize();
                int k = 0;
                for (int i = 1; i < 3; ++i)
                    if (std::abs(a[i]) > std::abs(a[k]) + 1e-12)
                        k = i;
                return a[k] < 0 ? Eigen::Vector3d(-a) : a;
            }

            double meshSize(const TriangleMesh &mesh)
            {
                return mesh.bounds().sizes().norm();
            }

            /** Cyrus-Beck: does the segment a-b enter the convex polygon (CCW) shrunk by delta? */
            bool segmentEnters(const Eigen::Vector2d &a, const Eigen::Vector2d &b, const std::vector<Eigen::Vector2d> &poly,
                               double delta)
            {
                double t0 = 0.0, t1 = 1.0;
                const Eigen::Vector2d d = b - a;
                for (std::size_t i = 0; i < poly.size(); ++i)
                {
                    const Eigen::Vector2d e = poly[(i + 1) % poly.size()] - poly[i];
                    const Eigen::Vector2d n = Eigen::Vector2d(-e.y(), e.x()).normalized();  // inward for CCW
                    const double f0 = n.dot(a - poly[i]) - delta;                           // >= 0 inside
                    const double fd = n.dot(d);
                    if (std::abs(fd) < 1e-300)
                    {
                        if (f0 < 0.0)
                            return false;
                        continue;
                    }
                    const double t = -f0 / fd;
                    if (fd > 0.0)
                        t0 = std::max(t0, t);
                    else
                        t1 = std::min(t1, t);
                    if (t0 > t1)
                        return false;
                }
                return true;
            }

            /** As segmentEnters, for a non-convex section: the segment is sampled (at most 257 points, ends included),
                so material reaching into the section by less than delta plus 1/256 of the segment's length between
                two samples can be missed. */
            bool segmentEntersNonConvex(const Eigen::Vector2d &a, const Eigen::Vector2d &b, const Section2D &sec,
                                        double delta)
            {
                const double len = (b - a).norm();
                const int n = static_cast<int>(std::clamp(std::ceil(len / std::max(delta, 1e-12)), 1.0, 256.0));
                for (int i = 0; i <= n; ++i)
                    if (sec.signedDistance(a + (b - a) * (static_cast<double>(i) / n)) > delta)
                        return true;
                return false;
            }

        }  // namespace

        std::string mm(double metres)
        {
            char buf[64];
            std::snprintf(buf, sizeof buf, "%.3f mm", metres * 1000.0 + 0.0);
            return buf;
        }

        std::string HoleFeature::describe() const
        {
            char a[96], o[96], buf[512];
            std::snprintf(buf, sizeof buf, "%s: axis %s at %s mm, %s, %s, depth %s", name.c_str(),
                          fmt3(a, sizeof a, openingDirection(), 1.0), fmt3(o, sizeof o, frame.translation(), 1000.0),
                          section.describe().c_str(), through ? "through" : "blind", mm(depth).c_str());
            return buf;
        }

        std::vector<CandidateAxis> candidateAxes(const TriangleMesh &mesh, double minFraction, std::size_t maxAxes)
        {
            std::vector<CandidateAxis> clusters;
            double total = 0.0;
            const double cosTol = std::cos(0.1 * M_PI / 180.0);
            for (const auto &t : mesh.triangles)
            {
                const Eigen::Vector3d n =
                    (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
                const double area = 0.5 * n.norm();
                if (!(area > 0.0))
                    continue;
                total += area;
                const Eigen::Vector3d a = canonical(n);
                bool found = false;
                for (auto &c : clusters)
                    if (std::abs(c.axis.dot(a)) >= cosTol)
                    {
                        c.axis = canonical(c.axis * c.area + (c.axis.dot(a) < 0 ? -a : a) * area);
                        c.area += area;
                        found = true;
                        break;
                    }
                if (!found)
                    clusters.push_back({a, area});
            }
            std::vector<CandidateAxis> out;
            for (const auto &c : clusters)
                if (c.area >= minFraction * total)
                    out.push_back(c);
            std::stable_sort(out.begin(), out.end(), [](const CandidateAxis &a, const CandidateAxis &b) { return a.area > b.area; });
            if (out.size() > maxAxes)
                out.resize(maxAxes);
            // The walls of a prism (or of a bore) are parallel to its axis: the direction least aligned with the
            // area-weighted normals is a candidate too, first, when it stands out (a tessellated cylinder whose caps
            // are small, a pen whose tip is a cone).
            Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
            for (const auto &t : mesh.triangles)
            {
                const Eigen::Vector3d n =
                    (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
                const double a = 0.5 * n.norm();
                if (a > 0.0)
                    cov += a * (n / (2.0 * a)) * (n / (2.0 * a)).transpose();
            }
            const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
            if (eig.info() == Eigen::Success && eig.eigenvalues()(0) < 0.5 * eig.eigenvalues()(1))
            {
                const Eigen::Vector3d a = canonical(eig.eigenvectors().col(0));
                bool known = false;
                for (const auto &c : out)
                    known = known || std::abs(c.axis.dot(a)) >= cosTol;
                if (!known)
                    out.insert(out.begin(), CandidateAxis{a, 0.0});
            }
            // Snap axes within 1e-9 of a coordinate axis onto it, so that generated and CAD parts give exact frames.
            for (auto &c : out)
                for (int i = 0; i < 3; ++i)
                    if (std::abs(std::abs(c.axis[i]) - 1.0) < 1e-9)
                        c.axis = Eigen::Vector3d::Unit(i);
            return out;
        }

        std::vector<HoleFeature> detectHoles(const TriangleMesh &mesh, const FeatureTolerances &tol)
        {
            const std::vector<CandidateAxis> axes = candidateAxes(mesh);
            if (axes.empty())
                throw FeatureError("the mesh has no planar face large enough to give a hole axis");
            std::vector<HoleFeature> holes;
            std::size_t openSlices = 0, slices = 0;
            for (const auto &axis : axes)
            {
                const AxisSlices s = sliceAlong(mesh, axis.axis, tol);
                openSlices += s.open;
                slices += s.mid.size();
                const std::size_t m = s.mid.size();
                // prismatic cavity loops per interval
                std::vector<std::vector<int>> cav(m);
                for (std::size_t k = 0; k < m; ++k)
                    for (std::size_t i = 0; i < s.mid[k].loops.size(); ++i)
                        if (!s.mid[k].outer[i] && findLoop(s.q1[k], s.mid[k].loops[i], false, tol) >= 0 &&
                            findLoop(s.q3[k], s.mid[k].loops[i], false, tol) >= 0)
                            cav[k].push_back(static_cast<int>(i));
                // runs of the same loop over consecutive intervals
                std::vector<std::vector<bool>> taken(m);
                for (std::size_t k = 0; k < m; ++k)
                    taken[k].assign(s.mid[k].loops.size(), false);
                for (std::size_t k0 = 0; k0 < m; ++k0)
                    for (int i0 : cav[k0])
                    {
                        if (taken[k0][i0])
                            continue;
                        taken[k0][i0] = true;
                        const Loop2D &loop = s.mid[k0].loops[i0];
                        std::size_t k1 = k0;
                        while (k1 + 1 < m)
                        {
                            int next = -1;
                            for (int j : cav[k1 + 1])
                                if (!taken[k1 + 1][j] && sameLoop(s.mid[k1 + 1].loops[j], loop, tol))
                                    next = j;
                            if (next < 0)
                                break;
                            taken[k1 + 1][next] = true;
                            ++k1;
                        }
                        const Eigen::Vector2d inside = interiorPoint(loop);
                        const bool openHi = k1 + 1 >= m || !s.mid[k1 + 1].inMaterial(inside);
                        const bool openLo = k0 == 0 || !s.mid[k0 - 1].inMaterial(inside);
                        if (!openHi && !openLo)
                            continue;  // a closed cavity
                        SectionFit fit = classifySection(loop, tol);
                        HoleFeature h;
                        h.through = openHi && openLo;
                        h.depth = s.hi[k1] - s.lo[k0];
                        const Eigen::Vector2d c = fit.center;
                        fit.center = Eigen::Vector2d::Zero();
                        Eigen::Isometry3d f = s.frame;
                        f.translation() = s.frame * Eigen::Vector3d(c.x(), c.y(), openHi ? s.hi[k1] : s.lo[k0]);
                        if (!openHi)
                        {
                            f.linear().col(1) = -f.linear().col(1);
                            f.linear().col(2) = -f.linear().col(2);
                            fit = fit.transformed(0.0, true);
                        }
                        h.frame = f;
                        h.section = fit;
                        holes.push_back(h);
                    }
            }
            if (holes.empty() && slices > 0 && openSlices * 2 > slices)
                throw FeatureError("the mesh is open: " + std::to_string(openSlices) + " of " + std::to_string(slices) +
                                   " cross-sections do not close, so no hole can be recognised");
            std::sort(holes.begin(), holes.end(), [](const HoleFeature &a, const HoleFeature &b) {
                const Eigen::Vector3d pa = a.frame.translation(), pb = b.frame.translation();
                for (int i = 0; i < 3; ++i)
                    if (std::abs(pa[i] - pb[i]) > 1e-6)
                        return pa[i] < pb[i];
                return a.depth < b.depth;
            });
            for (std::size_t i = 0; i < holes.size(); ++i)
                holes[i].name = "hole" + std::to_string(i + 1);
            return holes;
        }

        double verifyHole(const TriangleMesh &mesh, const DeclaredHole &hole, const FeatureTolerances &tol)
        {
            const std::string who = "hole '" + hole.name + "'";
            const Section2D &sec = hole.section;
            const double r = sec.circumradius();
            const double t = tol.length(r);
            // A declared circle is a polygon of its own segments: allow the facets of both tessellations.
            double delta = 2.0 * t;
            if (sec.kind == Section2D::Kind::Circle)
                delta += 2.0 * r * (1.0 - std::cos(M_PI / std::max(3, sec.sides)));
            const Eigen::Isometry3d inv = hole.frame.inverse();
            std::vector<double> z;
            for (const auto &v : mesh.vertices)
                z.push_back((inv * v).z());
            std::sort(z.begin(), z.end());
            std::vector<double> levels;  // as depths below the opening, increasing
            for (auto it = z.rbegin(); it != z.rend(); ++it)
                if (levels.empty() || levels.back() - (-*it) < -tol.absolute)
                    levels.push_back(-*it);
            const double bottom = -z.front();  // depth of the far side of the part
            const double weld = std::max(1e-9, 0.05 * tol.absolute);
            auto sliceAt = [&](double depth) { return sliceMesh(mesh, hole.frame, -depth, weld); };
            const Eigen::Vector2d centre(0, 0);
            const double eps = 4.0 * t;

            // The opening: nothing just outside it.
            {
                const Slice above = sliceAt(-eps);
                if (above.inMaterial(centre))
                    throw FeatureError(who + ": the opening is covered: material " + mm(eps) + " outside it");
            }
            if (!hole.through && !(hole.depth > 0.0))
                throw FeatureError(who + ": a blind hole needs a positive depth");
            const double limit = hole.through ? bottom : hole.depth;
            // Depths to check: near both ends of every level interval within (0, limit), and a uniform grid.
            std::vector<double> depths;
            std::vector<double> cuts{0.0};
            for (double l : levels)
                if (l > tol.absolute && l < limit - tol.absolute)
                    cuts.push_back(l);
            cuts.push_back(limit);
            for (std::size_t i = 0; i + 1 < cuts.size(); ++i)
            {
                const double a = cuts[i], b = cuts[i + 1], w = b - a;
                const double e = std::min(t, 0.25 * w);
                depths.push_back(a + e);
                depths.push_back(0.5 * (a + b));
                depths.push_back(b - e);
            }
            std::sort(depths.begin(), depths.end());
            double measured = limit;
            for (double d : depths)
            {
                const Slice s = sliceAt(d);
                if (s.inMaterial(centre))
                {
                    if (hole.through)
                        throw FeatureError(who + ": material at depth " + mm(d) + " on the axis: the hole is blind, not through");
                    throw FeatureError(who + ": material at depth " + mm(d) + " on the hole's axis");
                }
                const int in = innermost(s, centre);
                if (in < 0)
                {
                    if (hole.through && d > 0.0 && s.loops.empty())
                    {
                        measured = d;
                        break;  // past the far side of the part
                    }
                    throw FeatureError(who + ": no wall encloses the hole at depth " + mm(d) +
                                       " (the section is not surrounded by material there)");
                }
                for (std::size_t li = 0; li < s.loops.size(); ++li)
                {
                    const Loop2D &l = s.loops[li];
                    for (std::size_t k = 0; k < l.size(); ++k)
                        if (sec.convex ? segmentEnters(l[k], l[(k + 1) % l.size()], sec.vertices, delta)
                                       : segmentEntersNonConvex(l[k], l[(k + 1) % l.size()], sec, delta))
                        {
                            // how far the material reaches into the section (at the segment's deepest end)
                            const double reach = std::max({0.0, sec.signedDistance(l[k]), sec.signedDistance(l[(k + 1) % l.size()])});
                            throw FeatureError(who + ": material at depth " + mm(d) + ", reaching " + mm(reach) +
                                               " into the declared section (the section is larger than the hole there)");
                        }
                }
            }
            if (!hole.through)
            {
                const Slice below = sliceAt(hole.depth + eps);
                if (!below.inMaterial(centre))
                {
                    // Measure how far the hole really goes.
                    double d = hole.depth + eps;
                    for (double l : levels)
                        if (l > d)
                        {
                            const Slice s = sliceAt(0.5 * (d + l));
                            if (s.inMaterial(centre) || s.loops.empty())
                                break;
                            d = l;
                        }
                    const bool through = sliceAt(std::min(bottom + eps, d + eps)).loops.empty() || d >= bottom - tol.absolute;
                    throw FeatureError(who + ": no floor at the declared depth " + mm(hole.depth) + ": the hole goes on to " +
                                       (through ? "the far side of the part (it is a through hole)" : mm(d)));
                }
            }
            return measured;
        }

        PegFeature inferPeg(const TriangleMesh &mesh, const FeatureTolerances &tol)
        {
            const std::vector<CandidateAxis> axes = candidateAxes(mesh);
            if (axes.empty())
                throw FeatureError("the mesh has no planar face large enough to give a prism axis");
            struct Best
            {
                double length = -1.0;
                std::size_t axis = 0, k0 = 0, k1 = 0;
                int loop = -1;
            };
            std::vector<Best> perAxis;
            std::vector<AxisSlices> all;
            for (std::size_t a = 0; a < axes.size(); ++a)
            {
                all.push_back(sliceAlong(mesh, axes[a].axis, tol));
                const AxisSlices &s = all.back();
                Best best;
                best.axis = a;
                const std::size_t m = s.mid.size();
                auto single = [&](std::size_t k) {
                    const Slice &sl = s.mid[k];
                    if (sl.loops.size() != 1 || !sl.outer[0] || sl.openChains > 0)
                        return false;
                    return findLoop(s.q1[k], sl.loops[0], true, tol) >= 0 && findLoop(s.q3[k], sl.loops[0], true, tol) >= 0;
                };
                for (std::size_t k0 = 0; k0 < m; ++k0)
                {
                    if (!single(k0))
                        continue;
                    std::size_t k1 = k0;
                    while (k1 + 1 < m && single(k1 + 1) && sameLoop(s.mid[k1 + 1].loops[0], s.mid[k0].loops[0], tol))
                        ++k1;
                    const double len = s.hi[k1] - s.lo[k0];
                    if (len > best.length)
                    {
                        best.length = len;
                        best.k0 = k0;
                        best.k1 = k1;
                        best.loop = 0;
                    }
                    k0 = k1;
                }
                perAxis.push_back(best);
            }
            std::stable_sort(perAxis.begin(), perAxis.end(), [](const Best &a, const Best &b) { return a.length > b.length; });
            if (perAxis.empty() || perAxis[0].length <= 0.0)
                throw FeatureError("no axis of the mesh has a constant cross-section: it is not a prism-like peg");
            const double t = tol.length(meshSize(mesh));
            if (perAxis.size() > 1 && perAxis[1].length > 0.0 && perAxis[0].length - perAxis[1].length <= 4.0 * t)
            {
                char a[96], b[96];
                throw AmbiguousAxisError("the prism axis is ambiguous: the cross-section is constant over " + mm(perAxis[0].length) +
                                   " along " + fmt3(a, sizeof a, axes[perAxis[0].axis].axis, 1.0) + " and over " +
                                   mm(perAxis[1].length) + " along " + fmt3(b, sizeof b, axes[perAxis[1].axis].axis, 1.0) +
                                   " (give the body 'elements' and 'semantics: {shape}')");
            }
            const Best &b = perAxis[0];
            const AxisSlices &s = all[b.axis];
            PegFeature peg;
            peg.axis = axes[b.axis].axis;
            SectionFit fit = classifySection(s.mid[b.k0].loops[0], tol);
            const Eigen::Vector2d c = fit.center;
            fit.center = Eigen::Vector2d::Zero();
            peg.section = fit;
            peg.prismLength = b.length;
            peg.length = s.zMax - s.zMin;
            const double runLo = s.lo[b.k0], runHi = s.hi[b.k1];
            peg.sectionFrame = s.frame;
            peg.sectionFrame.translation() = s.frame * Eigen::Vector3d(c.x(), c.y(), 0.5 * (runLo + runHi));
            peg.origin = peg.sectionFrame.translation();
            const double extLo = runLo - s.zMin, extHi = s.zMax - runHi;
            peg.pointingDirection = extHi > extLo + 4.0 * t ? peg.axis : Eigen::Vector3d(-peg.axis);
            double rot = fit.rotation;
            if (fit.kind == SectionFit::Kind::Convex || fit.kind == SectionFit::Kind::NonConvex)
            {
                std::size_t far = 0;
                for (std::size_t i = 0; i < fit.outline.size(); ++i)
                    if (fit.outline[i].norm() > fit.outline[far].norm() + t)
                        far = i;
                rot = std::atan2(fit.outline[far].y(), fit.outline[far].x());
            }
            peg.symmetricVector = s.frame.linear() * Eigen::Vector3d(std::cos(rot), std::sin(rot), 0.0);
            peg.shape = fit.shapeName();
            return peg;
        }
    }  // namespace features
}  // namespace ompl_semantic
