#pragma once

#include <QString>
#include <QStringList>

namespace sema::schema {

// 'SEMA' in PRAGMA application_id marks a Sema file.
constexpr int ApplicationId = 0x53454D41;
// PRAGMA user_version of the current schema. Older Sema files are migrated on open for writing.
// 2: the change history (History, HistoryElements).
constexpr int Version = 2;

// Column layout of a table, key columns first. The change journal uses it to
// capture and restore whole rows, so every table Sema writes is described here.
struct Table
{
    QString name;
    QStringList keys;
    QStringList columns; // all columns, keys included, in this order
    bool audited = true; // has Deleted, RecDate, RecUser
};

// The model's tables: what the robot, the checker and undo know.
const QList<Table> &tables();
// Sema's record of every edit (core/model/history.h): copied with a model, never
// checked, exported or journalled, so an undo does not undo its own record.
const QList<Table> &historyTables();
// A table of either list by name.
const Table &table(const QString &name);

// The SQL dialects a model is stored in: an SQLite file, or a schema on a
// PostgreSQL server (DESIGN §1). Only the DDL differs; every query is written
// in the SQL both accept.
enum class Dialect { SQLite, PostgreSQL };

// The DDL of the current schema, one statement per entry. On PostgreSQL IDs are
// BIGINT (SQLite's integers are 64-bit) and text compares by code point
// (COLLATE "C", SQLite's BINARY), so lists sort the same on both.
QStringList createStatements(Dialect dialect = Dialect::SQLite);

// A column's name as written in a statement. Only "Desc" (an SQL keyword) is
// quoted: PostgreSQL folds unquoted names to lower case and keeps quoted ones,
// so every other name must be written bare for one statement to serve both.
QString sqlName(const QString &column);
// A name quoted as an SQL identifier, whatever it holds (a model's schema, a role).
QString quoted(const QString &identifier);
// Whether a column holds text (names, descriptions, audit stamps) rather than integers.
bool isTextColumn(const QString &column);
// The service rows and the rows of a new empty model (root term, ЭТО).
QStringList seedStatements();

// The secondary indexes of the big tables (Props, TermTypes, PropGroups), as
// name and CREATE statement. A bulk load into a small model drops them and
// builds them after the rows: sorting once beats a million random inserts.
QList<QPair<QString, QString>> bulkIndexes();

// The tables of the paper's schema that a database needs to be read as a model.
const QStringList &paperTables();

} // namespace sema::schema
