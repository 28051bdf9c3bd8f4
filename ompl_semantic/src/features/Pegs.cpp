#include "ompl_semantic/features/Pegs.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>

#include "ompl_semantic/features/detail/AxisSlices.h"

namespace ompl_semantic
{
    namespace features
    {
        namespace
        {
            /** Vertex levels of a declared peg: at most this many intervals are checked (as sliceAlong). */
            constexpr std::size_t kMaxIntervals = 96;
            /** A walk measuring how far a section goes on stops after this many levels. */
            constexpr int kMaxWalk = 400;

            /** Signed distance from \a p to a loop's outline, positive inside. */
            double loopSignedDistance(const Loop2D &l, const Eigen::Vector2d &p)
            {
                const double d = distanceToLoop(l, p);
                return loopContains(l, p) ? d : -d;
            }

            /** The largest value of \a f over the outline of \a poly, sampled along each edge every \a step (at most
                64 samples an edge, its ends included): a notch narrower than 1/64 of an edge can be missed. */
            double maxAlong(const std::vector<Eigen::Vector2d> &poly,
                            const std::function<double(const Eigen::Vector2d &)> &f, double step)
            {
                double best = -std::numeric_limits<double>::infinity();
                for (std::size_t i = 0; i < poly.size(); ++i)
                {
                    const Eigen::Vector2d &a = poly[i], &b = poly[(i + 1) % poly.size()];
                    const int n =
                        static_cast<int>(std::clamp(std::ceil((b - a).norm() / std::max(step, 1e-12)), 1.0, 64.0));
                    for (int k = 0; k < n; ++k)
                        best = std::max(best, f(a + (b - a) * (static_cast<double>(k) / n)));
                }
                return best;
            }

            /** How far a loop reaches outside a section (negative when it lies inside). */
            double beyond(const Loop2D &loop, const Section2D &sec, double step)
            {
                return maxAlong(
                    loop, [&](const Eigen::Vector2d &p) { return -sec.signedDistance(p); }, step);
            }

            /** How far a loop reaches into a section (negative when it stays outside). */
            double into(const Loop2D &loop, const Section2D &sec, double step)
            {
                return maxAlong(
                    loop, [&](const Eigen::Vector2d &p) { return sec.signedDistance(p); }, step);
            }

            /** How far the section's outline lies outside a material loop (negative when the loop covers it). */
            double uncovered(const Section2D &sec, const Loop2D &loop, double step)
            {
                return maxAlong(
                    sec.vertices, [&](const Eigen::Vector2d &p) { return -loopSignedDistance(loop, p); }, step);
            }

            /** Checks one declared peg (see verifyPeg); depths d are along the frame's +z, from the tip face. */
            class PegVerifier
            {
            public:
                PegVerifier(const TriangleMesh &mesh, const DeclaredPeg &peg, const FeatureTolerances &tol)
                    : mesh_(mesh), peg_(peg), tol_(tol), who_("peg '" + peg.name + "'"), sec_(peg.section)
                {
                    r_ = sec_.circumradius();
                    t_ = tol.length(r_);
                    // A declared circle is a polygon of its own segments: allow its facets, as verifyHole does.
                    delta_ = 2.0 * t_;
                    if (sec_.kind == Section2D::Kind::Circle)
                        delta_ += 2.0 * r_ * (1.0 - std::cos(M_PI / std::max(3, sec_.sides)));
                    eps_ = 4.0 * t_;
                    // The section's centre may lie outside its material (a U): test material at a point inside it.
                    anchor_ = sec_.vertices.size() >= 3 ? interiorPoint(sec_.vertices) : Eigen::Vector2d::Zero();
                    axisWords_ = anchor_.norm() <= t_ ? std::string("on the peg's axis")
                                                      : "at (" + mm(anchor_.x()) + ", " + mm(anchor_.y()) +
                                                            ") of the section (inside it; its centre is not)";
                    weld_ = std::max(1e-9, 0.05 * tol.absolute);
                    const Eigen::Isometry3d inv = peg.frame.inverse();
                    for (const auto &v : mesh.vertices)
                        levels_.push_back((inv * v).z());
                    std::sort(levels_.begin(), levels_.end());
                    levels_.erase(std::unique(levels_.begin(), levels_.end(),
                                              [&](double a, double b) { return b - a <= tol.absolute; }),
                                  levels_.end());
                }

