#include "planjob.h"

#include "export/plandot.h"
#include "model/model.h"
#include "reason/planformat.h"
#include "reason/world.h"
#include "store/database.h"

#include <QCoreApplication>

namespace sema::ui {

using reason::PlanResult;

namespace {

class Tr
{
    Q_DECLARE_TR_FUNCTIONS(PlanPanel)
};

check::ElementRef rule(Id id)
{
    return {check::Kind::Rule, id, 0};
}

} // namespace

check::ElementRef
factElement(const reason::World &world, const QList<Id> &context, reason::FactId f)
{
    const std::optional<Id> prop = world.factProp(f);
    if (!prop)
        return {check::Kind::Predicate, world.facts().predicate(f), 0};
    if (const std::optional<Id> group = world.supplier(context, f))
        return {check::Kind::Group, *group, *prop};
    return {check::Kind::Prop, *prop, 0};
}

namespace {

// What each node of the plan's graph opens: a step or an event its rule, a
// group itself, a fact its prop in the group that supplies it (factElement).
DrawnGraph planTargets(const reason::World &world,
                       const QList<Id> &context,
                       const reason::PlanPrinter &printer,
                       PlanGraph graph)
{
    DrawnGraph out;
    for (auto it = graph.nodes.cbegin(); it != graph.nodes.cend(); ++it) {
        const PlanNode &n = it.value();
        GraphTarget t;
        switch (n.kind) {
        case PlanNode::Kind::Step:
        case PlanNode::Kind::Event:
            t.element = rule(n.id);
            t.text = printer.action(n.id, n.terms);
            t.terms = n.terms;
            break;
        case PlanNode::Kind::Group:
            t.element = {check::Kind::Group, n.id, 0};
            t.text = printer.names().group(n.id);
            break;
        case PlanNode::Kind::Fact:
            t.element = factElement(world, context, n.fact);
            t.text = printer.fact(n.fact);
            for (Id term : world.facts().terms(n.fact))
                t.terms << term;
            break;
        case PlanNode::Kind::Context:
        case PlanNode::Kind::Goal:
            break;
        }
        out.targets.insert(it.key(), t);
    }
    out.graph = std::move(graph.graph);
    return out;
}

// The planning graph's nodes open their rule (actions) or prop (facts).
DrawnGraph planningTargets(const reason::World &world,
                           const QList<Id> &context,
                           const reason::Grounding &g,
                           const reason::SearchGraph &sg,
                           const reason::PlanPrinter &printer,
                           DotGraph graph)
{
    DrawnGraph out;
    for (const QString &id : graph.nodeIds) {
        const QStringList parts = id.split(QLatin1Char('-'));
        if (parts.size() != 3)
            continue;
        const int x = parts[2].toInt();
        GraphTarget t;
        if (parts[0] == QLatin1String("a")) {
            const int ga = sg.groundAction[static_cast<std::size_t>(x)];
            if (ga < 0)
                continue;
            const reason::GroundRule &a = g.actions[static_cast<std::size_t>(ga)];
            t.element = rule(a.rule);
            t.text = printer.action(a.rule, a.binding);
            t.terms = a.binding;
        } else {
            const reason::FactId f = sg.fact(x);
            if (f == reason::NoFact)
                continue;
            t.element = factElement(world, context, f);
            t.text = printer.fact(f);
        }
        out.targets.insert(id, t);
    }
    out.graph = std::move(graph);
    return out;
}

} // namespace

PlanReport runPlanJob(const PlanRequest &request,
                      const std::atomic<bool> *cancel,
                      const std::function<void(const QString &, int)> &progress)
{
    PlanReport report;
    Result<std::unique_ptr<Database>> db =
        Database::open(request.databasePath, Database::Mode::ReadOnly);
    if (!db) {
        report.error = db.error();
        return report;
    }
    const Model model(*db.value());
    reason::World world(model);
    std::vector<reason::FactId> goals;
    for (const reason::Fact &f : request.goals)
        goals.push_back(world.facts().intern(f));

    reason::PlannerOptions options;
    options.cancel = cancel;
    options.maxLevels = request.maxLevels;
    options.progress = progress;
    reason::Planner planner(world);
    const PlanResult r = planner.plan(request.context, goals, options);
    const reason::PlanPrinter printer(world, request.language);

    report.outcome = r.outcome;
    report.warnings = r.warnings;
    report.json = printer.json(r);
    report.goalsConflict = r.goalsConflict;
    report.groundingStopped = r.groundingStopped;
    report.graphLevels = r.graphLevels;
    report.levelOff = r.levelOff;
    report.groundFacts = r.groundFacts;
    report.groundActions = r.groundActions;
    report.milliseconds = r.milliseconds;
    for (reason::FactId f : r.unreachable)
        report.unreachable << printer.fact(f);
    report.name = request.name.isEmpty() ? printer.nameFor(goals) : request.name;
    const bool found = r.outcome == PlanResult::Outcome::Found;
    if (found) {
        report.text = printer.text(r.plan, report.name);
        report.length = static_cast<int>(r.plan.steps.size());
        report.levels = r.plan.levels;
        report.validity = r.plan.validity;
        for (const reason::PlanStep &s : r.plan.steps)
            report.steps.push_back({s.rule, s.terms, printer.action(s), s.validity});
        report.planGraph =
            planTargets(world, request.context, printer,
                        planDot(world, planner.grounding(), r.plan, goals, request.context));
    }
    if (r.graph) {
        const reason::Plan *plan = found ? &r.plan : nullptr;
        PlanningGraphView view;
        report.planningGraph =
            planningTargets(world, request.context, planner.grounding(), *r.graph, printer,
                            planningGraphDot(world, planner.grounding(), *r.graph, plan, view));
        view.mutexes = true;
        report.planningGraphMutexes =
            planningTargets(world, request.context, planner.grounding(), *r.graph, printer,
                            planningGraphDot(world, planner.grounding(), *r.graph, plan, view));
    }
    return report;
}

QString outcomeText(const PlanReport &report)
{
    if (!report.error.isEmpty())
        return Tr::tr("The model could not be read: %1").arg(report.error);
    switch (report.outcome) {
    case PlanResult::Outcome::Found:
        return Tr::tr("%n step(s) in %1 parallel step(s), validity %2", nullptr, report.length)
                   .arg(report.levels)
                   .arg(report.validity) +
               Tr::tr(" · %1 ms").arg(report.milliseconds);
    case PlanResult::Outcome::Cancelled:
        return Tr::tr("Planning was cancelled.");
    case PlanResult::Outcome::LengthExceeded:
        return Tr::tr("No plan within the level limit.");
    case PlanResult::Outcome::NoPlan:
        break;
    }
    if (report.groundingStopped)
        return Tr::tr("No plan: %1").arg(report.warnings.last()); // the grounding's, last
    if (!report.unreachable.isEmpty())
        return Tr::tr("No plan: %1 can never hold in this context.")
            .arg(report.unreachable.join(QStringLiteral(", ")));
    return Tr::tr("No plan: each goal can be reached, but never all together (the graph levels "
                  "off at level %1).")
        .arg(report.levelOff);
}

} // namespace sema::ui
