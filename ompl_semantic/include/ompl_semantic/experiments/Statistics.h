#pragma once
// The order statistics and number formats of the campaign report (also used by the task reports, tasks/).

#include <string>
#include <vector>

#include <ompl/tools/benchmark/Benchmark.h>

namespace ompl_semantic::campaign
{
    /** \brief The median; NaN for no values. */
    double median(std::vector<double> v);

    /** \brief The maximum; NaN for no values. */
    double maximum(const std::vector<double> &v);

    /** \brief The \a q quantile, linear between order statistics; NaN for no values. */
    double quantile(std::vector<double> v, double q);

    /** \brief \a v with \a precision decimals; "-" for NaN. */
    std::string fixed(double v, int precision);

    /** \brief A run property as a number; NaN when the run lacks it. */
    double number(const ompl::tools::Benchmark::RunProperties &run, const std::string &key);
} // namespace ompl_semantic::campaign
