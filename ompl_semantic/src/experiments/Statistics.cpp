#include "ompl_semantic/experiments/Statistics.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <sstream>

namespace ompl_semantic::campaign
{
    double median(std::vector<double> v)
    {
        if (v.empty())
            return std::nan("");
        std::sort(v.begin(), v.end());
        const std::size_t n = v.size();
        return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    }

    double maximum(const std::vector<double> &v)
    {
        return v.empty() ? std::nan("") : *std::max_element(v.begin(), v.end());
    }

    double quantile(std::vector<double> v, double q)
    {
        if (v.empty())
            return std::nan("");
        std::sort(v.begin(), v.end());
        const double pos = q * (v.size() - 1);
        const std::size_t i = static_cast<std::size_t>(std::floor(pos));
        const double f = pos - i;
        return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
    }

    std::string fixed(double v, int precision)
    {
        if (std::isnan(v))
            return "-";
        std::ostringstream s;
        s << std::fixed << std::setprecision(precision) << v;
        return s.str();
    }

    double number(const ompl::tools::Benchmark::RunProperties &run, const std::string &key)
    {
        auto it = run.find(key);
        return it == run.end() ? std::nan("") : std::strtod(it->second.c_str(), nullptr);
    }
} // namespace ompl_semantic::campaign