                PegCheck run() const
                {
                    if (levels_.empty())
                        throw FeatureError(who_ + ": the mesh is empty");
                    if (!(peg_.length > 0.0))
                        throw FeatureError(who_ + ": a peg needs a positive length");
                    if (!(r_ > 0.0))
                        throw FeatureError(who_ + ": the section is empty");
                    checkTip();
                    for (double d : depths())
                        checkSlice(d);
                    return behindBase();
                }

            private:
                Slice at(double d) const { return sliceMesh(mesh_, peg_.frame, d, weld_); }

                /** A declared circle against a tessellated one in the mesh: allow the mesh's facets too. */
                double narrowAllowance(const Loop2D &loop) const
                {
                    double a = delta_;
                    if (sec_.kind == Section2D::Kind::Circle && static_cast<int>(loop.size()) >= tol_.circleSides)
                        a += r_ * (1.0 - std::cos(M_PI / static_cast<double>(loop.size())));
                    return a;
                }

                /** The material loop around the anchor of \a s, or null. */
                const Loop2D *around(const Slice &s) const
                {
                    return s.inMaterial(anchor_) ? &s.loops[detail::innermost(s, anchor_)] : nullptr;
                }

                /** At depth \a d the material loop around the anchor is \a ref (as detectPegs compares loops). */
                bool unchanged(double d, const Loop2D &ref) const
                {
                    const Slice s = at(d);
                    const Loop2D *l = around(s);
                    return l && detail::sameLoop(*l, ref, tol_);
                }

                /** The measured section at \a from (seen from inside the peg) goes on over the whole next level
                    interval in direction \a sign: then the declared end is not where the section ends. */
                bool goesOn(double from, int sign, Loop2D &ref) const
                {
                    const Slice inside = at(from - sign * std::min(t_, 0.25 * peg_.length));
                    const Loop2D *l = around(inside);
                    if (!l)
                        return false;
                    ref = *l;
                    double next = std::numeric_limits<double>::quiet_NaN();
                    for (double v : levels_)
                        if (sign * (v - from) > tol_.absolute && !(sign * (v - next) >= 0.0))
                            next = v;
                    if (std::isnan(next))
                        return unchanged(from + sign * eps_, ref);
                    const double e = std::min(t_, 0.25 * std::abs(next - from));
                    return unchanged(0.5 * (from + next), ref) && unchanged(next - sign * e, ref);
                }

                /** From \a from, level by level in direction \a sign, while \a pred holds at the middle of each level
                    interval: the last level reached (or the last level of the mesh). */
                double walk(double from, int sign, const std::function<bool(double)> &pred) const
                {
                    double cur = from;
                    int steps = 0;
                    auto step = [&](double l)
                    {
                        if (sign * (l - cur) <= tol_.absolute)
                            return true;
                        if (++steps > kMaxWalk || !pred(0.5 * (cur + l)))
                            return false;
                        cur = l;
                        return true;
                    };
                    if (sign > 0)
                    {
                        for (double l : levels_)
                            if (!step(l))
                                break;
                    }
                    else
                        for (auto it = levels_.rbegin(); it != levels_.rend(); ++it)
                            if (!step(*it))
                                break;
                    return cur;
                }

                /** The middle of the level interval that starts at \a from in direction \a sign (\a from + sign eps
                    when there is none): a lead-in or a tail that starts at a level shows there, not within eps. */
                double probe(double from, int sign) const
                {
                    double next = std::numeric_limits<double>::quiet_NaN();
                    for (double l : levels_)
                        if (sign * (l - from) > tol_.absolute && !(sign * (l - next) >= 0.0))
                            next = l;
                    return std::isnan(next) ? from + sign * eps_ : 0.5 * (from + next);
                }

