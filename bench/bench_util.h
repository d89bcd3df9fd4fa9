#pragma once

// What sema-bench's driver and stages share: output, timing, failing.
#include "model/model.h"
#include "stats.h"
#include "util/result.h"

#include <QElapsedTimer>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>

#include <cstdlib>

namespace sema::bench {

inline QTextStream &out()
{
    static QTextStream s(stdout);
    return s;
}

inline QTextStream &err()
{
    static QTextStream s(stderr);
    return s;
}

inline const QString User = QStringLiteral("bench");

inline double ms(const QElapsedTimer &t)
{
    return double(t.nsecsElapsed()) / 1e6;
}

inline QJsonObject toJson(const Summary &s)
{
    return {{QStringLiteral("n"), s.n},
            {QStringLiteral("median"), s.median},
            {QStringLiteral("p95"), s.p95},
            {QStringLiteral("max"), s.max},
            {QStringLiteral("mean"), s.mean}};
}

[[noreturn]] inline void die(const QString &message)
{
    err() << "sema-bench: " << message << Qt::endl;
    std::exit(1);
}

template<class T> T need(Result<T> r, const char *what)
{
    if (!r)
        die(QString::fromUtf8(what) + QStringLiteral(": ") + r.error());
    return std::move(r).value();
}

inline void need(const Status &s, const char *what)
{
    if (!s)
        die(QString::fromUtf8(what) + QStringLiteral(": ") + s.error());
}

inline QJsonObject statsJson(const Stats &s)
{
    return {{QStringLiteral("terms"), s.terms},
            {QStringLiteral("typeTerms"), s.typeTerms},
            {QStringLiteral("termTypes"), s.termTypes},
            {QStringLiteral("predicates"), s.predicates},
            {QStringLiteral("props"), s.props},
            {QStringLiteral("propRows"), s.propRows},
            {QStringLiteral("groups"), s.groups},
            {QStringLiteral("memberships"), s.memberships},
            {QStringLiteral("rules"), s.rules[0] + s.rules[1] + s.rules[2]}};
}

inline void printJson(const QJsonObject &o)
{
    out() << QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Compact)) << Qt::endl;
}

} // namespace sema::bench
