// sema-cli plan: the planner from the command line (DESIGN §5).
#include "cli.h"
#include "export/plandot.h"
#include "export/robotexport.h"
#include "graphviz/graphviz.h"
#include "model/model.h"
#include "notation/loader.h"
#include "reason/planformat.h"
#include "reason/planner.h"
#include "reason/validate.h"
#include "reason/world.h"

#include <QJsonDocument>

namespace sema::cli {

namespace {

// --dot/--svg FILE: the plan; --graph-dot/--graph-svg FILE: its planning graph.
int writeGraphs(const reason::World &world,
                const reason::Grounding &g,
                const reason::PlanResult &r,
                const Goal &goal,
                const QCommandLineParser &p)
{
    const bool found = r.outcome == reason::PlanResult::Outcome::Found;
    for (const char *option : {"dot", "svg", "graph-dot", "graph-svg"}) {
        const QString name = QString::fromLatin1(option);
        if (!p.isSet(name))
            continue;
        const bool planGraph = !name.startsWith(QLatin1String("graph"));
        if (planGraph && !found)
            return fail(NoPlan, QStringLiteral("--%1: no plan to draw").arg(name));
        if (!planGraph && !r.graph)
            return fail(NoPlan, QStringLiteral("--%1: no planning graph was built (a goal can "
                                               "never hold)")
                                    .arg(name));
        const DotGraph graph =
            planGraph ? planDot(world, g, r.plan, goal.facts, goal.context).graph
                      : planningGraphDot(world, g, *r.graph, found ? &r.plan : nullptr);
        QByteArray bytes = graph.dot;
        if (name.endsWith(QLatin1String("svg"))) {
            Result<QByteArray> svg = renderSvg(graph.dot);
            if (!svg)
                return fail(InputErrors, QStringLiteral("--%1: %2").arg(name, svg.error()));
            bytes = *svg;
        }
        if (Status s = writeFile(p.value(name), bytes); !s)
            return fail(Usage, s.error());
    }
    return Ok;
}

} // namespace

int cmdPlan(const QStringList &args, const QCommandLineParser &p)
{
    if (args.size() != 1)
        return fail(Usage, QStringLiteral("plan takes one model: MODEL.db --context G1,G2 --goal "
                                          "'FACT'"));
    Result<GoalModel> opened = openGoal(args[0], p, QStringLiteral("plan"));
    if (!opened)
        return fail(Usage, opened.error());
    reason::World &world = *opened->world;
    const Goal *goal = &opened->goal;
    const Result<int> maxLevels =
        intOption(p, QStringLiteral("max-levels"), reason::PlannerOptions{}.maxLevels, 0);
    if (!maxLevels)
        return fail(Usage, maxLevels.error());
    reason::PlannerOptions options;
    options.maxLevels = *maxLevels;
    reason::Planner planner(world);
    const reason::PlanResult r = planner.plan(goal->context, goal->facts, options);
    const reason::PlanPrinter printer(world, languageOf(p));
    for (const QString &w : r.warnings)
        err() << "sema-cli: warning: " << w << Qt::endl;
    const bool found = r.outcome == reason::PlanResult::Outcome::Found;
    if (int failed = writeGraphs(world, planner.grounding(), r, *goal, p); failed != Ok)
        return failed;
    if (p.isSet(QStringLiteral("json"))) {
        out() << QString::fromUtf8(QJsonDocument(printer.json(r)).toJson(QJsonDocument::Indented));
    } else if (found) {
        out() << QStringLiteral("# %1 step(s) in %2 parallel step(s), validity %3; ground: %4 "
                                "facts, %5 actions; %6 ms\n")
                     .arg(r.plan.steps.size())
                     .arg(r.plan.levels)
                     .arg(r.plan.validity)
                     .arg(r.groundFacts)
                     .arg(r.groundActions)
                     .arg(r.milliseconds)
              << printer.text(r.plan,
                              goal->name.isEmpty() ? printer.nameFor(goal->facts) : goal->name);
    }
    out().flush();
    switch (r.outcome) {
    case reason::PlanResult::Outcome::Found:
        return Ok;
    case reason::PlanResult::Outcome::Cancelled:
        return fail(Usage, QStringLiteral("planning was cancelled"));
    case reason::PlanResult::Outcome::LengthExceeded:
        return fail(NoPlan, QStringLiteral("no plan of at most %1 steps").arg(options.maxLevels));
    case reason::PlanResult::Outcome::NoPlan:
        break;
    }
    if (r.groundingStopped)
        return fail(NoPlan, QStringLiteral("no plan: the grounding stopped before it was complete "
                                           "(see the warning), so no search was made"));
    if (!r.unreachable.empty()) {
        QStringList names;
        for (reason::FactId f : r.unreachable)
            names << printer.fact(f);
        return fail(NoPlan, QStringLiteral("no plan: %1 can never hold in this context (the "
                                           "context does not hold it, and no action that can "
                                           "apply adds it)")
                                .arg(names.join(QStringLiteral(", "))));
    }
    return fail(NoPlan, QStringLiteral("no plan: every goal can be reached, but not all of them "
                                       "together (the planning graph levelled off at level %1)")
                            .arg(r.levelOff));
}

int cmdValidate(const QStringList &args, const QCommandLineParser &p)
{
    if (args.size() != 2)
        return fail(Usage, QStringLiteral("validate takes two arguments: MODEL.db PLAN.txt "
                                          "--context G1,G2"));
    auto db = openForReading(args[0]);
    if (!db)
        return fail(Usage, db.error());
    Result<QString> text = notation::readTextFile(args[1]);
    if (!text)
        return fail(Usage, text.error());
    Model model(*db.value(), userName());
    QList<Id> context;
    if (p.isSet(QStringLiteral("task"))) {
        const std::optional<Id> id = model.taskId(p.value(QStringLiteral("task")));
        if (!id)
            return fail(Usage, QStringLiteral("--task: no task '%1' in the model")
                                   .arg(p.value(QStringLiteral("task"))));
        context = model.task(*id)->context;
    }
    if (p.isSet(QStringLiteral("context"))) {
        Result<QList<Id>> c = contextGroups(model, p.value(QStringLiteral("context")));
        if (!c)
            return fail(Usage, c.error());
        context = *c;
    } else if (!p.isSet(QStringLiteral("task"))) {
        return fail(Usage, QStringLiteral("validate needs --context G1,G2 (or --task NAME)"));
    }
    reason::World world(model);
    Result<reason::PlanValidation> v = reason::validatePlan(world, context, *text, args[1]);
    if (!v)
        return fail(Usage, v.error());
    for (const reason::PlanProblem &problem : v->problems)
        out() << args[1] << ':' << problem.line << ':' << problem.column << ": " << problem.message
              << '\n';
    if (v->valid)
        out() << args[1]
              << QStringLiteral(": valid: %1 step(s), validity %2")
                     .arg(v->plan.steps.size())
                     .arg(v->plan.validity)
              << '\n';
    out().flush();
    return v->valid ? Ok : InputErrors;
}

} // namespace sema::cli
