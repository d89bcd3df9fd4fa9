#pragma once

#include "elementref.h"
#include "model/model.h"
#include "model/types.h"
#include "notation/keywords.h"
#include "util/result.h"

#include <QCollator>
#include <QHash>
#include <QList>
#include <QObject>
#include <QSet>
#include <QString>

#include <memory>
#include <optional>

class QUndoStack;

namespace sema {
class Database;
struct ChangeSet;
namespace notation {
class NameTable;
class Printer;
} // namespace notation
} // namespace sema

namespace sema::ui {

// One model file open in the editor: the database, the model over it, the
// undo stack of the edits made since it was opened, and the read caches the
// views share.
//
// Every edit goes through perform(): the model has already committed it to
// the file (no edit is ever lost), the document pushes it on the undo stack,
// drops its caches and tells the views with changed(). Undo and redo go the
// same way.
//
// Everything is read through the core Model API; the caches only exist so
// that a view asking the same question many times (a tree asking for the
// children of each visible row) does not run the same query each time, and so
// that whole-model reads (names, props) happen once and only when needed.
class Document final : public QObject
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(Document)

public:
    ~Document() override;

    // Opens an existing model, for editing when it is a Sema model the user may
    // write; otherwise read-only (readOnlyReason says why). The error is the core's.
    static Result<std::unique_ptr<Document>> open(const QString &path);

    QString path() const;
    // A core message as a sentence in this model's window. The core's messages
    // start with the model's path and go on in lower case, to read well on the
    // command line; here the path says nothing (and a server connection would
    // make the sentence start with "Postgresql://").
    QString sentence(const QString &message) const;
    QString fileName() const;
    Database &database() const { return *m_db; }
    Model &model() const { return *m_model; }
    bool isReadOnly() const;
    // Why the model cannot be edited: empty when it can.
    QString readOnlyReason() const;
    // A database in the paper's schema from another tool: "Save as Sema model" makes it editable.
    bool isPaperSchema() const;
    // "Sema" or "the paper's schema", for the summary.
    QString flavourText() const;

    // --- edits ---
    // What an edit changed, as the caches and views see it: each part is read
    // again only after an edit that touched it.
    enum class Part {
        TermNames = 0x1,
        Classification = 0x2,
        Predicates = 0x4,
        Props = 0x8,
        Memberships = 0x10,
        Groups = 0x20,
        Rules = 0x40,
        Scripts = 0x80,
        Tasks = 0x100,
        Everything = 0x1ff,
    };
    Q_DECLARE_FLAGS(Parts, Part)
    // From the tables the edit's rows are in (a row of an unknown table: everything).
    Parts partsOf(const ChangeSet &changes) const;

    QUndoStack *undoStack() const { return m_undo; }
    // Whether another program (sema-cli, a second editor) has committed to the
    // file since the last look, by SQLite's data_version: if so every cache is
    // dropped and externallyChanged() sent. The undo stack stays: an undo whose
    // rows were changed since is refused by the core (Writer::revert).
    bool checkExternalChanges();
    // Records an edit the model has made and committed: on the undo stack, the
    // caches dropped, changed() sent. A failed edit changes nothing and returns
    // its error; an edit that changed nothing is not recorded.
    Status perform(const Result<Edit> &edit);

    // Whether the element is in the file: an undone creation leaves it Missing; a
    // deleted one is kept (Deleted = 1) for the history.
    enum class Presence { Missing, Deleted, Live };
    Presence presence(const ElementRef &element) const;

    // --- terms and classification (cached) ---
    // Every live term's name, read in one query on first use.
    const QHash<Id, QString> &termNames() const;
    QString termName(Id id) const;
    // Direct subclasses, sorted by name, from the classification read whole on
    // first use (one query) and kept until the next edit. By value: the caches are
    // hashes that grow as they are read, and a reference into one would not
    // survive the next question (QList copies share their data).
    QList<Id> subclasses(Id term) const;
    QList<Id> superclasses(Id term) const;
    bool hasSubclasses(Id term) const;
    // The terms above these in the classification (not these themselves, unless
    // on a cycle), following the same edges as the tree.
    QSet<Id> termsAbove(const QList<Id> &terms) const;
    // The terms shown at the top of the classification: the root Терм and
    // any term with no superclass (a file from elsewhere may have several).
    QList<Id> topLevelTerms() const;
    // Live terms whose name contains text, case-insensitively (Cyrillic too), in no
    // particular order.
    QList<Id> termsMatching(const QString &text) const;
    QList<Id> ancestors(Id term) const;
    // Every live term, sorted by name (once, until the next edit).
    QList<Id> termsByName() const;
    QList<Id> sortedByName(QList<Id> ids) const
    {
        return sortedByName(std::move(ids), termNames());
    }

    // --- props (read per element, remembered until the next edit) ---
    QList<Id> propsOfTerm(Id term) const;
    QList<Id> propsOfPredicate(Id predicate) const;
    QList<Membership> membershipsOfProp(Id prop) const;
    // Membership counts per group.
    const QHash<Id, int> &groupSizes() const;

    // --- text in the paper's notation ---
    notation::Language notationLanguage() const { return m_language; }
    void setNotationLanguage(notation::Language language);
    const notation::Printer &printer() const;
    const notation::NameTable &names() const;
    QString factText(Id propId) const;

    // How names are sorted everywhere: by the user's language, ignoring case, with
    // numbers in numeric order (Комната-2 before Комната-10).
    static QCollator nameCollator();

Q_SIGNALS:
    // After an edit (forward), its undo (backward) or its redo (forward).
    void changed(const sema::ChangeSet &changes, bool forward);
    // An undo or redo the database refused (another program holds the file, …).
    void editFailed(const QString &message);
    // Another program changed the file (checkExternalChanges): anything may differ.
    void externallyChanged();

private:
    friend class EditCommand;
    Document(std::unique_ptr<Database> db, QString readOnlyReason);
    // Drops the caches of these parts: the next read sees the file as it is now.
    void invalidate(Parts parts);
    void notify(const ChangeSet &changes, bool forward);
    static QList<Id> sortedByName(QList<Id> ids, const QHash<Id, QString> &names);
    struct Classification
    {
        QHash<Id, QList<Id>> subclasses, superclasses; // unsorted
    };
    const Classification &classification() const;

    std::unique_ptr<Database> m_db;
    std::unique_ptr<Model> m_model;
    notation::Language m_language = notation::Language::Russian;
    QString m_readOnlyReason;
    QUndoStack *m_undo;
    qint64 m_dataVersion = 0;

    mutable std::optional<QHash<Id, QString>> m_termNames;
    mutable std::optional<QList<Id>> m_termsByName;
    mutable std::optional<Classification> m_classification;
    mutable QHash<Id, QList<Id>> m_subclasses, m_superclasses, m_ancestors; // sorted
    mutable QHash<Id, QList<Id>> m_propsByTerm, m_propsByPredicate;
    mutable QHash<Id, QList<Membership>> m_membershipsByProp;
    mutable std::optional<QHash<Id, int>> m_groupSizes;
    mutable std::optional<QSet<Id>> m_classificationPredicates;
    mutable std::unique_ptr<notation::Printer> m_printer;
    mutable std::unique_ptr<notation::NameTable> m_names;
};

Q_DECLARE_OPERATORS_FOR_FLAGS(Document::Parts)

} // namespace sema::ui
