// sema-bench: timings of the shared core on large synthetic models (docs/performance.md).
//
// The driver generates a model with sema-gen for each size, then runs every stage in a
// child process of its own (this executable again, with --stage), so each stage starts
// with a fresh heap, its peak RSS is its own (wait4's ru_maxrss) and one stage cannot
// skew another. A stage times its parts with QElapsedTimer around core API calls and
// prints one JSON object; the driver prints a markdown table.
//
// With --cli PATH it also times the sema-cli commands end to end (process start included).
// --sql/--sql-after (with --stage) run extra SQL on the stage's connection: what-if
// measurements of a proposed core fix, never part of the default run.
#include "bench_stages.h"
#include "bench_util.h"
#include "machine.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QSqlQuery>
#include <QStringDecoder>
#include <QTemporaryDir>
#include <QTextStream>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fcntl.h>
#include <optional>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace sema;

using namespace sema::bench;

namespace {
// ------------------------------------------------------------------ driver side

struct Run
{
    int exitCode = -1;
    double wallMs = 0, userMs = 0, sysMs = 0;
    qint64 maxRssKb = 0;
    QByteArray stdoutText, stderrText;
    QJsonObject json; // the stage's last output line, when it is JSON
    double cpuMs() const { return userMs + sysMs; }
};

// fork + exec + wait4: the child's own wall time, CPU time and peak RSS.
Run spawn(const QStringList &args, const QString &stdoutFile)
{
    Run r;
    const QString errFile = stdoutFile + QStringLiteral(".stderr");
    QList<QByteArray> argv8;
    for (const QString &a : args)
        argv8 << QFile::encodeName(a);
    QList<char *> argv;
    for (QByteArray &a : argv8)
        argv << a.data();
    argv << nullptr;
    const QByteArray outPath = QFile::encodeName(stdoutFile), errPath = QFile::encodeName(errFile);
    out().flush();
    err().flush();
    std::fflush(nullptr);
    QElapsedTimer t;
    t.start();
    const pid_t pid = fork();
    if (pid < 0)
        die(QStringLiteral("fork failed"));
    if (pid == 0) {
        const int o = ::open(outPath.constData(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int e = ::open(errPath.constData(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (o < 0 || e < 0)
            _exit(127);
        dup2(o, 1);
        dup2(e, 2);
        ::close(o);
        ::close(e);
        execv(argv[0], argv.data());
        _exit(127);
    }
    int status = 0;
    struct rusage ru = {};
    if (wait4(pid, &status, 0, &ru) < 0)
        die(QStringLiteral("wait4 failed"));
    r.wallMs = ms(t);
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.userMs = double(ru.ru_utime.tv_sec) * 1e3 + double(ru.ru_utime.tv_usec) / 1e3;
    r.sysMs = double(ru.ru_stime.tv_sec) * 1e3 + double(ru.ru_stime.tv_usec) / 1e3;
    r.maxRssKb = ru.ru_maxrss;
    QFile so(stdoutFile), se(errFile);
    if (so.open(QIODevice::ReadOnly) && so.size() < (1 << 20))
        r.stdoutText = so.readAll();
    if (se.open(QIODevice::ReadOnly))
        r.stderrText = se.readAll();
    const QList<QByteArray> lines = r.stdoutText.trimmed().split('\n');
    if (!lines.isEmpty())
        r.json = QJsonDocument::fromJson(lines.last()).object();
    return r;
}

struct Row
{
    QString size, what, detail, target, verdict;
    double wallMs = -1, cpuMs = -1;
    qint64 rssKb = -1;
};

QString fmtMs(double v)
{
    if (v < 0)
        return QStringLiteral("–");
    if (v < 10)
        return QString::number(v, 'f', 2);
    if (v < 1000)
        return QString::number(v, 'f', 1);
    return QString::number(v, 'f', 0);
}

QString fmtMb(qint64 kb)
{
    return kb < 0 ? QStringLiteral("–") : QString::number(double(kb) / 1024.0, 'f', 0);
}

QString verdict(double valueMs, double targetMs)
{
    if (valueMs <= targetMs)
        return QStringLiteral("ok");
    return QStringLiteral("**missed ×%1**").arg(valueMs / targetMs, 0, 'f', 1);
}

class Driver
{
public:
    QString self, gen, cli, workdir;
    QList<qint64> sizes;
    int rowsPerTerm = 10;
    int edits = 200;
    int repeat = 1;
    quint64 seed = 1;
    bool keep = false;
    QList<Row> rows;

    int run();

private:
    Run stage(const QStringList &args, const QString &name);
    Run best(const std::function<Run()> &once);
    void benchSize(qint64 terms);
    void benchCli(qint64 terms, const QString &file);
};

Run Driver::stage(const QStringList &args, const QString &name)
{
    Run r =
        spawn(QStringList{self} + args, workdir + QLatin1Char('/') + name + QStringLiteral(".out"));
    if (r.exitCode != 0)
        die(QStringLiteral("stage %1 failed (exit %2): %3")
                .arg(args.join(QLatin1Char(' ')))
                .arg(r.exitCode)
                .arg(QString::fromUtf8(r.stderrText.trimmed())));
    return r;
}

// The repetition with the median in-process total (or the only one).
Run Driver::best(const std::function<Run()> &once)
{
    QList<Run> runs;
    for (int i = 0; i < repeat; ++i)
        runs << once();
    std::sort(runs.begin(), runs.end(), [](const Run &a, const Run &b) {
        return a.json.value(QStringLiteral("total")).toDouble() <
               b.json.value(QStringLiteral("total")).toDouble();
    });
    return runs[(runs.size() - 1) / 2];
}

void Driver::benchSize(qint64 terms)
{
    const QString size =
        terms % 1000 == 0 ? QStringLiteral("%1k").arg(terms / 1000) : QString::number(terms);
    const qint64 propRows = terms * rowsPerTerm;
    const QString base = workdir + QStringLiteral("/model-") + size;
    const QString file = base + QStringLiteral(".txt");
    const QString db = base + QStringLiteral(".db");
    err() << "sema-bench: " << size << ": generating " << terms << " terms, " << propRows
          << " prop rows" << Qt::endl;
    Run g = spawn({gen, QStringLiteral("--terms"), QString::number(terms),
                   QStringLiteral("--prop-rows"), QString::number(propRows),
                   QStringLiteral("--seed"), QString::number(seed), QStringLiteral("-o"), file},
                  base + QStringLiteral(".gen.out"));
    if (g.exitCode != 0)
        die(QStringLiteral("sema-gen failed: ") + QString::fromUtf8(g.stderrText));
    rows << Row{
        size,
        QStringLiteral("generate (sema-gen)"),
        QStringLiteral("%1 MB of text").arg(double(QFileInfo(file).size()) / 1048576.0, 0, 'f', 1),
        QString(),
        QString(),
        g.wallMs,
        g.cpuMs(),
        g.maxRssKb};

    // (a) load into a fresh model
    int attempt = 0;
    Run load = best([&] {
        const QString path = base + QStringLiteral("-load%1.db").arg(attempt++);
        for (const QString &suffix : {QString(), QStringLiteral("-wal"), QStringLiteral("-shm")})
            QFile::remove(path + suffix);
        err() << "sema-bench: " << size << ": load" << Qt::endl;
        Run r = stage({QStringLiteral("--stage"), QStringLiteral("load"), QStringLiteral("--db"),
                       path, QStringLiteral("--file"), file},
                      QStringLiteral("load-") + size);
        r.json.insert(QStringLiteral("path"), path);
        return r;
    });
    // Keep the median run's model; the others go.
    for (int i = 0; i < attempt; ++i) {
        const QString path = base + QStringLiteral("-load%1.db").arg(i);
        if (path == load.json.value(QStringLiteral("path")).toString())
            continue;
        for (const QString &suffix : {QString(), QStringLiteral("-wal"), QStringLiteral("-shm")})
            QFile::remove(path + suffix);
    }
    for (const QString &suffix : {QString(), QStringLiteral("-wal"), QStringLiteral("-shm")}) {
        QFile::remove(db + suffix);
        QFile::rename(load.json.value(QStringLiteral("path")).toString() + suffix, db + suffix);
    }
    const QJsonObject st = load.json.value(QStringLiteral("stats")).toObject();
    auto n = [&](const char *key) {
        return st.value(QString::fromLatin1(key)).toInteger();
    };
    rows << Row{
        size,
        QStringLiteral("(a) load into a fresh model"),
        QStringLiteral("read %1 + parse %2 + load %3 ms; %4 terms (%5 types), %6 TermTypes, "
                       "%7 props = %8 rows, %9 memberships")
            .arg(fmtMs(load.json.value(QStringLiteral("read")).toDouble()),
                 fmtMs(load.json.value(QStringLiteral("parse")).toDouble()),
                 fmtMs(load.json.value(QStringLiteral("load")).toDouble()))
            .arg(n("terms"))
            .arg(n("typeTerms"))
            .arg(n("termTypes"))
            .arg(n("props"))
            .arg(n("propRows"))
            .arg(n("memberships")),
        QStringLiteral("≤ 5 s at 100k"),
        terms == 100000 ? verdict(load.json.value(QStringLiteral("total")).toDouble(), 5000)
                        : QString(),
        load.json.value(QStringLiteral("total")).toDouble(),
        load.cpuMs(),
        load.maxRssKb};

    // (b) open + the first screen's reads
    Run open = best([&] {
        err() << "sema-bench: " << size << ": open" << Qt::endl;
        return stage(
            {QStringLiteral("--stage"), QStringLiteral("open"), QStringLiteral("--db"), db},
            QStringLiteral("open-") + size);
    });
    const QJsonObject &o = open.json;
    auto v = [](const QJsonObject &j, const char *key) {
        return j.value(QString::fromLatin1(key)).toDouble();
    };
    rows << Row{size,
                QStringLiteral("(b) open + first view"),
                QStringLiteral("Database::open %1 + terms() %2 + predicates()/groups() %3 + "
                               "subclasses(Терм) %4 ms")
                    .arg(fmtMs(v(o, "open")), fmtMs(v(o, "terms")),
                         fmtMs(v(o, "predicates_groups")), fmtMs(v(o, "tree_top"))),
                QStringLiteral("≤ 0.5 s at 100k"),
                terms == 100000 ? verdict(v(o, "total"), 500) : QString(),
                v(o, "total"),
                open.cpuMs(),
                open.maxRssKb};
    rows << Row{size,
                QStringLiteral("    not in the first view"),
                QStringLiteral("stats() %1, props() %2 (%3 props), memberships() %4 ms")
                    .arg(fmtMs(v(o, "stats_ms")), fmtMs(v(o, "props_ms")))
                    .arg(o.value(QStringLiteral("props")).toInteger())
                    .arg(fmtMs(v(o, "memberships_ms"))),
                QString(),
                QString(),
                -1,
                -1,
                -1};

    // (c) dump
    Run dump = best([&] {
        err() << "sema-bench: " << size << ": dump" << Qt::endl;
        return stage({QStringLiteral("--stage"), QStringLiteral("dump"), QStringLiteral("--db"), db,
                      QStringLiteral("--out"), base + QStringLiteral("-dump.txt")},
                     QStringLiteral("dump-") + size);
    });
    rows << Row{size,
                QStringLiteral("(c) dump"),
                QStringLiteral("open %1 + print %2 + write %3 ms; %4 MB")
                    .arg(fmtMs(v(dump.json, "open")), fmtMs(v(dump.json, "print")),
                         fmtMs(v(dump.json, "write")))
                    .arg(v(dump.json, "bytes") / 1048576.0, 0, 'f', 1),
                QString(),
                QString(),
                v(dump.json, "total"),
                dump.cpuMs(),
                dump.maxRssKb};

    // (d) export --robot
    Run exp = best([&] {
        err() << "sema-bench: " << size << ": export" << Qt::endl;
        return stage({QStringLiteral("--stage"), QStringLiteral("export"), QStringLiteral("--db"),
                      db, QStringLiteral("--out"), base + QStringLiteral("-robot.db")},
                     QStringLiteral("export-") + size);
    });
    rows << Row{size,
                QStringLiteral("(d) export --robot"),
                QStringLiteral("%1 prop rows, %2 TermTypes; %3 MB")
                    .arg(exp.json.value(QStringLiteral("propRows")).toInteger())
                    .arg(exp.json.value(QStringLiteral("termTypes")).toInteger())
                    .arg(v(exp.json, "bytes") / 1048576.0, 0, 'f', 1),
                QString(),
                QString(),
                v(exp.json, "total"),
                exp.cpuMs(),
                exp.maxRssKb};

    // (e) superclass edits
    err() << "sema-bench: " << size << ": " << edits << " superclass edits" << Qt::endl;
    Run ed = stage({QStringLiteral("--stage"), QStringLiteral("edit"), QStringLiteral("--db"), db,
                    QStringLiteral("--edits"), QString::number(edits), QStringLiteral("--seed"),
                    QString::number(seed)},
                   QStringLiteral("edit-") + size);
    auto sum = [&](const char *key) {
        return ed.json.value(QString::fromLatin1(key)).toObject();
    };
    const double floorMedian = sum("floor").value(QStringLiteral("median")).toDouble();
    auto editRow = [&](const char *key, const QString &what, bool targeted) {
        const QJsonObject s = sum(key);
        const double med = s.value(QStringLiteral("median")).toDouble();
        const double p95 = s.value(QStringLiteral("p95")).toDouble();
        QString detail =
            QStringLiteral("median %1, p95 %2, max %3 ms (n = %4)")
                .arg(fmtMs(med), fmtMs(p95), fmtMs(s.value(QStringLiteral("max")).toDouble()))
                .arg(s.value(QStringLiteral("n")).toInt());
        if (targeted)
            detail +=
                QStringLiteral("; median − floor %1 ms").arg(fmtMs(qMax(0.0, med - floorMedian)));
        rows << Row{size,
                    what,
                    detail,
                    targeted ? QStringLiteral("≤ 5 ms at 100k") : QString(),
                    targeted && terms == 100000 ? verdict(p95, 5) : QString(),
                    med,
                    -1,
                    -1};
    };
    const qsizetype firstEdit = rows.size();
    editRow("add", QStringLiteral("(e) addSuperclass, leaf term"), true);
    editRow("remove", QStringLiteral("(e) removeSuperclass, leaf term"), true);
    editRow("undo", QStringLiteral("(e) undo of addSuperclass, leaf term"), true);
    editRow("floor", QStringLiteral("    floor: describeTerm, unchanged (one UPDATE + commit)"),
            false);
    editRow("type_add",
            QStringLiteral("    addSuperclass, type-term (%1 terms below on average)")
                .arg(v(ed.json, "type_below_mean"), 0, 'f', 0),
            false);
    editRow("type_remove", QStringLiteral("    removeSuperclass, type-term"), false);
    rows[firstEdit].rssKb = ed.maxRssKb; // of the whole edit stage, setup and checks included

    if (!cli.isEmpty())
        benchCli(terms, file);
    if (!keep)
        for (const QString &f :
             QDir(workdir).entryList({QStringLiteral("model-") + size + QStringLiteral("*")}))
            QFile::remove(workdir + QLatin1Char('/') + f);
}

// The same through sema-cli: what a script or CI sees, process start included.
void Driver::benchCli(qint64 terms, const QString &file)
{
    const QString size =
        terms % 1000 == 0 ? QStringLiteral("%1k").arg(terms / 1000) : QString::number(terms);
    const QString db = workdir + QStringLiteral("/model-") + size + QStringLiteral("-cli.db");
    for (const QString &suffix : {QString(), QStringLiteral("-wal"), QStringLiteral("-shm")})
        QFile::remove(db + suffix);
    auto run = [&](const QString &what, const QStringList &args, const QString &name) {
        err() << "sema-bench: " << size << ": sema-cli " << args.first() << Qt::endl;
        Run r = spawn(QStringList{cli} + args, workdir + QStringLiteral("/model-") + size + name);
        if (r.exitCode != 0)
            die(QStringLiteral("sema-cli %1 failed: %2")
                    .arg(args.join(QLatin1Char(' ')), QString::fromUtf8(r.stderrText)));
        rows << Row{size, what, QString(), QString(), QString(), r.wallMs, r.cpuMs(), r.maxRssKb};
    };
    run(QStringLiteral("sema-cli init"), {QStringLiteral("init"), db},
        QStringLiteral("-cli-init.out"));
    run(QStringLiteral("sema-cli load"), {QStringLiteral("load"), db, file},
        QStringLiteral("-cli-load.out"));
    run(QStringLiteral("sema-cli stats"), {QStringLiteral("stats"), db},
        QStringLiteral("-cli-stats.out"));
    run(QStringLiteral("sema-cli dump"), {QStringLiteral("dump"), db},
        QStringLiteral("-cli-dump.txt"));
    const QString robot =
        workdir + QStringLiteral("/model-") + size + QStringLiteral("-cli-robot.db");
    QFile::remove(robot);
    run(QStringLiteral("sema-cli export --robot"),
        {QStringLiteral("export"), db, QStringLiteral("--robot"), robot},
        QStringLiteral("-cli-export.out"));
}

int Driver::run()
{
    const QString where = machine();
    const QString source = sourceState({QStringLiteral("core")});
    for (qint64 s : std::as_const(sizes))
        benchSize(s);
    double load[3] = {0, 0, 0};
    getloadavg(load, 3);
    out() << "Machine: " << where << "; after " << QString::number(load[0], 'f', 2) << "\n\n";
    out() << "Source: " << source << "\n\n";
    out() << "Sizes: terms as given, " << rowsPerTerm << " Props rows per term, seed " << seed
          << ", " << edits << " edits, median of " << repeat << " run(s) per stage.\n\n";
    out() << "| size | what | time (ms) | CPU (ms) | peak RSS (MB) | target | result | detail |\n";
    out() << "|---|---|---:|---:|---:|---|---|---|\n";
    for (const Row &r : std::as_const(rows))
        out() << "| " << r.size << " | " << r.what << " | " << fmtMs(r.wallMs) << " | "
              << fmtMs(r.cpuMs) << " | " << fmtMb(r.rssKb) << " | " << r.target << " | "
              << r.verdict << " | " << r.detail << " |\n";
    out().flush();
    return 0;
}

} // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("sema-bench"));
    out().setEncoding(QStringConverter::Utf8);
    err().setEncoding(QStringConverter::Utf8);

    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Benchmarks of the Sema core on synthetic models; prints a markdown table."));
    p.addHelpOption();
    auto opt = [&](const char *name, const char *help, const char *valueName,
                   const char *def = nullptr) {
        QCommandLineOption o(QString::fromLatin1(name), QString::fromUtf8(help),
                             QString::fromLatin1(valueName));
        if (def)
            o.setDefaultValue(QString::fromLatin1(def));
        p.addOption(o);
    };
    opt("sizes", "Term counts, comma-separated (default 10000,100000).", "N,N", "10000,100000");
    opt("rows-per-term", "Props rows per term (default 10: 1M rows at 100k terms).", "K", "10");
    opt("edits", "Superclass edits per kind (default 200).", "N", "200");
    opt("repeat", "Runs of load/open/dump/export; the median is reported (default 1).", "N", "1");
    opt("seed", "Seed of the model and of the edits (default 1).", "N", "1");
    opt("workdir", "Directory for the models (default: a temporary directory).", "DIR");
    opt("gen", "The sema-gen executable (default: next to sema-bench).", "PATH");
    opt("cli", "Also time these sema-cli commands end to end.", "PATH");
    p.addOption({QStringLiteral("keep"), QStringLiteral("Keep the generated files.")});
    // Internal: one stage in this process.
    opt("stage", "Internal: run one stage (load, open, dump, export, edit).", "NAME");
    opt("db", "Internal: the model of the stage.", "FILE");
    opt("file", "Internal: the notation file of the load stage.", "FILE");
    opt("out", "Internal: the output file of the dump and export stages.", "FILE");
    opt("sql",
        "What-if, with --stage load or edit: run this SQL on the stage's connection first "
        "(repeatable), e.g. 'PRAGMA cache_size = -262144' or 'ANALYZE'.",
        "SQL");
    opt("sql-after",
        "What-if, with --stage load: run this SQL after the load, inside its timing "
        "(repeatable), e.g. to recreate indexes that --sql dropped.",
        "SQL");
    p.process(app);

    auto intValue = [&](const char *name) {
        bool ok = false;
        const qint64 v = p.value(QString::fromLatin1(name)).toLongLong(&ok);
        if (!ok || v < 0)
            die(QStringLiteral("--%1 takes a number").arg(QString::fromLatin1(name)));
        return v;
    };
    const QString stage = p.value(QStringLiteral("stage"));
    const QString db = p.value(QStringLiteral("db"));
    if (stage == QLatin1String("load"))
        stageLoad(db, p.value(QStringLiteral("file")), p.values(QStringLiteral("sql")),
                  p.values(QStringLiteral("sql-after")));
    else if (stage == QLatin1String("open"))
        stageOpen(db);
    else if (stage == QLatin1String("dump"))
        stageDump(db, p.value(QStringLiteral("out")));
    else if (stage == QLatin1String("export"))
        stageExport(db, p.value(QStringLiteral("out")));
    else if (stage == QLatin1String("edit"))
        stageEdit(db, int(intValue("edits")), quint64(intValue("seed")),
                  p.values(QStringLiteral("sql")));
    else if (!stage.isEmpty())
        die(QStringLiteral("unknown stage '%1'").arg(stage));
    if (!stage.isEmpty())
        return 0;

    Driver d;
    d.self = QCoreApplication::applicationFilePath();
    d.gen = p.isSet(QStringLiteral("gen"))
                ? p.value(QStringLiteral("gen"))
                : QCoreApplication::applicationDirPath() + QStringLiteral("/sema-gen");
    d.gen = QFileInfo(d.gen).absoluteFilePath();
    if (p.isSet(QStringLiteral("cli")))
        d.cli = QFileInfo(p.value(QStringLiteral("cli"))).absoluteFilePath();
    for (const QString &s :
         p.value(QStringLiteral("sizes")).split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        bool ok = false;
        const qint64 n = s.trimmed().toLongLong(&ok);
        if (!ok || n < 100)
            die(QStringLiteral("--sizes takes term counts of at least 100, not '%1'").arg(s));
        d.sizes << n;
    }
    d.rowsPerTerm = int(intValue("rows-per-term"));
    d.edits = qMax(1, int(intValue("edits")));
    d.repeat = qMax(1, int(intValue("repeat")));
    d.seed = quint64(intValue("seed"));
    d.keep = p.isSet(QStringLiteral("keep"));
    std::optional<QTemporaryDir> temp;
    if (p.isSet(QStringLiteral("workdir"))) {
        d.workdir = QFileInfo(p.value(QStringLiteral("workdir"))).absoluteFilePath();
        QDir().mkpath(d.workdir);
    } else {
        temp.emplace(QDir::tempPath() + QStringLiteral("/sema-bench-XXXXXX"));
        if (!temp->isValid())
            die(QStringLiteral("cannot make a temporary directory"));
        temp->setAutoRemove(!d.keep);
        d.workdir = temp->path();
    }
    if (!QFileInfo(d.gen).isExecutable())
        die(d.gen + QStringLiteral(": not found (build sema-gen or pass --gen)"));
    return d.run();
}
