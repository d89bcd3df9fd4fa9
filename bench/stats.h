#pragma once

// Timing summaries shared by the benchmark drivers.
#include <QList>

#include <algorithm>
#include <cmath>

namespace sema::bench {

struct Summary
{
    int n = 0;
    double median = 0, p95 = 0, max = 0, mean = 0;
};

inline Summary summarize(QList<double> v)
{
    Summary s;
    s.n = int(v.size());
    if (v.isEmpty())
        return s;
    std::sort(v.begin(), v.end());
    s.median = v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
    s.p95 = v[qMax<qsizetype>(0, qsizetype(std::ceil(0.95 * double(v.size()))) - 1)];
    s.max = v.last();
    double sum = 0;
    for (double x : std::as_const(v))
        sum += x;
    s.mean = sum / double(v.size());
    return s;
}

} // namespace sema::bench
