#pragma once

#include "model/types.h"
#include "store/changeset.h"
#include "util/result.h"

#include <QList>
#include <QPair>
#include <QString>

#include <optional>

namespace sema {

class Database;

// The model's change history: one entry per committed edit, undo, redo or
// revert, written in the edit's own transaction (Model::edit), so it is
// complete on both backends whoever commits. An entry keeps the rows the edit
// changed, as JSON, so any old change can be reverted later; bulk loads are
// recorded without their rows.
namespace history {

enum class Kind : int { Edit = 0, Undo = 1, Redo = 2, Revert = 3 };

struct Entry
{
    qint64 id = 0;
    Kind kind = Kind::Edit;
    qint64 target = 0;   // the entry an undo, redo or revert acts on; 0 when unknown
    QString description; // the edit's, as the undo history shows it
    QString date;        // UTC ISO 8601, as RecDate
    QString user;
    qint64 rows = 0; // rows changed; 0 with revertible false: a bulk load
    bool revertible = false;
};

// An element's rows in the history index: its table (Terms, Predicates, Props,
// Groups, Rules, Scripts, Tasks) and ID.
struct ElementKey
{
    QString table;
    Id id = 0;
};

// Whether the model keeps a history (a paper-schema file or an older Sema's
// model opened read-only does not).
bool isKept(const Database &db);

// Records one entry inside the caller's transaction; returns its ID, or 0 when
// the model keeps no history.
Result<qint64> record(Database &db,
                      Kind kind,
                      qint64 target,
                      const QString &description,
                      const ChangeSet &changes,
                      bool bulk,
                      const QString &user,
                      const QString &date);

// The latest entries first, of the whole model or of one element; at most limit.
Result<QList<Entry>>
entries(const Database &db, const std::optional<ElementKey> &element = {}, int limit = 1000);
Result<qint64> count(const Database &db, const std::optional<ElementKey> &element = {});
Result<Entry> entry(const Database &db, qint64 id);
// The latest entry's ID; 0 when there is none or no history is kept.
Result<qint64> latestId(const Database &db);
// The latest entry after mark that changed the element, or else any entry after
// mark (a bulk load names no element): who changed it since the user saw it.
Result<std::optional<Entry>>
latestSince(const Database &db, const ElementKey &element, qint64 mark);
// The rows an entry changed, as the journal of an edit (revert, redo).
Result<ChangeSet> changes(const Database &db, qint64 id);

// The inverse of a change set: what an undo of it does.
ChangeSet inverse(const ChangeSet &changes);

// The elements a change touches, each once: a prop's rows name the prop and
// its terms, a rule's statements the rule, and so on. TermTypes, derived from
// the classification, names nothing.
QList<ElementKey> elementsOf(const ChangeSet &changes);

// The element a row of a body table belongs to, as its table and the column
// naming it (RuleStatements: Rules, RuleID); none for an element's own table.
std::optional<QPair<QString, QString>> ownerOf(const QString &table);

// "2026-12-22 14:03" in local time, for lists and messages.
QString localDate(const QString &isoUtc);

} // namespace history

} // namespace sema
