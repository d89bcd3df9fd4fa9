#include "monitor/report.h"

#include "model/model.h"
#include "reason/world.h"

#include <QCoreApplication>
#include <QJsonArray>

namespace sema::monitor {

using namespace sema::reason;

namespace {

class Tr
{
    Q_DECLARE_TR_FUNCTIONS(Simulation)
};

const char *kindName(TraceEntry::Kind k)
{
    switch (k) {
    case TraceEntry::Kind::Assumption:
        return "assumption";
    case TraceEntry::Kind::Plan:
        return "plan";
    case TraceEntry::Kind::Check:
        return "check";
    case TraceEntry::Kind::Fault:
        return "fault";
    case TraceEntry::Kind::Reading:
        return "reading";
    case TraceEntry::Kind::Reflex:
        return "reflex";
    case TraceEntry::Kind::Event:
        return "event";
    case TraceEntry::Kind::Step:
        return "step";
    case TraceEntry::Kind::Failure:
        return "failure";
    case TraceEntry::Kind::Belief:
        return "belief";
    case TraceEntry::Kind::Replan:
        return "replan";
    case TraceEntry::Kind::NoPlan:
        return "no-plan";
    case TraceEntry::Kind::Limit:
        return "replan-limit";
    case TraceEntry::Kind::Reached:
        return "reached";
    }
    return "";
}

const char *failureName(FailureKind k)
{
    switch (k) {
    case FailureKind::Listed:
        return "listed";
    case FailureKind::Control:
        return "control";
    case FailureKind::Precondition:
        return "precondition";
    case FailureKind::Goal:
        return "goal";
    }
    return "";
}

QString validityText(int v)
{
    return v <= 0 ? Tr::tr("false") : QString::number(v);
}

} // namespace

Report::Report(const World &world, const Simulator &sim, notation::Language lang)
    : m_world(world)
    , m_sim(sim)
    , m_printer(world, lang)
{}

QString Report::momentName(Moment m)
{
    switch (m) {
    case Moment::Before:
        return QStringLiteral("before");
    case Moment::During:
        return QStringLiteral("during");
    case Moment::After:
        return QStringLiteral("after");
    }
    return {};
}

QString Report::endName(RunResult::End end)
{
    switch (end) {
    case RunResult::End::Reached:
        return QStringLiteral("reached");
    case RunResult::End::NoPlan:
        return QStringLiteral("no-plan");
    case RunResult::End::NoPlanAfterFailure:
        return QStringLiteral("no-plan-after-failure");
    case RunResult::End::ReplanLimit:
        return QStringLiteral("replan-limit");
    case RunResult::End::Cancelled:
        return QStringLiteral("cancelled");
    }
    return {};
}

QString Report::facts(const std::vector<FactId> &list) const
{
    QStringList out;
    for (FactId f : list)
        out << m_printer.fact(f);
    return out.join(QStringLiteral(", "));
}

QString Report::planSource(const ChosenPlan &plan) const
{
    if (plan.script != 0)
        return Tr::tr("the Script %1").arg(m_printer.names().script(plan.script));
    return Tr::tr("the planner's plan");
}

QString Report::place(const TraceEntry &e) const
{
    QString moment;
    switch (e.when) {
    case Moment::Before:
        moment = Tr::tr("before");
        break;
    case Moment::During:
        moment = Tr::tr("during");
        break;
    case Moment::After:
        moment = Tr::tr("after");
        break;
    }
    if (e.kind == TraceEntry::Kind::Assumption)
        return Tr::tr("start");
    if (e.kind == TraceEntry::Kind::Plan || e.kind == TraceEntry::Kind::NoPlan)
        return Tr::tr("plan %1").arg(e.plan);
    return Tr::tr("plan %1, step %2, %3").arg(e.plan).arg(e.step).arg(moment);
}

QString Report::describe(const RunResult &run, const TraceEntry &e) const
{
    auto diff = [&](const std::vector<FactId> &added,
                    const std::vector<FactId> &removed) -> QString {
        QStringList parts;
        if (!added.empty())
            parts << QStringLiteral("+ ") + facts(added);
        if (!removed.empty())
            parts << QStringLiteral("− ") + facts(removed);
        return parts.isEmpty() ? Tr::tr("nothing changes") : parts.join(QStringLiteral("; "));
    };
    const QString fact = e.fact == NoFact ? QString() : m_printer.fact(e.fact);
    const QString star = e.control ? QStringLiteral("*") : QString();
    switch (e.kind) {
    case TraceEntry::Kind::Assumption:
        return Tr::tr("assumption %1 : %2 is %3 in this world")
            .arg(fact)
            .arg(e.validity)
            .arg(e.holds ? Tr::tr("true") : Tr::tr("false"));
    case TraceEntry::Kind::Plan: {
        const ChosenPlan &p = *run.plans[static_cast<std::size_t>(e.plan - 1)];
        return Tr::tr("the Monitor hands over %1: %2 step(s), validity %3")
            .arg(planSource(p))
            .arg(p.plan.steps.size())
            .arg(p.plan.validity);
    }
    case TraceEntry::Kind::NoPlan: {
        const ChosenPlan &p = *run.plans[static_cast<std::size_t>(e.plan - 1)];
        if (!p.unreachable.empty())
            return Tr::tr("no plan: %1 can never hold from what the Monitor believes")
                .arg(facts(p.unreachable));
        return Tr::tr("no plan from what the Monitor believes");
    }
    case TraceEntry::Kind::Check:
        return e.holds ? Tr::tr("check %1%2: true").arg(fact, star)
                       : Tr::tr("check %1%2: FALSE").arg(fact, star);
    case TraceEntry::Kind::Fault:
        return Tr::tr("injected fault: %1 becomes false (%2)").arg(fact, diff(e.added, e.removed));
    case TraceEntry::Kind::Reading:
        return Tr::tr("sensor reading: %1").arg(fact);
    case TraceEntry::Kind::Reflex:
        return Tr::tr("reflex %1 fires: the robot stops, then goes on")
            .arg(m_printer.action(e.rule, e.terms));
    case TraceEntry::Kind::Event:
        return Tr::tr("event %1: %2")
            .arg(m_printer.action(e.rule, e.terms), diff(e.added, e.removed));
    case TraceEntry::Kind::Step:
        return Tr::tr("done %1: %2")
            .arg(m_printer.action(e.rule, e.terms), diff(e.added, e.removed));
    case TraceEntry::Kind::Failure:
        switch (e.failure) {
        case FailureKind::Listed:
            return e.when == Moment::After
                       ? Tr::tr("UNFORESEEN SITUATION: %1 is false at the end of the plan")
                             .arg(fact)
                       : Tr::tr("UNFORESEEN SITUATION: %1 is false before the step; the agent "
                                "stops")
                             .arg(fact);
        case FailureKind::Control:
            return Tr::tr("UNFORESEEN SITUATION: control fact %1 became false during the step; "
                          "the agent stops")
                .arg(fact);
        case FailureKind::Precondition:
            return e.when == Moment::During
                       ? Tr::tr("UNFORESEEN SITUATION: the action cannot be finished, its "
                                "precondition %1 became false during the step (the plan does not "
                                "watch it: it is not a control fact)")
                             .arg(fact)
                       : Tr::tr("UNFORESEEN SITUATION: the action cannot be done, its "
                                "precondition %1 is false (the plan does not list it)")
                             .arg(fact);
        case FailureKind::Goal:
            return Tr::tr("UNFORESEEN SITUATION: after the last step the goal %1 is false")
                .arg(fact);
        }
        break;
    case TraceEntry::Kind::Belief: {
        QStringList changes;
        for (const BeliefChange &c : e.beliefs)
            changes << QStringLiteral("%1 %2 → %3")
                           .arg(m_printer.fact(c.fact), validityText(c.from), validityText(c.to));
        QString text = Tr::tr("the Monitor believes %1")
                           .arg(changes.isEmpty() ? Tr::tr("nothing new")
                                                  : changes.join(QStringLiteral(", ")));
        if (e.rule != 0)
            text += Tr::tr(" (event %1 explains it)").arg(m_printer.action(e.rule, e.terms));
        return text;
    }
    case TraceEntry::Kind::Replan:
        return Tr::tr("replan %1 from what the Monitor believes").arg(e.plan);
    case TraceEntry::Kind::Limit:
        return Tr::tr("the Monitor has replanned %1 time(s), its limit: the goal is not reached")
            .arg(run.replans);
    case TraceEntry::Kind::Reached:
        return Tr::tr("the goal holds: %1 step(s) done, %2 replan(s)")
            .arg(run.steps)
            .arg(run.replans);
    }
    return {};
}

QString Report::endText(const RunResult &run) const
{
    switch (run.end) {
    case RunResult::End::Reached:
        return Tr::tr("Goal reached: %1 step(s), %2 replan(s).").arg(run.steps).arg(run.replans);
    case RunResult::End::NoPlan:
        return Tr::tr("No plan: the goal cannot be reached in this context.");
    case RunResult::End::NoPlanAfterFailure:
        return Tr::tr("Goal not reached: after %1 step(s) and %2 replan(s) no plan leads to it.")
            .arg(run.steps)
            .arg(run.replans);
    case RunResult::End::ReplanLimit:
        return Tr::tr("Goal not reached: the replan limit was hit after %1 step(s).")
            .arg(run.steps);
    case RunResult::End::Cancelled:
        return Tr::tr("Cancelled.");
    }
    return {};
}

QString Report::text(const RunResult &run) const
{
    QStringList context;
    for (Id g : m_sim.context())
        context << m_printer.names().group(g);
    QString out = Tr::tr("Seed %1; context %2; goal %3\n")
                      .arg(run.seed)
                      .arg(context.join(QStringLiteral(", ")), facts(m_sim.goals()));
    // The assumptions in one line: which came out false is what matters.
    int drawn = 0;
    QStringList falseOnes;
    for (const TraceEntry &e : run.trace)
        if (e.kind == TraceEntry::Kind::Assumption) {
            ++drawn;
            if (!e.holds)
                falseOnes << QStringLiteral("%1 : %2").arg(m_printer.fact(e.fact)).arg(e.validity);
        }
    if (drawn > 0)
        out += QStringLiteral("[%1] %2\n")
                   .arg(Tr::tr("start"),
                        falseOnes.isEmpty()
                            ? Tr::tr("all %1 assumption(s) of the context are true in this world")
                                  .arg(drawn)
                            : Tr::tr("%1 of %2 assumption(s) are true in this world; false: %3")
                                  .arg(drawn - falseOnes.size())
                                  .arg(drawn)
                                  .arg(falseOnes.join(QStringLiteral(", "))));
    // The checks of one moment that hold go on one line; a false one has its own.
    QStringList held;
    const TraceEntry *heldAt = nullptr;
    auto flush = [&]() {
        if (heldAt)
            out += QStringLiteral("[%1] %2\n")
                       .arg(place(*heldAt),
                            Tr::tr("checks true: %1").arg(held.join(QStringLiteral(", "))));
        held.clear();
        heldAt = nullptr;
    };
    for (const TraceEntry &e : run.trace) {
        if (e.kind == TraceEntry::Kind::Assumption)
            continue;
        const bool sameMoment = heldAt && heldAt->plan == e.plan && heldAt->step == e.step &&
                                heldAt->when == e.when && heldAt->runStep == e.runStep;
        if (e.kind == TraceEntry::Kind::Check && e.holds) {
            if (!sameMoment)
                flush();
            heldAt = &e;
            held << m_printer.fact(e.fact) + (e.control ? QStringLiteral("*") : QString());
            continue;
        }
        flush();
        out += QStringLiteral("[%1] %2\n").arg(place(e), describe(run, e));
        if (e.kind == TraceEntry::Kind::Plan) {
            const Plan &p = run.plans[static_cast<std::size_t>(e.plan - 1)]->plan;
            for (std::size_t i = 0; i < p.steps.size(); ++i)
                out += QStringLiteral("      %1 %2\n").arg(i + 1).arg(m_printer.action(p.steps[i]));
        }
    }
    flush();
    out += endText(run) + QLatin1Char('\n');
    for (const Injection &in : run.unapplied)
        out += unappliedText(in) + QLatin1Char('\n');
    return out;
}

QString Report::unappliedText(const Injection &in) const
{
    return (in.reading ? Tr::tr("The sensor reading %1 at step %2, %3, was never made: the run "
                                "did not get there.")
                       : Tr::tr("The fault %1 at step %2, %3, was never injected: the run did "
                                "not get there."))
        .arg(m_printer.fact(in.fact))
        .arg(in.step)
        .arg(in.when == Moment::During ? Tr::tr("during") : Tr::tr("before"));
}

QJsonObject Report::planJson(const ChosenPlan &plan) const
{
    QJsonObject o = m_printer.json(plan.plan);
    o.insert(QStringLiteral("found"), plan.found());
    o.insert(QStringLiteral("source"),
             plan.script ? QStringLiteral("script") : QStringLiteral("planner"));
    if (plan.script)
        o.insert(QStringLiteral("script"), m_printer.names().script(plan.script));
    if (!plan.found()) {
        for (const char *key : {"length", "levels", "validity", "precondition", "steps"})
            o.remove(QLatin1String(key));
        QJsonArray unreachable;
        for (FactId f : plan.unreachable)
            unreachable.append(m_printer.fact(f));
        o.insert(QStringLiteral("unreachable"), unreachable);
    }
    return o;
}

QJsonObject Report::json(const RunResult &run) const
{
    auto factArray = [&](const std::vector<FactId> &list) {
        QJsonArray a;
        for (FactId f : list)
            a.append(m_printer.fact(f));
        return a;
    };
    QJsonArray context;
    for (Id g : m_sim.context())
        context.append(m_printer.names().group(g));
    QJsonArray plans;
    for (const auto &p : run.plans)
        plans.append(planJson(*p));
    QJsonArray failures;
    for (const Failure &f : run.failures)
        failures.append(
            QJsonObject{{QStringLiteral("plan"), f.plan},
                        {QStringLiteral("step"), f.step},
                        {QStringLiteral("run_step"), f.runStep},
                        {QStringLiteral("when"), momentName(f.when)},
                        {QStringLiteral("fact"), m_printer.fact(f.fact)},
                        {QStringLiteral("reason"), QLatin1String(failureName(f.kind))}});
    QJsonArray unapplied;
    for (const Injection &in : run.unapplied)
        unapplied.append(QJsonObject{{QStringLiteral("step"), in.step},
                                     {QStringLiteral("when"), momentName(in.when)},
                                     {QStringLiteral("fact"), m_printer.fact(in.fact)},
                                     {QStringLiteral("reading"), in.reading}});
    QJsonArray trace;
    for (const TraceEntry &e : run.trace) {
        QJsonObject o{{QStringLiteral("kind"), QLatin1String(kindName(e.kind))},
                      {QStringLiteral("plan"), e.plan}};
        if (e.kind != TraceEntry::Kind::Assumption && e.kind != TraceEntry::Kind::Plan &&
            e.kind != TraceEntry::Kind::NoPlan) {
            o.insert(QStringLiteral("step"), e.step);
            o.insert(QStringLiteral("run_step"), e.runStep);
            o.insert(QStringLiteral("when"), momentName(e.when));
        }
        if (e.fact != NoFact)
            o.insert(QStringLiteral("fact"), m_printer.fact(e.fact));
        switch (e.kind) {
        case TraceEntry::Kind::Assumption:
            o.insert(QStringLiteral("validity"), e.validity);
            o.insert(QStringLiteral("holds"), e.holds);
            break;
        case TraceEntry::Kind::Check:
            o.insert(QStringLiteral("holds"), e.holds);
            o.insert(QStringLiteral("control"), e.control);
            break;
        case TraceEntry::Kind::Failure:
            o.insert(QStringLiteral("reason"), QLatin1String(failureName(e.failure)));
            break;
        case TraceEntry::Kind::Belief: {
            QJsonArray changes;
            for (const BeliefChange &c : e.beliefs)
                changes.append(QJsonObject{{QStringLiteral("fact"), m_printer.fact(c.fact)},
                                           {QStringLiteral("from"), c.from},
                                           {QStringLiteral("to"), c.to}});
            o.insert(QStringLiteral("changes"), changes);
            break;
        }
        default:
            break;
        }
        if (e.rule != 0) {
            QJsonArray terms;
            for (Id t : e.terms)
                terms.append(m_printer.names().term(t));
            o.insert(e.kind == TraceEntry::Kind::Belief ? QStringLiteral("explained_by")
                                                        : QStringLiteral("action"),
                     m_printer.names().rule(e.rule));
            o.insert(QStringLiteral("terms"), terms);
        }
        if (!e.added.empty() || !e.removed.empty() || e.kind == TraceEntry::Kind::Step ||
            e.kind == TraceEntry::Kind::Event) {
            o.insert(QStringLiteral("added"), factArray(e.added));
            o.insert(QStringLiteral("removed"), factArray(e.removed));
        }
        trace.append(o);
    }
    return QJsonObject{{QStringLiteral("seed"), static_cast<qint64>(run.seed)},
                       {QStringLiteral("context"), context},
                       {QStringLiteral("goal"), factArray(m_sim.goals())},
                       {QStringLiteral("reached"), run.reached()},
                       {QStringLiteral("end"), endName(run.end)},
                       {QStringLiteral("steps"), run.steps},
                       {QStringLiteral("replans"), run.replans},
                       {QStringLiteral("plans"), plans},
                       {QStringLiteral("failures"), failures},
                       {QStringLiteral("unapplied"), unapplied},
                       {QStringLiteral("trace"), trace}};
}

QString Report::text(const Statistics &s) const
{
    QString out =
        Tr::tr("%1 run(s), seeds %2–%3: %4 reached the goal (%5%)\n")
            .arg(s.runs)
            .arg(s.firstSeed)
            .arg(s.firstSeed + static_cast<std::uint64_t>(std::max(s.runs, 1)) - 1)
            .arg(s.reached)
            .arg(100.0 * s.successRate(), 0, 'f', 1) +
        Tr::tr("mean steps %1, mean replans %2; no plan in %3, replan limit in %4; %5 ms\n")
            .arg(s.meanSteps, 0, 'f', 2)
            .arg(s.meanReplans, 0, 'f', 2)
            .arg(s.noPlan)
            .arg(s.replanLimit)
            .arg(s.milliseconds);
    if (s.cancelled)
        out += Tr::tr("Cancelled before all runs were done.\n");
    if (s.failures.empty())
        return out + Tr::tr("No fact was ever found false.\n");
    out += Tr::tr("Facts found false, most often first (failures, runs, of them not reached, "
                  "validity in the context):\n");
    for (const FailureCount &c : s.failures)
        out += QStringLiteral("%1 %2 %3 %4  %5\n")
                   .arg(c.failures, 6)
                   .arg(c.runs, 5)
                   .arg(c.unreached, 5)
                   .arg(validityText(c.validity), 5)
                   .arg(m_printer.fact(c.fact));
    return out;
}

QJsonObject Report::json(const Statistics &s) const
{
    QJsonArray failures;
    for (const FailureCount &c : s.failures)
        failures.append(QJsonObject{{QStringLiteral("fact"), m_printer.fact(c.fact)},
                                    {QStringLiteral("failures"), c.failures},
                                    {QStringLiteral("runs"), c.runs},
                                    {QStringLiteral("unreached"), c.unreached},
                                    {QStringLiteral("validity"), c.validity}});
    return QJsonObject{{QStringLiteral("runs"), s.runs},
                       {QStringLiteral("reached"), s.reached},
                       {QStringLiteral("success_rate"), s.successRate()},
                       {QStringLiteral("first_seed"), static_cast<qint64>(s.firstSeed)},
                       {QStringLiteral("mean_steps"), s.meanSteps},
                       {QStringLiteral("mean_replans"), s.meanReplans},
                       {QStringLiteral("no_plan"), s.noPlan},
                       {QStringLiteral("replan_limit"), s.replanLimit},
                       {QStringLiteral("plans_made"), s.plansMade},
                       {QStringLiteral("hand_overs"), s.handOvers},
                       {QStringLiteral("cancelled"), s.cancelled},
                       {QStringLiteral("failures"), failures},
                       {QStringLiteral("time_ms"), s.milliseconds}};
}

} // namespace sema::monitor
