// sema-cli export --pddl: the planning problem of a context for classical
// planners (docs/cli.md).
#include "cli.h"
#include "export/pddl.h"
#include "export/robotexport.h"
#include "model/model.h"
#include "reason/planner.h"
#include "reason/world.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>

namespace sema::cli {

int cmdExportPddl(const QStringList &args, const QCommandLineParser &p)
{
    Result<GoalModel> opened = openGoal(args[0], p, QStringLiteral("export --pddl"));
    if (!opened)
        return fail(Usage, opened.error());
    reason::World &world = *opened->world;
    const Goal *goal = &opened->goal;
    const pddl::Problem problem{goal->context, goal->facts, QFileInfo(args[0]).completeBaseName(),
                                goal->name};
    const pddl::Export e = pddl::exportPddl(world, problem);
    for (const QString &w : e.warnings)
        err() << "sema-cli: warning: " << w << Qt::endl;
    const QString dir = p.value(QStringLiteral("pddl"));
    if (Status s = pddl::writePddl(e, dir); !s)
        return fail(Usage, s.error());
    // Sema's own plan beside them, to cross-check with VAL or another planner.
    reason::Planner planner(world);
    const reason::PlanResult r = planner.plan(goal->context, goal->facts);
    const QString planFile = QDir(dir).filePath(QStringLiteral("sema.plan"));
    if (r.outcome == reason::PlanResult::Outcome::Found) {
        if (Status s = writeTextFile(planFile, pddl::planText(e, r.plan)); !s)
            return fail(Usage, s.error());
    } else {
        QFile::remove(planFile); // an old one would not be this problem's
    }
    QStringList levels;
    for (int v : e.levels)
        levels << QString::number(v);
    out() << dir << ": domain.pddl (" << e.actionCount << " actions), problem.pddl ("
          << e.objectCount << " objects, " << e.initCount << " initial facts, "
          << goal->facts.size() << " goal(s)); validity "
          << (e.levels.size() == 1 ? QStringLiteral(">= %1").arg(e.levels.front())
                                   : QStringLiteral("levels ") + levels.join(QStringLiteral(", ")))
          << (r.outcome == reason::PlanResult::Outcome::Found
                  ? QStringLiteral("; sema.plan (%1 steps)").arg(r.plan.steps.size())
                  : QStringLiteral("; Sema finds no plan"))
          << Qt::endl;
    return Ok;
}

} // namespace sema::cli
