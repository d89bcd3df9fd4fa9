#include "testutil.h"

#include "notation/apply.h"
#include "notation/loader.h"
#include "notation/parser.h"
#include "reason/world.h"
#include "store/schema.h"
#include "store/transfer.h"

#include <QCoreApplication>
#include <QFile>
#include <QProcess>
#include <QSqlQuery>
#include <QSqlRecord>
#include <QTest>

#include <sqlite3.h>

namespace sema::test {

QString snapshot(const Database &db)
{
    QStringList out;
    QStringList names;
    for (const schema::Table &t : schema::tables())
        if (db.hasTable(t.name))
            names << t.name;
    names.sort();
    for (const QString &t : std::as_const(names)) {
        QSqlQuery q(db.sql());
        q.exec(QStringLiteral("SELECT * FROM %1").arg(t));
        QStringList rows;
        while (q.next()) {
            QStringList cells;
            for (int i = 0; i < q.record().count(); ++i)
                cells << (q.value(i).isNull() ? QStringLiteral("NULL") : q.value(i).toString());
            rows << cells.join(QLatin1Char('|'));
        }
        rows.sort();
        out << QStringLiteral("== %1 (%2)").arg(t).arg(rows.size()) << rows;
    }
    return out.join(QLatin1Char('\n'));
}

QString snapshotFile(const QString &path)
{
    auto db = Database::open(path, Database::Mode::ReadOnly);
    return db ? snapshot(*db.value()) : db.error();
}

bool onServer()
{
    return qEnvironmentVariableIsSet("SEMA_TEST_SERVER");
}

QString newLocation(const QTemporaryDir &dir, const QString &name)
{
    if (!onServer())
        return dir.filePath(name);
    static int counter = 0;
    // One schema per model, named after the process so that runs never meet.
    return qEnvironmentVariable("SEMA_TEST_SERVER") +
           QStringLiteral("&model=t%1_%2").arg(QCoreApplication::applicationPid()).arg(++counter);
}

void discardLocation(const QString &location)
{
    if (isServerLocation(location))
        Database::discard(location);
}

QString sampleCopy(const QTemporaryDir &dir, const QString &name)
{
    const QString location = newLocation(dir, name);
    if (!onServer()) {
        if (!QFile::copy(QStringLiteral(SEMA_SAMPLE_DB), location))
            qFatal("cannot copy the sample to %s", qPrintable(location));
        return location;
    }
    auto sample = Database::open(QStringLiteral(SEMA_SAMPLE_DB), Database::Mode::ReadOnly);
    if (!sample)
        qFatal("%s", qPrintable(sample.error()));
    Result<CopyReport> pushed =
        copyModel(*sample.value(), location, QStringLiteral("tester"), false);
    if (!pushed)
        qFatal("cannot push the sample: %s", qPrintable(pushed.error()));
    return location;
}

Fixture::Fixture()
{
    path = newLocation(dir, QStringLiteral("model.db"));
    auto created = Database::create(path, QStringLiteral("tester"));
    if (!created)
        qFatal("cannot create a model: %s", qPrintable(created.error()));
    db = std::move(created).value();
    model = std::make_unique<Model>(*db, QStringLiteral("tester"));
}

Fixture::~Fixture()
{
    model.reset();
    db.reset();
    discardLocation(path);
}

bool Fixture::load(const QString &text)
{
    auto doc = notation::parse(text, QStringLiteral("test.txt"));
    if (!doc) {
        qWarning("%s", qPrintable(doc.error()));
        return false;
    }
    auto r = notation::load(*model, doc.value());
    if (!r) {
        qWarning("%s", qPrintable(r.error()));
        return false;
    }
    return true;
}

QString sourcePath(const QString &relative)
{
    return QStringLiteral(SEMA_SOURCE_DIR "/") + relative;
}

QByteArray readBytes(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return f.readAll();
}

QString readText(const QString &path)
{
    return QString::fromUtf8(readBytes(path));
}

int runCli(const QStringList &args, QString *out, QString *err)
{
    QProcess p;
    p.start(QStringLiteral(SEMA_CLI), args);
    if (!p.waitForFinished(120000))
        return -1;
    if (out)
        *out = QString::fromUtf8(p.readAllStandardOutput());
    if (err)
        *err = QString::fromUtf8(p.readAllStandardError());
    return p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
}

void writePaperSchemaDatabase(const QString &path)
{
    sqlite3 *h = nullptr;
    sqlite3_open(QFile::encodeName(path).constData(), &h);
    char *error = nullptr;
    const QByteArray schema = readBytes(sourcePath(QStringLiteral("tests/data/paper-schema.sql")));
    if (sqlite3_exec(h, schema.constData(), nullptr, nullptr, &error) != SQLITE_OK)
        qFatal("paper schema: %s", error);
    const char *sql = R"SQL(
INSERT INTO Terms VALUES (10,'Терм','',0,NULL,'robot'),(11,'Мебель','',0,NULL,'robot'),(12,'Шкаф','',0,NULL,'robot'),
  (13,'Шкаф-Платяной','Платяной шкаф',0,NULL,'robot'),(14,'Кабинет','',0,NULL,'robot'),(15,'Помещение','',0,NULL,'robot'),
  (16,'Старый-стул','',1,NULL,'robot');
INSERT INTO Predicates VALUES (20,'ЭТО','',2,2,0,NULL,'robot'),(21,'_НАХОДИТСЯ-В_','',4,2,0,NULL,'robot');
INSERT INTO PredicateTerms VALUES (20,1,10,0,NULL,NULL),(20,2,10,0,NULL,NULL),(21,1,11,0,NULL,NULL),(21,2,15,0,NULL,NULL);
INSERT INTO Props VALUES (30,20,1,11,0,NULL,NULL),(30,20,2,10,0,NULL,NULL),(31,20,1,12,0,NULL,NULL),(31,20,2,11,0,NULL,NULL),
  (32,20,1,13,0,NULL,NULL),(32,20,2,12,0,NULL,NULL),(33,20,1,15,0,NULL,NULL),(33,20,2,10,0,NULL,NULL),
  (34,20,1,14,0,NULL,NULL),(34,20,2,15,0,NULL,NULL),(35,21,1,13,0,NULL,NULL),(35,21,2,14,0,NULL,NULL);
INSERT INTO TermTypes VALUES (10,11,0,NULL,NULL),(10,12,0,NULL,NULL),(10,13,0,NULL,NULL),(11,12,0,NULL,NULL),(11,13,0,NULL,NULL),
  (12,13,0,NULL,NULL),(10,15,0,NULL,NULL),(10,14,0,NULL,NULL),(15,14,0,NULL,NULL);
INSERT INTO PropGroups VALUES (7,30,100,0,NULL,NULL),(7,31,100,0,NULL,NULL),(7,32,100,0,NULL,NULL),(7,33,100,0,NULL,NULL),
  (7,34,100,0,NULL,NULL),(7,35,100,0,NULL,NULL),(8,35,60,0,NULL,NULL);
INSERT INTO Rules VALUES (40,'Перенос','',2,2,0,NULL,NULL);
INSERT INTO RuleVariables VALUES (40,1,11,'?x',0,NULL,NULL),(40,2,15,'?y',0,NULL,NULL);
INSERT INTO RuleStatements VALUES (40,1,1,21,1,1,'?x',11,0,NULL,NULL),(40,1,1,21,2,1,'?y',15,0,NULL,NULL);
)SQL";
    if (sqlite3_exec(h, sql, nullptr, nullptr, &error) != SQLITE_OK)
        qFatal("paper schema: %s", error);
    sqlite3_close(h);
}

reason::FactId fact(reason::World &world, const Model &model, const QString &text)
{
    Result<std::pair<Id, QList<Id>>> f = notation::resolveFact(model, text);
    if (!f)
        qFatal("%s: %s", qPrintable(text), qPrintable(f.error()));
    return world.facts().intern(f->first, {f->second.cbegin(), f->second.cend()});
}

QList<Id> groups(const Model &model, const QStringList &names)
{
    QList<Id> out;
    for (const QString &n : names) {
        const std::optional<Id> g = model.groupId(n);
        if (!g)
            qFatal("no group %s", qPrintable(n));
        out << *g;
    }
    return out;
}

} // namespace sema::test
