// sema-cli simulate and test: the Monitor and the simulated agent, and the
// model's Tasks, from the command line (DESIGN §5).
#include "cli.h"
#include "model/model.h"
#include "monitor/report.h"
#include "monitor/simulation.h"
#include "monitor/tasks.h"
#include "notation/apply.h"
#include "reason/planformat.h"
#include "reason/world.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace sema::cli {

namespace {

// --inject/--sense 'STEP[@before|@during]:FACT'.
Result<monitor::Injection> injection(const Model &model,
                                     reason::World &world,
                                     const QString &option,
                                     const QString &text,
                                     bool reading)
{
    const auto bad = [&](const QString &why) {
        return Error{QStringLiteral("--%1 '%2': %3").arg(option, text, why)};
    };
    const qsizetype colon = text.indexOf(QLatin1Char(':'));
    if (colon < 0)
        return bad(QStringLiteral("expected STEP:FACT or STEP@during:FACT, e.g. "
                                  "'2@during:РБ-НАХОДИТСЯ-У_(Дверь-кухни)'"));
    QString where = text.left(colon).trimmed();
    monitor::Injection in;
    in.reading = reading;
    if (const qsizetype at = where.indexOf(QLatin1Char('@')); at >= 0) {
        const QString moment = where.mid(at + 1).trimmed();
        if (moment == QLatin1String("during"))
            in.when = monitor::Moment::During;
        else if (moment != QLatin1String("before"))
            return bad(QStringLiteral("the moment is 'before' or 'during', not '%1'").arg(moment));
        where = where.left(at).trimmed();
    }
    bool ok = false;
    in.step = where.toInt(&ok);
    if (!ok || in.step < 1)
        return bad(QStringLiteral("the step is a number from 1, not '%1'").arg(where));
    Result<std::pair<Id, QList<Id>>> f = notation::resolveFact(model, text.mid(colon + 1));
    if (!f)
        return bad(f.error());
    in.fact = world.facts().intern(f->first, {f->second.cbegin(), f->second.cend()});
    return in;
}

} // namespace

int cmdSimulate(const QStringList &args, const QCommandLineParser &p)
{
    if (args.size() != 1)
        return fail(Usage, QStringLiteral("simulate takes one model: MODEL.db --context G1,G2 "
                                          "--goal 'FACT'"));
    Result<GoalModel> opened = openGoal(args[0], p, QStringLiteral("simulate"));
    if (!opened)
        return fail(Usage, opened.error());
    const Model &model = *opened->model;
    reason::World &world = *opened->world;
    const Goal *goal = &opened->goal;
    const Result<int> runs = intOption(p, QStringLiteral("runs"), 1, 1);
    const Result<int> replans = intOption(p, QStringLiteral("max-replans"), 5, 0);
    const Result<int> seed = intOption(p, QStringLiteral("seed"), 1, 0);
    for (const Result<int> *r : {&runs, &replans, &seed})
        if (!*r)
            return fail(Usage, r->error());
    monitor::MonitorOptions options;
    options.maxReplans = *replans;
    options.scriptsFirst = !p.isSet(QStringLiteral("no-scripts"));
    monitor::Simulator sim(world, goal->context, goal->facts, options);
    std::vector<monitor::Injection> injections;
    for (const auto &[option, reading] : {std::pair{"inject", false}, std::pair{"sense", true}})
        for (const QString &text : p.values(QString::fromLatin1(option))) {
            Result<monitor::Injection> in =
                injection(model, world, QString::fromLatin1(option), text, reading);
            if (!in)
                return fail(Usage, in.error());
            if (!reading && sim.derived(in->fact))
                return fail(Usage, QStringLiteral("--inject '%1': a derived fact holds wherever "
                                                  "what it is derived from does; inject a fault "
                                                  "into that instead")
                                       .arg(text));
            injections.push_back(*in);
        }
    for (const QString &w : sim.warnings())
        err() << "sema-cli: warning: " << w << Qt::endl;

    const monitor::Report report(world, sim, languageOf(p));
    const bool json = p.isSet(QStringLiteral("json"));
    const std::shared_ptr<const monitor::ChosenPlan> first = sim.firstPlan();
    for (const QString &w : first->warnings)
        err() << "sema-cli: warning: " << w << Qt::endl;
    int code = Ok;
    if (*runs == 1) {
        const monitor::RunResult r = sim.run(static_cast<std::uint64_t>(*seed), injections);
        if (json)
            for (const monitor::Injection &in : r.unapplied)
                err() << "sema-cli: warning: " << report.unappliedText(in) << Qt::endl;
        out() << (json ? QString::fromUtf8(QJsonDocument(report.json(r)).toJson())
                       : report.text(r));
        code = r.reached() ? Ok : r.end == monitor::RunResult::End::NoPlan ? NoPlan : NotReached;
    } else {
        const monitor::Statistics s =
            sim.monteCarlo(static_cast<std::uint64_t>(*seed), *runs, injections);
        if (json) {
            QJsonObject o = report.json(s);
            o.insert(QStringLiteral("plan"),
                     first->found() ? reason::PlanPrinter(world, languageOf(p)).json(first->plan)
                                    : QJsonObject{});
            out() << QString::fromUtf8(QJsonDocument(o).toJson());
        } else {
            out() << report.text(s);
        }
        code = !first->found() ? NoPlan : s.reached == s.runs ? Ok : NotReached;
    }
    out().flush();
    if (code == NoPlan)
        return fail(NoPlan, QStringLiteral("no plan: the goal cannot be reached in this context"));
    return code;
}

int cmdTest(const QStringList &args, const QCommandLineParser &p)
{
    if (args.size() != 1)
        return fail(Usage, QStringLiteral("test takes one model: MODEL.db"));
    auto db = openForReading(args[0]);
    if (!db)
        return fail(Usage, db.error());
    Model model(*db.value(), userName());
    reason::World world(model);
    const bool json = p.isSet(QStringLiteral("json"));
    int passed = 0, failed = 0;
    QJsonArray results;
    for (const Task &task : model.tasks()) {
        const monitor::TaskResult r = monitor::runTask(world, task);
        (r.passed ? passed : failed) += 1;
        if (json) {
            QJsonObject o{{QStringLiteral("name"), r.name},
                          {QStringLiteral("passed"), r.passed},
                          {QStringLiteral("found"), r.found},
                          {QStringLiteral("problems"), QJsonArray::fromStringList(r.problems)},
                          {QStringLiteral("time_ms"), r.milliseconds}};
            if (r.found) {
                o.insert(QStringLiteral("length"), r.length);
                o.insert(QStringLiteral("validity"), r.validity);
            }
            if (r.simulation) {
                o.insert(QStringLiteral("runs"), r.simulation->runs);
                o.insert(QStringLiteral("success_rate"), r.simulation->successRate());
            }
            results.append(o);
        } else {
            out() << (r.passed ? "PASS " : "FAIL ") << r.name << ": " << monitor::describe(task, r)
                  << '\n';
        }
    }
    if (json)
        out() << QString::fromUtf8(QJsonDocument(QJsonObject{{QStringLiteral("tasks"), results},
                                                             {QStringLiteral("passed"), passed},
                                                             {QStringLiteral("failed"), failed}})
                                       .toJson());
    else
        out() << monitor::tally(passed, failed) << '\n';
    out().flush();
    return failed == 0 ? Ok : InputErrors;
}

} // namespace sema::cli
