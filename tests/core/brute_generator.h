#pragma once

// The random model generator of tst_planner_brute: tiny planning models in the
// text notation, for the planner and the brute-force solver to compare on.

#include <QList>
#include <QPair>
#include <QRandomGenerator>
#include <QString>
#include <QStringList>

namespace sema::brute {

struct GenTerm
{
    QString name;
    QStringList parents;
};

struct GenPredicate
{
    QString name;
    int arity = 1;
    bool isStatic = false; // no Action rule changes it
};

// Writes one tiny random model, in the text notation, with one task (the
// context and the goals) named Проверка.
class Generator
{
public:
    explicit Generator(quint32 seed)
        : m_rng(seed)
    {}

    QString model();

    // The context's groups, in order.
    const QStringList &context() const { return m_context; }
    // A few facts as goals might be written: mostly what some action adds.
    QStringList goalCandidates() { return goals(); }

private:
    struct GenRule
    {
        QStringList vars, types;
        QList<QPair<GenPredicate, QStringList>> pre, add;
    };

    bool chance(int percent) { return static_cast<int>(m_rng.bounded(100)) < percent; }
    int between(int lo, int hi) { return lo + static_cast<int>(m_rng.bounded(hi - lo + 1)); }
    template<typename T> const T &pick(const QList<T> &list)
    {
        return list[static_cast<qsizetype>(m_rng.bounded(static_cast<quint32>(list.size())))];
    }

    void terms();
    // The terms strictly below a type, as the generator wrote the DAG.
    QStringList members(const QString &type) const;
    void predicates();
    QString randomFact(const GenPredicate &p);
    QString groups(QStringList &context);
    // A statement of the rule bound as the planner could bind it.
    QString instance(const GenRule &r, const QPair<GenPredicate, QStringList> &st);
    QString statement(const GenPredicate &p, const GenRule &r, QStringList *args = nullptr);
    QString params(GenRule &r, int n);
    QString rules();
    QStringList goals();

    QRandomGenerator m_rng;
    QList<GenTerm> m_terms;
    QStringList m_pool, m_paramTypes;
    QList<GenPredicate> m_preds, m_static, m_fluent;
    QList<GenRule> m_rules;
    QList<QStringList> m_groupFacts;
    QStringList m_context;
    QString m_shared;
};

} // namespace sema::brute