                void checkTip() const
                {
                    const Slice s = at(-eps_);
                    Loop2D ref;
                    if (goesOn(0.0, -1, ref))
                    {
                        const double out = walk(0.0, -1, [&](double d) { return unchanged(d, ref); });
                        throw FeatureError(who_ + ": the section goes on beyond the declared tip face: the tip is " +
                                           mm(-out) + " further out");
                    }
                    for (const auto &l : s.loops)
                    {
                        // over the section: bounding the material at the anchor (not a shroud's outer loop), or inside
                        // it
                        const bool over =
                            (s.inMaterial(anchor_) && loopContains(l, anchor_)) || into(l, sec_, delta_) > delta_;
                        const double out = beyond(l, sec_, delta_);
                        if (over && out > delta_)
                            throw FeatureError(who_ + ": material " + mm(eps_) +
                                               " beyond the tip face covers the declared section (it reaches " +
                                               mm(out) + " beyond it): there is no free tip face there");
                    }
                }

                /** Near both ends of every level interval in (0, length) and at its middle. */
                std::vector<double> depths() const
                {
                    std::vector<double> cuts{0.0};
                    for (double l : levels_)
                        if (l > tol_.absolute && l < peg_.length - tol_.absolute)
                            cuts.push_back(l);
                    cuts.push_back(peg_.length);
                    if (cuts.size() > kMaxIntervals + 1)
                    {
                        cuts.clear();
                        for (std::size_t i = 0; i <= kMaxIntervals; ++i)
                            cuts.push_back(peg_.length * static_cast<double>(i) / kMaxIntervals);
                    }
                    std::vector<double> out;
                    for (std::size_t i = 0; i + 1 < cuts.size(); ++i)
                    {
                        const double a = cuts[i], b = cuts[i + 1], e = std::min(t_, 0.25 * (b - a));
                        out.insert(out.end(), {a + e, 0.5 * (a + b), b - e});
                    }
                    return out;
                }

                void checkSlice(double d) const
                {
                    const Slice s = at(d);
                    const std::string where = who_ + ": at " + mm(d) + " behind the tip ";
                    if (!s.inMaterial(anchor_))
                    {
                        const double start = walk(d, 1, [&](double z) { return !at(z).inMaterial(anchor_); });
                        const bool found = start < levels_.back() - tol_.absolute;
                        throw FeatureError(where + "there is no material " + axisWords_ +
                                           (found ? " (material there starts " + mm(start) + " behind the tip)" : ""));
                    }
                    const int in = detail::innermost(s, anchor_);
                    const Loop2D &l = s.loops[in];
                    const double out = beyond(l, sec_, delta_);
                    if (out > delta_)
                        throw FeatureError(where + "the material reaches " + mm(out) + " beyond the declared section");
                    const double gap = uncovered(sec_, l, delta_);
                    if (gap > narrowAllowance(l))
                        throw FeatureError(where + "the section is narrower than declared: the declared outline lies " +
                                           mm(gap) + " outside the material");
                    for (std::size_t j = 0; j < s.loops.size(); ++j)
                    {
                        const double inside = j == static_cast<std::size_t>(in) ? 0.0 : into(s.loops[j], sec_, delta_);
                        if (inside > delta_)
                            throw FeatureError(where + "another boundary lies " + mm(inside) +
                                               " inside the declared section (a cavity or a second part)");
                    }
                }

                PegCheck behindBase() const
                {
                    const double d = peg_.length + eps_;
                    const Slice s = at(d);
                    Loop2D ref;
                    if (goesOn(peg_.length, 1, ref))
                    {
                        const double end = walk(peg_.length, 1, [&](double z) { return unchanged(z, ref); });
                        throw FeatureError(who_ + ": the section goes on unchanged past the declared length " +
                                           mm(peg_.length) + ": the peg is " + mm(end) + " long");
                    }
                    // Material beyond the measured section (just inside the tip, as detectPegs compares with the loop
                    // where its run starts; not the declared one, whose facets are allowed for), just behind the base
                    // and in the middle of the next level interval: a chamfer or a fillet at the base widens by less
                    // than the tolerance within eps.
                    PegCheck c;
                    const Slice inside = at(std::min(t_, 0.25 * peg_.length));
                    const Loop2D *base = around(inside);
                    if (!base)
                        return c; // checkSlice has reported it
                    const double margin = 4.0 * tol_.length(detail::loopReach(*base));
                    for (const Slice &b : {s, at(probe(peg_.length, 1))})
                        for (const auto &l : b.loops)
                            c.shoulder = c.shoulder ||
                                         maxAlong(
                                             l, [&](const Eigen::Vector2d &p) { return -loopSignedDistance(*base, p); },
                                             delta_) > margin;
                    return c;
                }

