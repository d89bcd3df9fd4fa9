#include "monitor/tasks.h"

#include "reason/planformat.h"
#include "reason/planner.h"
#include "reason/world.h"

#include <QCoreApplication>
#include <QElapsedTimer>

namespace sema::monitor {

using namespace sema::reason;

namespace {

class Tr
{
    Q_DECLARE_TR_FUNCTIONS(Tasks)
};

} // namespace

TaskResult runTask(World &world, const Task &task, const std::atomic<bool> *cancel)
{
    QElapsedTimer timer;
    timer.start();
    TaskResult out;
    out.task = task.id;
    out.name = task.name;
    const PlanPrinter printer(world);
    Result<std::vector<FactId>> goalFacts = world.taskGoals(task);
    if (!goalFacts) {
        out.problems << goalFacts.error();
        return out;
    }
    const std::vector<FactId> &goals = *goalFacts;
    Planner planner(world);
    PlannerOptions options;
    options.cancel = cancel;
    const PlanResult r = planner.plan(task.context, goals, options);
    if (r.outcome == PlanResult::Outcome::Cancelled) {
        out.problems << Tr::tr("cancelled");
        return out;
    }
    out.found = r.outcome == PlanResult::Outcome::Found;
    out.length = static_cast<int>(r.plan.steps.size());
    out.validity = r.plan.validity;
    if (task.expect == ExpectedOutcome::NoPlan) {
        if (out.found)
            out.problems << Tr::tr("expected no plan, but there is one of %1 step(s), validity %2")
                                .arg(out.length)
                                .arg(out.validity);
    } else if (!out.found) {
        QStringList unreachable;
        for (FactId f : r.unreachable)
            unreachable << printer.fact(f);
        out.problems << (r.groundingStopped
                             ? Tr::tr("expected a plan, but %1").arg(r.warnings.last())
                         : unreachable.isEmpty()
                             ? Tr::tr("expected a plan, but there is none: the goals are never "
                                      "reached together")
                             : Tr::tr("expected a plan, but there is none: %1 can never hold")
                                   .arg(unreachable.join(QStringLiteral(", "))));
    } else {
        if (task.maxSteps && out.length > *task.maxSteps)
            out.problems << Tr::tr("expected at most %1 step(s), the plan has %2")
                                .arg(*task.maxSteps)
                                .arg(out.length);
        if (task.minValidity && out.validity < *task.minValidity)
            out.problems << Tr::tr("expected validity at least %1, the plan has %2")
                                .arg(*task.minValidity)
                                .arg(out.validity);
        if (task.minSuccess) {
            MonitorOptions mo;
            mo.cancel = cancel;
            Simulator sim(world, task.context, goals, mo);
            out.simulation = sim.monteCarlo(1, task.runs.value_or(DefaultTaskRuns));
            const Statistics &s = *out.simulation;
            if (s.cancelled)
                out.problems << Tr::tr("cancelled");
            else if (100.0 * s.successRate() < *task.minSuccess)
                out.problems << (s.failures.empty()
                                     ? Tr::tr(
                                           "expected success in at least %1% of %2 runs, got %3%")
                                           .arg(*task.minSuccess)
                                           .arg(s.runs)
                                           .arg(100.0 * s.successRate(), 0, 'f', 1)
                                     : Tr::tr("expected success in at least %1% of %2 runs, got "
                                              "%3%; most often false: %4")
                                           .arg(*task.minSuccess)
                                           .arg(s.runs)
                                           .arg(100.0 * s.successRate(), 0, 'f', 1)
                                           .arg(printer.fact(s.failures.front().fact)));
        }
    }
    out.passed = out.problems.isEmpty();
    out.milliseconds = timer.elapsed();
    return out;
}

QString describe(const Task &task, const TaskResult &r)
{
    QString what =
        task.expect == ExpectedOutcome::NoPlan && !r.found ? Tr::tr("no plan, as expected")
        : r.found ? Tr::tr("plan of %1 step(s), validity %2").arg(r.length).arg(r.validity)
                  : Tr::tr("no plan");
    if (r.simulation)
        what += Tr::tr(", success %1% of %2 runs")
                    .arg(100.0 * r.simulation->successRate(), 0, 'f', 1)
                    .arg(r.simulation->runs);
    if (!r.passed)
        what += QStringLiteral(" — ") + r.problems.join(QStringLiteral("; "));
    return what;
}

QString tally(int passed, int failed)
{
    return Tr::tr("%1 passed, %2 failed").arg(passed).arg(failed);
}

} // namespace sema::monitor
