#pragma once

#include "model/history.h"
#include "model/types.h"
#include "store/changeset.h"
#include "util/result.h"

#include <QCoreApplication>
#include <QHash>
#include <QSet>

#include <functional>
#include <optional>
#include <utility>

namespace sema {

class Database;
class Writer;

// One applied edit: what it did, described for the undo history, and the
// rows it changed, so it can be reverted and re-applied exactly.
struct Edit
{
    QString description;
    ChangeSet changes;
    Id id = 0;            // the element the edit created or changed
    qint64 historyId = 0; // its entry in the change history (history.h); 0: none kept
};

struct Stats
{
    qint64 terms = 0, typeTerms = 0, termTypes = 0, predicates = 0, props = 0, propRows = 0,
           groups = 0, memberships = 0, rules[RuleTypeCount] = {0, 0, 0}, scripts = 0, tasks = 0,
           deleted = 0;
};

// The semantic model stored in one database. Reads return value types; every
// user edit is one method that runs in one transaction, stamps RecDate and
// RecUser, keeps TermTypes the exact transitive closure of classification,
// and returns an Edit that undo() and redo() apply exactly.
class Model final
{
    Q_DECLARE_TR_FUNCTIONS(Model)

public:
    explicit Model(Database &db, QString user = {});

    // Why the user may only read a server model (the role's privileges, which
    // no reopening changes), or nothing when it may be written: the one reason
    // the editor's banner shows and sema-cli's writing commands refuse with.
    static QString readOnlyReason(const Database &db);

    Database &database() const { return m_db; }
    const QString &user() const { return m_user; }
    void setUser(const QString &user) { m_user = user; }

    // --- reads (live rows only) ---
    QList<Term> terms() const;
    std::optional<Term> term(Id id) const;
    std::optional<Id> termId(const QString &name) const;
    QString termName(Id id) const;
    QHash<QString, Id> termIdsByName() const;

    QList<Predicate> predicates() const;
    std::optional<Predicate> predicate(Id id) const;
    std::optional<Id> predicateId(const QString &name) const;
    QString predicateTypeName(int typeId) const;
    QHash<int, QString> predicateTypes() const;

    QList<Prop> props() const;
    std::optional<Prop> prop(Id id) const;
    std::optional<Id> findProp(Id predicateId, const QList<Id> &terms) const;

    QList<Group> groups() const;
    std::optional<Group> group(Id id) const;
    // By name, or by numeric ID (paper-schema files have no group names).
    std::optional<Id> groupId(const QString &nameOrId) const;
    QString groupLabel(Id id) const; // its name, or its ID when it has none
    QList<Membership> memberships() const;
    QList<Membership> memberships(Id groupId) const;
    std::optional<int> validity(Id groupId, Id propId) const;
    // Through the indexes, for the editor's view of one element at a time.
    QList<Id> propsWithTerm(Id term) const; // live props naming the term in any slot
    QList<Id> propsOfPredicate(Id predicateId) const;
    QList<Membership> membershipsOfProp(Id propId) const;
    QHash<Id, int> membershipCounts() const; // group -> live memberships

    QList<Rule> rules() const;
    std::optional<Rule> rule(Id id) const;
    std::optional<Id> ruleId(const QString &name) const;

    QList<Script> scripts() const;
    std::optional<Script> script(Id id) const;
    std::optional<Id> scriptId(const QString &name) const;

    QList<Task> tasks() const;
    std::optional<Task> task(Id id) const;
    std::optional<Id> taskId(const QString &name) const;

    // Classification: edges are live props of Classification predicates.
    QList<Id> classificationPredicates() const;
    QList<Id> superclasses(Id term) const;
    QList<Id> subclasses(Id term) const;
    // Every edge at once, (subclass, superclass), distinct: for a view that keeps
    // the whole DAG in memory (one indexed pass, ~60 ms at 100k terms).
    QList<std::pair<Id, Id>> classificationEdges() const;
    QList<Id> ancestors(Id term) const;   // from TermTypes
    QList<Id> descendants(Id term) const; // from TermTypes
    // t fits T: t = T or (T, t) in TermTypes.
    bool fits(Id term, Id type) const;

    // Everything, Props and TermTypes counted too (~0.2–0.5 s at 1M Props rows).
    Stats stats() const;
    // Only the elements' counts (terms, predicates, groups, rules, scripts, tasks):
    // what a list's title shows, a few milliseconds at any size.
    Stats elementCounts() const;

    // --- edits ---
    Result<Edit> createTerm(const QString &name, const QString &desc = {});
    Result<Edit> renameTerm(Id id, const QString &name);
    Result<Edit> describeTerm(Id id, const QString &desc);
    // Soft-deletes the term and the props about it; refused while a predicate,
    // rule, script or task uses it.
    Result<Edit> deleteTerm(Id id);
    Result<Edit> restoreTerm(Id id);
    // child is a subclass of parent: the ЭТО prop, in a group when given.
    Result<Edit> addSuperclass(Id child, Id parent, std::optional<Id> group = {});
    Result<Edit> removeSuperclass(Id child, Id parent);

    Result<Edit> createPredicate(const Predicate &p);
    Result<Edit> updatePredicate(const Predicate &p); // name, desc, type, slots
    Result<Edit> deletePredicate(Id id);
    Result<Edit> restorePredicate(Id id);