                const TriangleMesh &mesh_;
                const DeclaredPeg &peg_;
                const FeatureTolerances &tol_;
                const std::string who_;
                const Section2D &sec_;
                double r_ = 0.0, t_ = 0.0, delta_ = 0.0, eps_ = 0.0, weld_ = 0.0;
                Eigen::Vector2d anchor_{0, 0};
                std::string axisWords_;
                std::vector<double> levels_; ///< frame z of the vertices, increasing, one per tolerance
            };

            /** A constant run of one loop found along one axis from one end of the slice stack. */
            struct Run
            {
                std::size_t k0 = 0, k1 = 0; ///< interval indices of the run, k0 <= k1
                Loop2D loop;                ///< in the axis frame's xy
                bool shoulder = false;
                double leadIn = 0.0, tail = 0.0; ///< lengths of the tapers beyond the tip and behind the base
            };

            /** Finds the runs of one axis (see detectPegs). Intervals are indexed from the end being walked. */
            class RunFinder
            {
            public:
                RunFinder(const detail::AxisSlices &s, const FeatureTolerances &tol)
                    : s_(s), tol_(tol), m_(s.mid.size())
                {
                    constant_.resize(m_);
                    solid_.resize(m_);
                    for (std::size_t k = 0; k < m_; ++k)
                    {
                        const Slice &sl = s.mid[k];
                        for (std::size_t i = 0; i < sl.loops.size(); ++i)
                        {
                            constant_[k].push_back(detail::findLoop(s.q1[k], sl.loops[i], sl.outer[i], tol) >= 0 &&
                                                   detail::findLoop(s.q3[k], sl.loops[i], sl.outer[i], tol) >= 0);
                            // no cavity inside: loops do not cross, so a smaller cavity with a vertex inside is inside
                            bool solid = sl.outer[i];
                            for (std::size_t j = 0; j < sl.loops.size() && solid; ++j)
                                solid = sl.outer[j] || j == i ||
                                        std::abs(loopArea(sl.loops[j])) >= std::abs(loopArea(sl.loops[i])) ||
                                        !loopContains(sl.loops[i], sl.loops[j].front());
                            solid_[k].push_back(solid);
                        }
                    }
                }

                std::vector<Run> find(bool low) const
                {
                    std::vector<Run> runs;
                    for (std::size_t j0 = 0; j0 < m_; ++j0)
                    {
                        const std::size_t k = idx(j0, low);
                        for (std::size_t i = 0; i < s_.mid[k].loops.size(); ++i)
                        {
                            if (!constant_[k][i] || !solid_[k][i])
                                continue;
                            Run r;
                            r.loop = s_.mid[k].loops[i];
                            if (!tipFree(j0, low, r.loop))
                                continue;
                            std::size_t j1 = j0;
                            while (j1 + 1 < m_ && match(idx(j1 + 1, low), r.loop) >= 0)
                                ++j1;
                            r.k0 = std::min(k, idx(j1, low));
                            r.k1 = std::max(k, idx(j1, low));
                            r.shoulder = j1 + 1 < m_ && surrounded(s_.mid[idx(j1 + 1, low)], r.loop);
                            if (!r.shoulder && !wholeBody(r))
                                continue;
                            r.leadIn = low ? s_.lo[r.k0] - s_.lo.front() : s_.hi.back() - s_.hi[r.k1];
                            r.tail = low ? s_.hi.back() - s_.hi[r.k1] : s_.lo[r.k0] - s_.lo.front();
                            runs.push_back(r);
                        }
                    }
                    return runs;
                }

            private:
                std::size_t idx(std::size_t j, bool low) const { return low ? j : m_ - 1 - j; }
                double margin(const Loop2D &l) const { return 4.0 * tol_.length(detail::loopReach(l)); }

