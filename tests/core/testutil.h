#pragma once

#include "model/model.h"
#include "reason/facts.h"
#include "store/database.h"

#include <QString>
#include <QTemporaryDir>

#include <memory>

namespace sema::reason {
class World;
}

namespace sema::test {

// Every row of every table, sorted: two equal snapshots mean two equal databases.
QString snapshot(const Database &db);
// The snapshot of a database file, opened read-only.
QString snapshotFile(const QString &path);

// The PostgreSQL server the tests run against, when SEMA_TEST_SERVER names one
// (postgresql://…, without ?model=): the same suites then store every model
// they make there instead of in files (tests/CMakeLists.txt, NAME@postgresql).
bool onServer();
// Where a test's new model goes: a file in dir, or a schema of its own on the
// test server (dropped by discardLocation, or when the cluster is stopped).
QString newLocation(const QTemporaryDir &dir, const QString &name);
void discardLocation(const QString &location);
// A copy of the sample apartment model at a new location (file or server).
QString sampleCopy(const QTemporaryDir &dir, const QString &name = QStringLiteral("sample.db"));

// A new empty model in a temporary directory, or on the test server.
struct Fixture
{
    QTemporaryDir dir;
    std::unique_ptr<Database> db;
    std::unique_ptr<Model> model;
    QString path;

    Fixture();
    ~Fixture();
    // Loads notation text; fails the test on an error.
    bool load(const QString &text);
};

QString sourcePath(const QString &relative);
QString readText(const QString &path);
QByteArray readBytes(const QString &path);

// Runs sema-cli; returns the exit code, filling stdout and stderr.
int runCli(const QStringList &args, QString *out = nullptr, QString *err = nullptr);

// Writes a database in the paper's schema as another tool would: the paper's
// tables and columns, no Sema extensions, no constraints, no Groups table.
void writePaperSchemaDatabase(const QString &path);

// A fact as the notation writes it, interned in the world (fatal when the
// model has no such predicate or term: a broken test).
reason::FactId fact(reason::World &world, const Model &model, const QString &text);
// Groups by name, in order (fatal when one is missing).
QList<Id> groups(const Model &model, const QStringList &names);

} // namespace sema::test