    Result<Edit> createProp(Id predicateId, const QList<Id> &terms);
    Result<Edit> setPropTerms(Id propId, const QList<Id> &terms);
    Result<Edit> deleteProp(Id propId);
    Result<Edit> restoreProp(Id propId);

    Result<Edit> createGroup(const QString &name, const QString &desc = {});
    Result<Edit> updateGroup(Id id, const QString &name, const QString &desc);
    Result<Edit> deleteGroup(Id id);
    Result<Edit> restoreGroup(Id id);
    Result<Edit> setValidity(Id groupId, Id propId, int validity);
    Result<Edit> removeFromGroup(Id groupId, Id propId);

    Result<Edit> createRule(const Rule &rule);
    Result<Edit> updateRule(const Rule &rule);
    Result<Edit> deleteRule(Id id);
    Result<Edit> restoreRule(Id id);

    Result<Edit> createScript(const Script &script);
    Result<Edit> updateScript(const Script &script);
    Result<Edit> deleteScript(Id id);
    Result<Edit> restoreScript(Id id);

    Result<Edit> createTask(const Task &task);
    Result<Edit> updateTask(const Task &task);
    Result<Edit> deleteTask(Id id);
    Result<Edit> restoreTask(Id id);

    // Both are recorded in the change history, naming the edit's entry.
    Status undo(const Edit &edit);
    Status redo(const Edit &edit);
    // Reverts an old change from the history as a new edit, made now by this
    // model's user and undoable like any other. Refused, naming who and when,
    // if a later edit changed any of its rows since: revert that one first.
    Result<Edit> revertChange(qint64 historyId);

    // What an edit in a form or the text pane is based on: the element's own
    // row (Terms, Rules, …) as it was when the user began typing, or, for the
    // text pane, the element's whole definition as printed then.
    struct Basis
    {
        QString table;
        Id id = 0;
        QVariantList row;       // empty: no such row
        qint64 historyMark = 0; // the history's latest entry then
        // Set by the text pane: the definition then, and how to print it now.
        QString text;
        std::function<QString()> textNow;
    };
    Basis basisOf(const QString &table, Id id) const;
    // The next edit is refused when that row (or text) has changed since:
    // another client (a second editor on the same server model or file) edited
    // the element while the user was typing, and making the edit would silently
    // throw that change away. The refusal names who and when. Only the next edit
    // is held to it; clearBasis() drops an expectation no edit used.
    void expectBasis(Basis basis)
    {
        m_expected = std::move(basis);
        m_refusedAsStale = false;
    }
    void clearBasis() { m_expected.reset(); }
    // Whether the last edit was refused because its basis no longer held (and
    // not for its own sake, or because the model was busy).
    bool refusedAsStale() const { return m_refusedAsStale; }

    // Runs body as one edit: one transaction, journalled. Bulk edits (a load,
    // a macro of the GUI) use it to make many changes one undoable step. Edits
    // made inside body (any of the edits above) join it: their changes go into
    // this edit's journal and commit or roll back with it.
    Result<Edit> edit(const QString &description,
                      const std::function<Result<Id>(Writer &)> &body,
                      bool journal = true);

    // --- building blocks for edits, to call inside edit() ---
    Result<Id> insertTerm(Writer &w, const QString &name, const QString &desc);
    Result<Id> insertProp(Writer &w, Id predicateId, const QList<Id> &terms);
    Status insertMembership(Writer &w, Id groupId, Id propId, int validity);
    // Adds the edge child→parent to TermTypes (after its prop is written).
    Status closureAddEdge(Writer &w, Id child, Id parent);
    // Recomputes TermTypes below child after an edge child→parent went away.
    Status closureRemoveEdge(Writer &w, Id child);
    // Recomputes TermTypes for every term below the given ones, in memory (bulk loads).
    // On a cycle, fills cycle with its terms (each one это the next).
    Status closureRebuild(Writer &w, const QSet<Id> &changedChildren, QList<Id> *cycle = nullptr);
    Result<Id> nextId(const QString &table, const QString &column = QStringLiteral("ID")) const;

    // Validation shared by the edits and the loader.
    Status checkName(const QString &what, const QString &name) const;
    Status checkPropTerms(Id predicateId, const QList<Id> &terms) const;
    Status checkRule(const Rule &rule) const;
    Status checkScript(const Script &script) const;
    Status checkTask(const Task &task) const;
    QString propText(Id predicateId, const QList<Id> &terms) const;

private:
    Status requireWritable() const;
    // edit(), recorded in the history as the kind given, acting on target.
    Result<Edit> recordedEdit(const QString &description,
                              const std::function<Result<Id>(Writer &)> &body,
                              bool journal,
                              history::Kind kind,
                              qint64 target);
    // Undo and redo: rows rewritten exactly as recorded, then the history entry.
    Status rewrite(const Edit &edit, bool forward);
    // Inside the edit's transaction: refused when the basis no longer holds.
    Status requireBasis(const Basis &basis, const QString &description) const;
    Result<Edit> setDeleted(const QString &table, Id id, bool deleted, const QString &what);
    bool isClassificationPredicate(Id predicateId) const;

    Database &m_db;
    QString m_user;
    Writer *m_openWriter = nullptr; // while edit() runs its body
    std::optional<Basis> m_expected;
    bool m_refusedAsStale = false;
};

} // namespace sema