                /** A constant solid loop of interval \a k that is \a l, or -1. */
                int match(std::size_t k, const Loop2D &l) const
                {
                    for (std::size_t i = 0; i < s_.mid[k].loops.size(); ++i)
                        if (constant_[k][i] && solid_[k][i] && detail::sameLoop(s_.mid[k].loops[i], l, tol_))
                            return static_cast<int>(i);
                    return -1;
                }

                /** Some of loop \a i of \a s lies over the region of \a l: a vertex inside it, or the loop bounds the
                    material over its interior point (a shroud's outer loop around a pin bounds a cavity there). */
                bool overlaps(const Slice &s, std::size_t i, const Loop2D &l) const
                {
                    const Eigen::Vector2d p = interiorPoint(l);
                    if (s.outer[i] && detail::innermost(s, p) == static_cast<int>(i))
                        return true;
                    for (const auto &v : s.loops[i])
                        if (loopContains(l, v) && distanceToLoop(l, v) > margin(l))
                            return true;
                    return false;
                }

                /** Every vertex of \a a lies within \a l (to the margin). */
                bool within(const Loop2D &a, const Loop2D &l) const
                {
                    for (const auto &v : a)
                        if (!loopContains(l, v) && distanceToLoop(l, v) > margin(l))
                            return false;
                    return true;
                }

                /** Beyond the tip (the intervals before \a j0 from the end) nothing lies over \a l but tapers within
                 * it. */
                bool tipFree(std::size_t j0, bool low, const Loop2D &l) const
                {
                    for (std::size_t j = 0; j < j0; ++j)
                    {
                        const std::size_t k = idx(j, low);
                        for (std::size_t i = 0; i < s_.mid[k].loops.size(); ++i)
                            if (overlaps(s_.mid[k], i, l) && (constant_[k][i] || !within(s_.mid[k].loops[i], l)))
                                return false;
                    }
                    return true;
                }

                /** The loop of \a next around \a l is material that surrounds \a l with a margin (a shoulder). */
                bool surrounded(const Slice &next, const Loop2D &l) const
                {
                    const int b = detail::innermost(next, interiorPoint(l));
                    if (b < 0 || !next.outer[b])
                        return false;
                    const Loop2D &outer = next.loops[b];
                    for (const auto &v : l)
                        if (!loopContains(outer, v) || distanceToLoop(outer, v) <= margin(l))
                            return false;
                    return true;
                }

                /** The run is the only loop of its intervals, and every other interval is a taper within it. */
                bool wholeBody(const Run &r) const
                {
                    for (std::size_t k = 0; k < m_; ++k)
                    {
                        const bool inRun = k >= r.k0 && k <= r.k1;
                        if (inRun && s_.mid[k].loops.size() != 1)
                            return false;
                        if (inRun)
                            continue;
                        for (std::size_t i = 0; i < s_.mid[k].loops.size(); ++i)
                            if (constant_[k][i] || !within(s_.mid[k].loops[i], r.loop))
                                return false;
                    }
                    return true;
                }

                const detail::AxisSlices &s_;
                const FeatureTolerances &tol_;
                const std::size_t m_;
                std::vector<std::vector<bool>> constant_, solid_; ///< per interval, per loop of its middle slice
            };

            /** The peg of a run: its frame per the DeclaredPeg convention and its section in that frame. */
            DetectedPeg pegOfRun(const detail::AxisSlices &s, const Eigen::Vector3d &axis, const Run &r, bool low,
                                 const FeatureTolerances &tol)
            {
                const SectionFit inAxis = classifySection(r.loop, tol);
                const double tipZ = low ? s.lo[r.k0] : s.hi[r.k1];
                const Eigen::Vector3d tip = s.frame * Eigen::Vector3d(inAxis.center.x(), inAxis.center.y(), tipZ);
                DetectedPeg p;
                p.frame = frameFromAxis(low ? axis : Eigen::Vector3d(-axis), tip);
                Loop2D mapped;
                for (const auto &v : r.loop)
                    mapped.push_back((p.frame.inverse() * (s.frame * Eigen::Vector3d(v.x(), v.y(), tipZ))).head<2>());
                p.section = classifySection(mapped, tol);
                p.section.center = Eigen::Vector2d::Zero();
                p.length = s.hi[r.k1] - s.lo[r.k0];
                p.shoulder = r.shoulder;
                return p;
            }
        } // namespace

