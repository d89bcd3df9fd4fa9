#pragma once

#include "monitor/simulation.h"
#include "notation/keywords.h"
#include "reason/planformat.h"

#include <QJsonObject>
#include <QString>

namespace sema::monitor {

// A run's trace and a Monte Carlo's statistics, as text for a terminal and
// as the JSON of DESIGN §5 (`simulate --json`).
class Report final
{
public:
    Report(const reason::World &world,
           const Simulator &sim,
           notation::Language lang = notation::Language::Russian);

    QString text(const RunResult &run) const;
    QJsonObject json(const RunResult &run) const;
    QString text(const Statistics &stats) const;
    QJsonObject json(const Statistics &stats) const;

    // One trace entry, without its place: "event Дверь_закрылась(Дверь-кухни): …".
    QString describe(const RunResult &run, const TraceEntry &e) const;
    // Where it happened: "plan 1, step 2, during".
    QString place(const TraceEntry &e) const;
    QString planSource(const ChosenPlan &plan) const;
    static QString momentName(Moment m); // before, during, after
    static QString endName(RunResult::End end);
    QString endText(const RunResult &run) const;
    QString unappliedText(const Injection &injection) const;

private:
    QString facts(const std::vector<reason::FactId> &list) const;
    QJsonObject planJson(const ChosenPlan &plan) const;

    const reason::World &m_world;
    const Simulator &m_sim;
    reason::PlanPrinter m_printer;
};

} // namespace sema::monitor
