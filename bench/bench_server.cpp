// sema-bench-server: several clients editing one model at once, and sema-cli's
// check and plan on a model, on a team server or in a file (docs/performance.md).
//   sema-bench-server edits --at LOCATION [--clients 4] [--edits 1000] [--from MODEL.db]
//   sema-bench-server cli --at LOCATION --task NAME [--from MODEL.db] [--repeat 5]
// LOCATION is where a new model is made for the run (a file that must not exist,
// or a connection naming a model that must not exist); it is removed afterwards
// unless --keep. Exits 1 when an edit was lost, duplicated or missing from the history.
#include "bench_util.h"
#include "check/checker.h"
#include "machine.h"
#include "model/history.h"
#include "model/model.h"
#include "reason/planner.h"
#include "reason/world.h"
#include "stats.h"
#include "store/database.h"
#include "store/location.h"
#include "store/transfer.h"
#include "util/text.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QSet>
#include <QSqlQuery>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <limits>
#include <memory>

using namespace sema;
using sema::bench::die;
using sema::bench::err;
using sema::bench::ms;
using sema::bench::need;
using sema::bench::out;

namespace {

// Each client is a user of its own, so the history tells whose edit each entry is.
QString clientUser(int client)
{
    return L("клиент-%1").arg(client);
}

QString termName(int client, int edit)
{
    return L("Клиент-%1-%2").arg(client).arg(edit, 4, 10, QLatin1Char('0'));
}

// The one clock all processes share (CLOCK_MONOTONIC), so that the clients'
// first and last edits span the run's wall time.
qint64 monotonicNs()
{
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

bool isBusyRefusal(const QString &error)
{
    return error.contains(L("in use by another program"));
}

std::atomic<int> waitNotices{0};

// One client: connects, says "ready", waits for "go" on stdin, then makes its
// edits one transaction each, and prints what it saw as one JSON line.
int runClient(const QString &location, int client, int edits, int attempts)
{
    Database::setWaitNotice([](const QString &) { ++waitNotices; });
    QElapsedTimer opening;
    opening.start();
    auto db = need(Database::open(location, Database::Mode::ReadWrite), "open");
    Model model(*db, clientUser(client));
    const double openMs = ms(opening);
    out() << "ready" << Qt::endl;
    QFile in;
    if (!in.open(stdin, QIODevice::ReadOnly) || in.readLine().trimmed() != "go")
        die(L("client %1: no go").arg(client));

    QJsonArray latencies, failed;
    QStringList errors;
    int retries = 0;
    const qint64 start = monotonicNs();
    for (int i = 1; i <= edits; ++i) {
        const QString name = termName(client, i);
        QElapsedTimer t;
        t.start();
        Result<Edit> made = Error{QString()};
        for (int attempt = 1; attempt <= attempts; ++attempt) {
            made = model.createTerm(name);
            if (made || !isBusyRefusal(made.error()))
                break;
            if (attempt < attempts)
                ++retries;
        }
        latencies << ms(t);
        if (!made) {
            failed << name;
            if (errors.size() < 5)
                errors << made.error();
        }
    }
    const qint64 end = monotonicNs();
    bench::printJson({{L("client"), client},
                      {L("openMs"), openMs},
                      {L("startNs"), QString::number(start)},
                      {L("endNs"), QString::number(end)},
                      {L("latencies"), latencies},
                      {L("retries"), retries},
                      {L("waits"), waitNotices.load()},
                      {L("failed"), failed},
                      {L("errors"), QJsonArray::fromStringList(errors)}});
    return 0;
}

// A fresh model at the location: a copy of the given one, or an empty model.
void makeModel(const QString &location, const QString &from)
{
    if (from.isEmpty()) {
        need(Database::create(location, bench::User), "create");
        return;
    }
    auto source = need(Database::open(from, Database::Mode::ReadOnly), "open the model to copy");
    need(copyModel(*source, location, bench::User, false), "copy the model");
}

struct ClientReport
{
    int client = 0;
    double openMs = 0;
    qint64 startNs = 0, endNs = 0;
    QList<double> latencies;
    int retries = 0, waits = 0;
    QSet<QString> failed;
    QStringList errors;
};

QList<ClientReport> runClients(const QString &location, int clients, int edits, int attempts)
{
    std::vector<std::unique_ptr<QProcess>> processes;
    for (int k = 1; k <= clients; ++k) {
        auto p = std::make_unique<QProcess>();
        p->setProcessChannelMode(QProcess::ForwardedErrorChannel);
        p->start(QCoreApplication::applicationFilePath(),
                 {L("client"), L("--at"), location, L("--client"), QString::number(k), L("--edits"),
                  QString::number(edits), L("--attempts"), QString::number(attempts)});
        processes.push_back(std::move(p));
    }
    // Connecting is not part of the race: every client starts editing at once.
    for (auto &p : processes)
        while (!p->canReadLine())
            if (!p->waitForReadyRead(60000))
                die(L("a client did not connect"));
    for (auto &p : processes) {
        if (p->readLine().trimmed() != "ready")
            die(L("a client did not say ready"));
        p->write("go\n");
        // Unflushed, the word would reach each client only when its turn to be waited for came.
        p->waitForBytesWritten(10000);
        p->closeWriteChannel();
    }
    QList<ClientReport> reports;
    for (auto &p : processes) {
        if (!p->waitForFinished(-1) || p->exitStatus() != QProcess::NormalExit ||
            p->exitCode() != 0)
            die(L("a client failed"));
        const QJsonObject o = QJsonDocument::fromJson(p->readAllStandardOutput()).object();
        ClientReport r;
        r.client = o.value(L("client")).toInt();
        r.openMs = o.value(L("openMs")).toDouble();
        r.startNs = o.value(L("startNs")).toString().toLongLong();
        r.endNs = o.value(L("endNs")).toString().toLongLong();
        for (const QJsonValue v : o.value(L("latencies")).toArray())
            r.latencies << v.toDouble();
        r.retries = o.value(L("retries")).toInt();
        r.waits = o.value(L("waits")).toInt();
        for (const QJsonValue v : o.value(L("failed")).toArray())
            r.failed << v.toString();
        for (const QJsonValue v : o.value(L("errors")).toArray())
            r.errors << v.toString();
        if (r.client == 0 || r.latencies.size() != edits)
            die(L("a client's report is incomplete"));
        reports << r;
    }
    return reports;
}

// What the model held before the clients began.
struct Baseline
{
    qint64 historyCount = 0;
    qint64 lastHistoryId = 0;
};

Baseline baselineOf(const Database &db)
{
    Baseline b;
    b.historyCount = need(history::count(db), "count the history");
    const QList<history::Entry> last = need(history::entries(db, {}, 1), "read the history");
    b.lastHistoryId = last.isEmpty() ? 0 : last.first().id;
    return b;
}

// Every edit a client made is in the model once, by its user, and in the
// history once; every edit refused is in neither. Returns the problems found.
QStringList
verify(const Database &db, const Baseline &before, const QList<ClientReport> &reports, int edits)
{
    QStringList problems;
    QHash<QString, QString> expectedUser; // term -> user, the edits that succeeded
    QHash<QString, int> perUser;
    for (const ClientReport &r : reports)
        for (int i = 1; i <= edits; ++i)
            if (const QString name = termName(r.client, i); !r.failed.contains(name)) {
                expectedUser.insert(name, clientUser(r.client));
                ++perUser[clientUser(r.client)];
            }

    QSqlQuery q(db.sql());
    q.setForwardOnly(true);
    if (!q.exec(L("SELECT ID, Name, RecUser FROM Terms WHERE Deleted = 0 AND Name LIKE "
                  "'Клиент-%'")))
        return {L("cannot read the terms")};
    QHash<QString, int> seen;
    QSet<qint64> termIds;
    int wrongUser = 0, unexpected = 0, rows = 0;
    while (q.next()) {
        ++rows;
        termIds << q.value(0).toLongLong();
        const QString name = q.value(1).toString();
        ++seen[name];
        if (!expectedUser.contains(name))
            ++unexpected;
        else if (expectedUser.value(name) != q.value(2).toString())
            ++wrongUser;
    }
    int lost = 0, duplicated = 0;
    for (auto it = expectedUser.cbegin(); it != expectedUser.cend(); ++it) {
        const int n = seen.value(it.key());
        lost += n == 0;
        duplicated += n > 1;
    }
    if (lost)
        problems << L("%1 edit(s) lost").arg(lost);
    if (duplicated)
        problems << L("%1 term(s) duplicated").arg(duplicated);
    if (unexpected)
        problems << L("%1 term(s) that no successful edit made").arg(unexpected);
    if (wrongUser)
        problems << L("%1 term(s) with another RecUser").arg(wrongUser);
    if (termIds.size() != rows)
        problems << L("term IDs not unique");

    const qint64 total = need(history::count(db), "count the history");
    if (total - before.historyCount != expectedUser.size())
        problems << L("history: %1 new entries, %2 edits")
                        .arg(total - before.historyCount)
                        .arg(expectedUser.size());
    const QList<history::Entry> entries =
        need(history::entries(db, {}, int(total - before.historyCount) + 1), "read the history");
    QSet<qint64> entryIds;
    QHash<QString, int> entriesPerUser;
    QSet<QString> described;
    for (const history::Entry &e : entries) {
        if (e.id <= before.lastHistoryId)
            continue;
        entryIds << e.id;
        ++entriesPerUser[e.user];
        // The entry names its term: "Create term Клиент-2-0017".
        const QString name = e.description.section(QLatin1Char(' '), -1);
        if (e.kind != history::Kind::Edit || expectedUser.value(name) != e.user ||
            described.contains(name))
            problems
                << L("history: unexpected entry %1 (%2, %3)").arg(e.id).arg(e.description, e.user);
        described << name;
    }
    if (entryIds.size() != expectedUser.size())
        problems << L("history: %1 distinct new entry IDs, %2 edits")
                        .arg(entryIds.size())
                        .arg(expectedUser.size());
    for (auto it = perUser.cbegin(); it != perUser.cend(); ++it)
        if (entriesPerUser.value(it.key()) != it.value())
            problems << L("history: %1 entries by %2, who made %3 edits")
                            .arg(entriesPerUser.value(it.key()))
                            .arg(it.key())
                            .arg(it.value());
    return problems;
}

QString fmt(double v)
{
    return QString::number(v, 'f', v < 10 ? 2 : 1);
}

int runEdits(
    const QString &location, const QString &from, int clients, int edits, int attempts, bool keep)
{
    const QString where = bench::machine();
    makeModel(location, from);
    auto db = need(Database::open(location, Database::Mode::ReadOnly), "open");
    const Baseline before = baselineOf(*db);

    const QList<ClientReport> reports = runClients(location, clients, edits, attempts);

    QList<double> all;
    qint64 first = std::numeric_limits<qint64>::max(), last = 0;
    int retries = 0, waits = 0, failures = 0;
    QStringList errors;
    for (const ClientReport &r : reports) {
        all << r.latencies;
        first = std::min(first, r.startNs);
        last = std::max(last, r.endNs);
        retries += r.retries;
        waits += r.waits;
        failures += int(r.failed.size());
        errors << r.errors;
    }
    const QStringList problems = verify(*db, before, reports, edits);
    const double wallS = double(last - first) / 1e9;
    const bench::Summary s = bench::summarize(all);
    // Comparable on both backends, unlike the wait notices (a server's at any
    // wait for the lock, a file's after 100 ms of it).
    const qsizetype slow =
        std::count_if(all.cbegin(), all.cend(), [](double latency) { return latency >= 100; });

    out() << "Machine: " << where << "\n\n";
    out() << "Source: " << bench::sourceState({L("core"), L("bench")}) << "\n\n";
    out() << "Model: " << (from.isEmpty() ? L("an empty model") : from) << " at "
          << (isServerLocation(location) ? L("a server") : L("a file")) << ", " << clients
          << " client process(es) × " << edits << " createTerm edits, up to " << attempts
          << " attempt(s) per edit.\n\n";
    out() << "| clients | edits | wall s | edits/s | p50 ms | p95 ms | max ms | ≥ 100 ms | waits | "
             "retries | failures | verified |\n"
             "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
    out() << "| " << clients << " | " << all.size() << " | " << QString::number(wallS, 'f', 2)
          << " | " << QString::number(double(all.size() - failures) / wallS, 'f', 0) << " | "
          << fmt(s.median) << " | " << fmt(s.p95) << " | " << fmt(s.max) << " | " << slow << " | "
          << waits << " | " << retries << " | " << failures << " | "
          << (problems.isEmpty() ? L("yes") : L("**no**")) << " |\n\n";
    out() << "| client | open ms | wall s | edits/s | p50 ms | p95 ms | max ms |\n"
             "|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const ClientReport &r : reports) {
        const bench::Summary c = bench::summarize(r.latencies);
        const double cs = double(r.endNs - r.startNs) / 1e9;
        out() << "| " << r.client << " | " << fmt(r.openMs) << " | " << QString::number(cs, 'f', 2)
              << " | " << QString::number(double(r.latencies.size()) / cs, 'f', 0) << " | "
              << fmt(c.median) << " | " << fmt(c.p95) << " | " << fmt(c.max) << " |\n";
    }
    out() << '\n';
    for (const QString &e : std::as_const(errors))
        out() << "refused: " << e << '\n';
    for (const QString &p : problems)
        out() << "PROBLEM: " << p << '\n';
    out().flush();
    db.reset();
    if (!keep)
        Database::discard(location);
    return problems.isEmpty() ? 0 : 1;
}

// sema-cli end to end, as a user runs it: process start, connecting, reading
// the model, the work itself. The median of the runs.
int runCli(const QString &location,
           const QString &from,
           const QString &cli,
           const QString &task,
           int repeat,
           bool keep)
{
    const QString where = bench::machine();
    makeModel(location, from);
    struct Command
    {
        QString what;
        QStringList args;
        QList<int> okExits;
    };
    // check exits 1 when the model has errors; that is still a complete check.
    const QList<Command> commands{
        {L("sema-cli stats"), {L("stats"), location}, {0}},
        {L("sema-cli check"), {L("check"), location}, {0, 1}},
        {L("sema-cli plan --task ") + task, {L("plan"), location, L("--task"), task}, {0}},
    };
    out() << "Machine: " << where << "\n\n";
    out() << "Source: " << bench::sourceState({L("core"), L("app"), L("bench")}) << "\n\n";
    out() << "Model: " << from << " at "
          << (isServerLocation(location) ? L("a server") : L("a file")) << ", median of " << repeat
          << " run(s).\n\n";
    out() << "| command | median ms | min ms | max ms |\n|---|---:|---:|---:|\n";
    int status = 0;
    for (const Command &c : commands) {
        QList<double> times;
        for (int i = 0; i < repeat; ++i) {
            QProcess p;
            QElapsedTimer t;
            t.start();
            p.start(cli, c.args);
            if (!p.waitForFinished(-1) || p.exitStatus() != QProcess::NormalExit ||
                !c.okExits.contains(p.exitCode())) {
                err() << c.what << " failed: " << QString::fromUtf8(p.readAllStandardError())
                      << Qt::endl;
                status = 1;
                break;
            }
            times << ms(t);
        }
        const bench::Summary s = bench::summarize(times);
        out() << "| " << c.what << " | " << fmt(s.median) << " | "
              << fmt(times.isEmpty() ? 0 : *std::min_element(times.cbegin(), times.cend())) << " | "
              << fmt(s.max) << " |\n";
    }

    // The same in this process: what of sema-cli's time is the model's reading
    // and the work, and what is the process and the connection.
    QList<double> opens, checks, worlds, plans;
    for (int i = 0; i < repeat; ++i) {
        QElapsedTimer t;
        t.start();
        auto db = need(Database::open(location, Database::Mode::ReadOnly), "open");
        opens << ms(t);
        t.restart();
        need(check::Checker::run(*db), "check");
        checks << ms(t);
        t.restart();
        Model model(*db, bench::User);
        reason::World world(model);
        const std::optional<Id> taskId = model.taskId(task);
        if (!taskId)
            die(L("no task %1").arg(task));
        const Task planned = *model.task(*taskId);
        const std::vector<reason::FactId> goals = need(world.taskGoals(planned), "the goals");
        worlds << ms(t);
        t.restart();
        reason::Planner planner(world);
        if (planner.plan(planned.context, goals).outcome != reason::PlanResult::Outcome::Found)
            die(L("no plan for %1").arg(task));
        plans << ms(t);
    }
    for (const auto &[what, times] :
         {std::pair{L("core: Database::open"), opens},
          std::pair{L("core: check::Checker::run"), checks},
          std::pair{L("core: reason::World and the task's goals"), worlds},
          std::pair{L("core: Planner::plan"), plans}}) {
        const bench::Summary s = bench::summarize(times);
        out() << "| " << what << " | " << fmt(s.median) << " | "
              << fmt(*std::min_element(times.cbegin(), times.cend())) << " | " << fmt(s.max)
              << " |\n";
    }
    out().flush();
    if (!keep)
        Database::discard(location);
    return status;
}

} // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(L("sema-bench-server"));
    out().setEncoding(QStringConverter::Utf8);
    err().setEncoding(QStringConverter::Utf8);

    QCommandLineParser p;
    p.setApplicationDescription(
        L("Concurrent clients editing one model (edits), or sema-cli's check and plan on a "
          "model (cli), on a server or in a file; prints markdown tables."));
    p.addHelpOption();
    p.addPositionalArgument(L("mode"), L("edits, cli (or client: one client of edits)."));
    auto opt = [&](const char *name, const char *help, const char *valueName,
                   const QString &def = {}) {
        QCommandLineOption o(QString::fromLatin1(name), QString::fromUtf8(help),
                             QString::fromLatin1(valueName));
        if (!def.isEmpty())
            o.setDefaultValue(def);
        p.addOption(o);
    };
    opt("at", "Where to make the model: a new file, or a connection naming a new model.",
        "LOCATION");
    opt("from", "The model to copy there (edits: default an empty model; cli: the sample).",
        "MODEL.db");
    opt("clients", "Client processes (default 4).", "N", L("4"));
    opt("edits", "Edits per client (default 1000).", "N", L("1000"));
    opt("attempts", "Tries of an edit refused as in use (default 3).", "N", L("3"));
    opt("client", "Internal: this process is client K.", "K");
    opt("cli", "The sema-cli executable.", "PATH", QStringLiteral(SEMA_CLI));
    opt("task", "The task to plan (cli).", "NAME", L("В-кухню-утром"));
    opt("repeat", "Runs of each command (cli, default 5).", "N", L("5"));
    p.addOption({L("keep"), L("Keep the model made for the run.")});
    p.process(app);

    const QString mode = p.positionalArguments().value(0);
    const QString location = p.value(L("at"));
    if (location.isEmpty())
        die(L("--at LOCATION is required"));
    const int edits = p.value(L("edits")).toInt();
    const int attempts = std::max(1, p.value(L("attempts")).toInt());
    if (mode == L("client"))
        return runClient(location, p.value(L("client")).toInt(), edits, attempts);
    if (mode == L("edits"))
        return runEdits(location, p.value(L("from")), std::max(1, p.value(L("clients")).toInt()),
                        edits, attempts, p.isSet(L("keep")));
    if (mode == L("cli"))
        return runCli(location,
                      p.isSet(L("from")) ? p.value(L("from")) : QStringLiteral(SEMA_SAMPLE_DB),
                      p.value(L("cli")), p.value(L("task")),
                      std::max(1, p.value(L("repeat")).toInt()), p.isSet(L("keep")));
    die(L("the mode is edits or cli"));
}
