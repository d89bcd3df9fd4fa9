#include "simulationdata.h"

#include "model/model.h"
#include "monitor/report.h"
#include "reason/planformat.h"
#include "reason/world.h"
#include "store/database.h"

#include <QCoreApplication>

#include <algorithm>
#include <memory>
#include <unordered_map>

namespace sema::ui::sim {

using namespace sema::monitor;
using reason::FactId;

namespace {

class Tr
{
    Q_DECLARE_TR_FUNCTIONS(SimulationView)
};

// A connection, model, world and simulator made and destroyed on the calling
// thread (a QtSql connection belongs to the thread that opened it).
struct Opened
{
    std::unique_ptr<Database> db;
    std::unique_ptr<Model> model;
    std::unique_ptr<reason::World> world;
    std::unique_ptr<Simulator> sim;
};

Result<Opened> open(const Request &rq, const std::atomic<bool> *cancel)
{
    Result<std::unique_ptr<Database>> db =
        Database::open(rq.databasePath, Database::Mode::ReadOnly);
    if (!db)
        return Error{Tr::tr("The model could not be opened: %1").arg(db.error())};
    Opened o;
    o.db = std::move(db).value();
    o.model = std::make_unique<Model>(*o.db);
    o.world = std::make_unique<reason::World>(*o.model);
    std::vector<FactId> goals;
    for (const reason::Fact &f : rq.goals)
        goals.push_back(o.world->facts().intern(f));
    MonitorOptions options;
    options.maxReplans = rq.maxReplans;
    options.scriptsFirst = rq.scriptsFirst;
    options.cancel = cancel;
    o.sim = std::make_unique<Simulator>(*o.world, rq.context, std::move(goals), options);
    return o;
}

// The run's facts as model-level facts, each once, in the order first met.
class FactIndex
{
public:
    FactIndex(const reason::World &world,
              const Simulator &sim,
              const reason::PlanPrinter &printer,
              Run &run)
        : m_world(world)
        , m_sim(sim)
        , m_printer(printer)
        , m_run(run)
    {}
    int operator()(FactId f)
    {
        if (f == reason::NoFact)
            return -1;
        const auto [it, fresh] = m_index.emplace(f, int(m_run.facts.size()));
        if (fresh) {
            m_run.facts.append(m_world.facts().fact(f));
            m_run.factTexts.append(m_printer.fact(f));
            m_run.derived.append(m_sim.derived(f));
        }
        return it->second;
    }
    QList<int> operator()(const std::vector<FactId> &list)
    {
        QList<int> out;
        out.reserve(qsizetype(list.size()));
        for (FactId f : list)
            out.append((*this)(f));
        return out;
    }

private:
    const reason::World &m_world;
    const Simulator &m_sim;
    const reason::PlanPrinter &m_printer;
    Run &m_run;
    std::unordered_map<FactId, int> m_index;
};

QString taskText(const reason::PlanPrinter &printer, const Simulator &sim)
{
    QStringList goals, groups;
    for (FactId f : sim.goals())
        goals << printer.fact(f);
    for (Id g : sim.context())
        groups << printer.names().group(g);
    return Tr::tr("Goal %1 in the context %2")
        .arg(goals.join(QStringLiteral(", ")), groups.join(QStringLiteral(", ")));
}

QStringList warningsOf(Simulator &sim)
{
    QStringList out = sim.warnings();
    out += sim.firstPlan()->warnings;
    out.removeDuplicates();
    return out;
}

} // namespace

Result<Run> simulate(const Request &request, quint64 seed, const std::atomic<bool> *cancel)
{
    Result<Opened> opened = open(request, cancel);
    if (!opened)
        return Error{opened.error()};
    const reason::World &world = *opened->world;
    Simulator &sim = *opened->sim;
    const Report report(world, sim, request.language);
    const reason::PlanPrinter printer(world, request.language);

    Run out;
    out.task = taskText(printer, sim);
    out.warnings = warningsOf(sim);
    const RunResult r = sim.run(seed);
    out.seed = r.seed;
    out.end = r.end;
    out.steps = r.steps;
    out.replans = r.replans;
    FactIndex index(world, sim, printer, out);
    out.world = index(r.world);
    // The start beliefs in FactId order: a hash has none, and a run must print alike.
    std::vector<std::pair<FactId, int>> start(sim.contextState().begin(), sim.contextState().end());
    std::sort(start.begin(), start.end());
    for (const auto &[f, v] : start)
        out.beliefs.append({index(f), 0, v});
    for (const auto &p : r.plans) {
        PlanInfo info;
        info.found = p->found();
        info.source = report.planSource(*p);
        info.validity = p->plan.validity;
        for (const reason::PlanStep &s : p->plan.steps)
            info.actions << printer.action(s);
        out.plans.append(info);
    }
    out.entries.reserve(qsizetype(r.trace.size()));
    for (const TraceEntry &e : r.trace) {
        Entry x;
        x.kind = e.kind;
        x.plan = e.plan;
        x.step = e.step;
        x.runStep = e.runStep;
        x.when = e.when;
        x.fact = index(e.fact);
        x.holds = e.holds;
        x.place = report.place(e);
        x.text = report.describe(r, e);
        x.added = index(e.added);
        x.removed = index(e.removed);
        for (const BeliefChange &c : e.beliefs)
            x.beliefs.append({index(c.fact), c.from, c.to});
        out.entries.append(std::move(x));
    }
    out.endText = report.endText(r);
    out.text = report.text(r);
    out.json = report.json(r);
    return out;
}

Result<Stats> monteCarlo(const Request &request,
                         quint64 firstSeed,
                         int runs,
                         const std::atomic<bool> *cancel,
                         const std::function<void(int, int)> &progress)
{
    Result<Opened> opened = open(request, cancel);
    if (!opened)
        return Error{opened.error()};
    const reason::World &world = *opened->world;
    Simulator &sim = *opened->sim;
    const Report report(world, sim, request.language);
    const reason::PlanPrinter printer(world, request.language);

    Stats out;
    out.task = taskText(printer, sim);
    out.warnings = warningsOf(sim);
    const Statistics s = sim.monteCarlo(firstSeed, runs, {}, progress);
    out.requested = runs;
    out.runs = s.runs;
    out.reached = s.reached;
    out.noPlan = s.noPlan;
    out.replanLimit = s.replanLimit;
    out.firstSeed = s.firstSeed;
    out.meanSteps = s.meanSteps;
    out.meanReplans = s.meanReplans;
    out.cancelled = s.cancelled;
    out.milliseconds = s.milliseconds;
    for (const FailureCount &c : s.failures)
        out.failures.append({world.facts().fact(c.fact), printer.fact(c.fact), c.failures, c.runs,
                             c.unreached, c.validity});
    out.text = report.text(s);
    out.json = report.json(s);
    return out;
}

} // namespace sema::ui::sim
