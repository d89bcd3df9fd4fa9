#pragma once

#include "notation/keywords.h"
#include "notation/printer.h"
#include "reason/planner.h"

#include <QJsonObject>

namespace sema::reason {

class World;

// Plans as text in the paper's format (§6, the notation of a Script, so that
// `sema-cli validate` and the loader read them back) and as the JSON of
// DESIGN §5.
class PlanPrinter final
{
public:
    explicit PlanPrinter(const World &world, notation::Language lang = notation::Language::Russian);

    QString fact(FactId f) const;
    QString action(const PlanStep &step) const; // Rule(T1, …, Tn)
    QString action(Id rule, const QList<Id> &terms) const;
    QString text(const Plan &plan, const QString &name, const QString &desc = {}) const;
    // The name a plan prints under when it has none: "Цель-" and the goal facts.
    QString nameFor(const std::vector<FactId> &goals) const;
    QJsonObject json(const PlanResult &result) const;
    QJsonObject json(const Plan &plan) const; // length, levels, validity, precondition, steps
    const notation::NameTable &names() const { return m_names; }

private:
    QStringList facts(const std::vector<PlanFact> &list) const;

    const World &m_world;
    notation::Language m_lang;
    notation::NameTable m_names;
};

} // namespace sema::reason
