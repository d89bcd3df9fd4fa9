#include "reason/planformat.h"

#include "notation/lexer.h"
#include "reason/world.h"

#include <QJsonArray>

namespace sema::reason {

PlanPrinter::PlanPrinter(const World &world, notation::Language lang)
    : m_world(world)
    , m_lang(lang)
    , m_names(world.model())
{}

QString PlanPrinter::fact(FactId f) const
{
    const FactTable &t = m_world.facts();
    const std::span<const Id> terms = t.terms(f);
    return m_names.fact(t.predicate(f), QList<Id>(terms.begin(), terms.end()));
}

QString PlanPrinter::action(const PlanStep &step) const
{
    return action(step.rule, step.terms);
}

QString PlanPrinter::action(Id rule, const QList<Id> &terms) const
{
    QStringList names;
    for (Id t : terms)
        names << notation::Lexer::quoteIfNeeded(m_names.term(t));
    return notation::Lexer::quoteIfNeeded(m_names.rule(rule)) + QLatin1Char('(') +
           names.join(QStringLiteral(", ")) + QLatin1Char(')');
}

QStringList PlanPrinter::facts(const std::vector<PlanFact> &list) const
{
    QStringList out;
    for (const PlanFact &f : list)
        out << fact(f.fact) + (f.control ? QStringLiteral("*") : QString());
    return out;
}

QString PlanPrinter::text(const Plan &plan, const QString &name, const QString &desc) const
{
    QList<notation::PlanTextStep> steps;
    for (const PlanStep &s : plan.steps)
        steps.append({action(s), facts(s.facts)});
    return notation::planText(m_lang, name, desc, facts(plan.precondition), steps);
}

QString PlanPrinter::nameFor(const std::vector<FactId> &goals) const
{
    // A name is one word of the notation: no spaces, parentheses, commas or colons.
    QStringList parts{m_lang == notation::Language::Russian ? QStringLiteral("Цель")
                                                            : QStringLiteral("Goal")};
    const FactTable &t = m_world.facts();
    for (FactId g : goals) {
        parts << m_names.predicate(t.predicate(g));
        for (Id term : t.terms(g))
            parts << m_names.term(term);
    }
    QString name = parts.join(QLatin1Char('-'));
    for (QChar &c : name)
        if (c.isSpace() || c == QLatin1Char('(') || c == QLatin1Char(')') ||
            c == QLatin1Char(',') || c == QLatin1Char(':') || c == QLatin1Char('"'))
            c = QLatin1Char('-');
    return name;
}

namespace {

QString outcomeName(PlanResult::Outcome o)
{
    switch (o) {
    case PlanResult::Outcome::Found:
        return QStringLiteral("found");
    case PlanResult::Outcome::NoPlan:
        return QStringLiteral("no-plan");
    case PlanResult::Outcome::Cancelled:
        return QStringLiteral("cancelled");
    case PlanResult::Outcome::LengthExceeded:
        return QStringLiteral("length-exceeded");
    }
    return {};
}

} // namespace

QJsonObject PlanPrinter::json(const Plan &plan) const
{
    auto factList = [&](const std::vector<PlanFact> &list) {
        QJsonArray out;
        for (const PlanFact &f : list)
            out.append(QJsonObject{{QStringLiteral("fact"), fact(f.fact)},
                                   {QStringLiteral("validity"), f.validity},
                                   {QStringLiteral("control"), f.control}});
        return out;
    };
    QJsonArray steps;
    for (qsizetype i = 0; i < static_cast<qsizetype>(plan.steps.size()); ++i) {
        const PlanStep &s = plan.steps[static_cast<std::size_t>(i)];
        QJsonArray terms;
        for (Id t : s.terms)
            terms.append(m_names.term(t));
        steps.append(QJsonObject{{QStringLiteral("no"), i + 1},
                                 {QStringLiteral("action"), m_names.rule(s.rule)},
                                 {QStringLiteral("terms"), terms},
                                 {QStringLiteral("level"), s.level + 1},
                                 {QStringLiteral("validity"), s.validity},
                                 {QStringLiteral("facts"), factList(s.facts)}});
    }
    return QJsonObject{{QStringLiteral("length"), static_cast<qint64>(plan.steps.size())},
                       {QStringLiteral("levels"), plan.levels},
                       {QStringLiteral("validity"), plan.validity},
                       {QStringLiteral("precondition"), factList(plan.precondition)},
                       {QStringLiteral("steps"), steps}};
}

QJsonObject PlanPrinter::json(const PlanResult &r) const
{
    const bool found = r.outcome == PlanResult::Outcome::Found;
    QJsonObject o{{QStringLiteral("found"), found},
                  {QStringLiteral("outcome"), outcomeName(r.outcome)}};
    if (found) {
        const QJsonObject plan = json(r.plan);
        for (auto it = plan.begin(); it != plan.end(); ++it)
            o.insert(it.key(), it.value());
    }
    QJsonArray unreachable;
    for (FactId f : r.unreachable)
        unreachable.append(fact(f));
    if (!found)
        o.insert(QStringLiteral("unreachable"), unreachable);
    o.insert(
        QStringLiteral("ground"),
        QJsonObject{{QStringLiteral("facts"), static_cast<qint64>(r.groundFacts)},
                    {QStringLiteral("actions"), static_cast<qint64>(r.groundActions)},
                    {QStringLiteral("events"), static_cast<qint64>(r.groundEvents)},
                    {QStringLiteral("derivations"), static_cast<qint64>(r.groundDerivations)}});
    o.insert(QStringLiteral("graph"), QJsonObject{{QStringLiteral("levels"), r.graphLevels},
                                                  {QStringLiteral("level_off"), r.levelOff},
                                                  {QStringLiteral("searches"), r.searches}});
    o.insert(QStringLiteral("time_ms"), r.milliseconds);
    if (!r.warnings.isEmpty())
        o.insert(QStringLiteral("warnings"), QJsonArray::fromStringList(r.warnings));
    return o;
}

} // namespace sema::reason
