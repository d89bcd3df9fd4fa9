#pragma once

#include <QtGlobal>

namespace sema::bench {

// splitmix64: tiny, fast and the same on every platform and standard library,
// so a seed names the same model and the same edits everywhere.
class Rng
{
public:
    explicit Rng(quint64 seed)
        : m_state(seed)
    {}
    quint64 next()
    {
        quint64 z = (m_state += 0x9E3779B97F4A7C15ULL);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
        return z ^ (z >> 31);
    }
    // Uniform in [0, n); n > 0. The modulo bias is negligible for n ≪ 2^64.
    qint64 below(qint64 n) { return qint64(next() % quint64(n)); }
    bool chance(double p) { return double(next() >> 11) * 0x1.0p-53 < p; }

private:
    quint64 m_state;
};

} // namespace sema::bench