        PegCheck verifyPeg(const TriangleMesh &mesh, const DeclaredPeg &peg, const FeatureTolerances &tol)
        {
            return PegVerifier(mesh, peg, tol).run();
        }

        std::string DetectedPeg::describe() const
        {
            char a[96], o[96], buf[512];
            // rounding noise of the frames (1e-16 m) printed as 0
            const Eigen::Vector3d tip =
                frame.translation().unaryExpr([](double v) { return std::abs(v) < 1e-12 ? 0.0 : v; });
            const Eigen::Vector3d dir = direction().unaryExpr([](double v) { return std::abs(v) < 1e-12 ? 0.0 : v; });
            std::snprintf(buf, sizeof buf, "%s: axis %s tip at %s mm, %s, length %s, %s", name.c_str(),
                          detail::fmt3(a, sizeof a, dir, 1.0), detail::fmt3(o, sizeof o, tip, 1000.0),
                          section.describe().c_str(), mm(length).c_str(), shoulder ? "on a shoulder" : "no shoulder");
            return buf;
        }

        DeclaredPeg DetectedPeg::declared() const
        {
            DeclaredPeg d;
            d.name = name;
            d.frame = frame;
            d.section = section.toSection2D();
            d.length = length;
            return d;
        }

        std::vector<DetectedPeg> detectPegs(const TriangleMesh &mesh, const FeatureTolerances &tol)
        {
            const std::vector<CandidateAxis> axes = candidateAxes(mesh);
            if (axes.empty())
                throw FeatureError("the mesh has no planar face large enough to give a peg axis");
            std::vector<DetectedPeg> pegs;
            // Whole-body prisms: only along the axis (or axes, within the tolerance) of the longest run.
            std::vector<std::pair<double, DetectedPeg>> whole;
            for (std::size_t a = 0; a < axes.size(); ++a)
            {
                const detail::AxisSlices s = detail::sliceAlong(mesh, axes[a].axis, tol);
                const RunFinder finder(s, tol);
                for (bool low : {true, false})
                    for (const Run &r : finder.find(low))
                    {
                        if (r.shoulder)
                        {
                            pegs.push_back(pegOfRun(s, axes[a].axis, r, low, tol));
                            continue;
                        }
                        if (!low)
                            continue; // a whole body is found from both ends: the low pass decides
                        const double len = s.hi[r.k1] - s.lo[r.k0];
                        whole.emplace_back(len, pegOfRun(s, axes[a].axis, r, true, tol));
                        // The ends differ when one has a longer lead-in (a tip, a chamfer): then both are pegs.
                        if (std::abs(r.leadIn - r.tail) > 4.0 * tol.length(detail::loopReach(r.loop)))
                            whole.emplace_back(len, pegOfRun(s, axes[a].axis, r, false, tol));
                    }
            }
            double longest = 0.0;
            for (const auto &w : whole)
                longest = std::max(longest, w.first);
            const double t = 4.0 * tol.length(mesh.bounds().sizes().norm());
            for (const auto &w : whole)
                if (w.first >= longest - t)
                    pegs.push_back(w.second);
            std::sort(pegs.begin(), pegs.end(),
                      [](const DetectedPeg &a, const DetectedPeg &b)
                      {
                          const Eigen::Vector3d pa = a.frame.translation(), pb = b.frame.translation();
                          for (int i = 0; i < 3; ++i)
                              if (std::abs(pa[i] - pb[i]) > 1e-6)
                                  return pa[i] < pb[i];
                          const Eigen::Vector3d da = a.direction(), db = b.direction();
                          for (int i = 0; i < 3; ++i)
                              if (std::abs(da[i] - db[i]) > 1e-9)
                                  return da[i] < db[i];
                          return false;
                      });
            for (std::size_t i = 0; i < pegs.size(); ++i)
                pegs[i].name = "peg" + std::to_string(i + 1);
            return pegs;
        }
    } // namespace features
} // namespace ompl_semantic
