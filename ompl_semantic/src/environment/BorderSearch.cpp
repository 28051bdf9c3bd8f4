#include "BorderSearch.h"

#include <algorithm>

#include <boost/graph/exception.hpp>

namespace ompl_semantic::detail
{
    BorderSearch::BorderSearch(const std::vector<Border> &borders, const std::vector<std::vector<int>> &placeBorders,
                               const std::function<double(int)> &placeCost)
      : borders_(borders)
      , placeBorders_(placeBorders)
      , placeCost_(placeCost)
      , s_(borders.size())
      , g_(borders.size() + 1)
      , dist_(borders.size() + 2, kInf)
      , pred_(borders.size() + 2)
      , inHeap_(borders.size() + 2, 0)
      , colour_(borders.size() + 2, Colour::White)
      , queue_(boost::make_iterator_property_map(dist_.begin(), boost::identity_property_map()),
               boost::make_iterator_property_map(inHeap_.begin(), boost::identity_property_map()), std::less<double>())
    {
        for (std::size_t v = 0; v < pred_.size(); ++v)
            pred_[v] = v;
    }

    std::vector<int> BorderSearch::run(const Eigen::Vector3d &start, int startPlace, const Eigen::Vector3d &goal, int goalPlace)
    {
        dist_[s_] = 0.0;
        colour_[s_] = Colour::Gray;
        queue_.push(s_);
        while (!queue_.empty())
        {
            const std::size_t u = queue_.top();
            queue_.pop();
            if (u == g_)
                break;
            if (u == s_)
            {
                for (int b : bordersAt(startPlace))
                    relax(u, static_cast<std::size_t>(b), (borders_[b].center - start).norm() * cost(startPlace));
            }
            else
                expandBorder(u, start, startPlace, goal, goalPlace);
            colour_[u] = Colour::Black;
        }
        if (pred_[g_] == g_)
            return {};
        std::vector<int> path;
        for (std::size_t v = pred_[g_]; v != s_; v = pred_[v])
            path.insert(path.begin(), static_cast<int>(v));
        return path;
    }

    const std::vector<int> &BorderSearch::bordersAt(int place) const
    {
        static const std::vector<int> none;
        return place >= 0 && place < static_cast<int>(placeBorders_.size()) ? placeBorders_[static_cast<std::size_t>(place)]
                                                                             : none;
    }

    double BorderSearch::cost(int place)
    {
        auto it = costs_.find(place);
        if (it == costs_.end())
            it = costs_.emplace(place, placeCost_(place)).first;
        return it->second;
    }

    void BorderSearch::expandBorder(std::size_t u, const Eigen::Vector3d &start, int startPlace, const Eigen::Vector3d &goal,
                                    int goalPlace)
    {
        const Border &bu = borders_[u];
        const int lo = std::min(bu.placeA, bu.placeB), hi = std::max(bu.placeA, bu.placeB);
        for (int p : {lo, hi})
        {
            if (p == hi && hi == lo)
                break;
            for (int w : bordersAt(p))
                if (w != static_cast<int>(u))
                    relax(u, static_cast<std::size_t>(w), (bu.center - borders_[w].center).norm() * cost(p));
        }
        const auto &sb = bordersAt(startPlace), &gb = bordersAt(goalPlace);
        if (std::binary_search(sb.begin(), sb.end(), static_cast<int>(u)))
            relax(u, s_, (bu.center - start).norm() * cost(startPlace));
        if (std::binary_search(gb.begin(), gb.end(), static_cast<int>(u)))
            relax(u, g_, (bu.center - goal).norm() * cost(goalPlace));
    }

    void BorderSearch::relax(std::size_t u, std::size_t v, double w)
    {
        if (w < 0.0)
            throw boost::negative_edge();
        const double through = (dist_[u] == kInf || w == kInf) ? kInf : dist_[u] + w;
        if (colour_[v] == Colour::White)
        {
            if (through < dist_[v])
            {
                dist_[v] = through;
                pred_[v] = u;
            }
            colour_[v] = Colour::Gray;
            queue_.push(v);
        }
        else if (colour_[v] == Colour::Gray && through < dist_[v])
        {
            dist_[v] = through;
            pred_[v] = u;
            queue_.update(v);
        }
    }
}  // namespace ompl_semantic::detail
