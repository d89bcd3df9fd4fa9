#include "document.h"

#include "notation/printer.h"
#include "store/changeset.h"
#include "store/database.h"
#include "store/schema.h"

#include <QFileInfo>
#include <QLocale>
#include <QSet>
#include <QUndoCommand>
#include <QUndoStack>

#include <algorithm>
#include <utility>
#include <vector>

namespace sema::ui {

// One edit on the undo stack. The model applied it before the command was
// made, so the first redo (QUndoStack::push calls it) does nothing.
class EditCommand final : public QUndoCommand
{
public:
    EditCommand(Document &document, Edit edit)
        : QUndoCommand(edit.description)
        , m_document(document)
        , m_edit(std::move(edit))
    {}

    void undo() override { replay(false); }
    void redo() override
    {
        if (m_applied) {
            m_applied = false; // pushed: the edit is already in the file
            return;
        }
        replay(true);
    }

private:
    void replay(bool forward)
    {
        Model &model = m_document.model();
        const Status s = forward ? model.redo(m_edit) : model.undo(m_edit);
        if (!s) {
            // The file is as it was before this step; a command that cannot be
            // replayed leaves the stack rather than pretend it was.
            setObsolete(true);
            Q_EMIT m_document.editFailed(s.error());
            return;
        }
        m_document.notify(m_edit.changes, forward);
    }

    Document &m_document;
    Edit m_edit;
    bool m_applied = true;
};

Document::Document(std::unique_ptr<Database> db, QString readOnlyReason)
    : m_db(std::move(db))
    , m_model(std::make_unique<Model>(*m_db))
    , m_readOnlyReason(std::move(readOnlyReason))
    , m_undo(new QUndoStack(this))
    , m_dataVersion(m_db->dataVersion())
{}

Document::~Document()
{
    // The commands, the printer and the model refer to the database: release them first.
    m_undo->clear();
    m_printer.reset();
    m_names.reset();
    m_model.reset();
    m_db.reset();
}

Result<std::unique_ptr<Document>> Document::open(const QString &path)
{
    // Read-only first: a file from another tool must not be touched, and only a
    // Sema model the user may write is reopened for editing.
    Result<std::unique_ptr<Database>> db = Database::open(path, Database::Mode::ReadOnly);
    if (!db)
        return Error{db.error()};
    QString reason;
    if ((*db)->flavour() != Database::Flavour::Sema) {
        reason = tr("This database is in the paper's schema, written by another tool. Sema shows "
                    "it as it is; save it as a Sema model to edit it.");
    } else if (!(*db)->plantedObjects().isEmpty()) {
        reason = tr("This file holds triggers or views that Sema does not make (%1). They "
                    "would run on every edit, so it is open read-only.")
                     .arg((*db)->plantedObjects().join(QStringLiteral(", ")));
    } else if (const QString why = Model::readOnlyReason(**db); !why.isEmpty()) {
        reason = why + QLatin1Char('.');
    } else if (!(*db)->isServer() && (!QFileInfo(path).isWritable() ||
                                      !QFileInfo(QFileInfo(path).absolutePath()).isWritable())) {
        reason = tr("You may not write to this file (or to its folder, where SQLite keeps its "
                    "journal), so it is open read-only.");
    } else {
        const bool older = (*db)->isOlderSema();
        db.value().reset();
        db = Database::open(path, Database::Mode::ReadWrite);
        if (!db && older) {
            // Its upgrade failed (another program holds it, say): it is still
            // readable as it is.
            reason = tr("This model was made by an older Sema and could not be brought up to "
                        "date for editing (%1), so it is open read-only. Open it again to retry.")
                         .arg(db.error());
            db = Database::open(path, Database::Mode::ReadOnly);
        }
        if (!db)
            return Error{db.error()};
    }
    return std::unique_ptr<Document>(new Document(std::move(db.value()), reason));
}

Status Document::perform(const Result<Edit> &edit)
{
    if (!edit)
        return Error{edit.error()};
    if (edit->changes.isEmpty())
        return {};
    m_undo->push(new EditCommand(*this, *edit));
    notify(edit->changes, true);
    return {};
}

bool Document::checkExternalChanges()
{
    const qint64 version = m_db->dataVersion();
    if (version == m_dataVersion)
        return false;
    m_dataVersion = version;
    invalidate(Part::Everything);
    Q_EMIT externallyChanged();
    return true;
}

void Document::notify(const ChangeSet &changes, bool forward)
{
    invalidate(partsOf(changes));
    Q_EMIT changed(changes, forward);
}

Document::Parts Document::partsOf(const ChangeSet &changes) const
{
    static const QHash<QString, Parts> byTable = {
        // Sorted by name, a renamed or deleted term moves in the tree.
        {QStringLiteral("Terms"), Part::TermNames | Part::Classification},
        {QStringLiteral("TermTypes"), Part::Classification},
        // A predicate's type decides whether its props classify.
        {QStringLiteral("PredicateTypes"), Part::Predicates | Part::Classification},
        {QStringLiteral("Predicates"), Part::Predicates | Part::Classification},
        {QStringLiteral("PredicateTerms"), Part::Predicates},
        {QStringLiteral("Props"), Part::Props}, // and below: Classification
        // A prop's memberships are cached per prop, and a new prop has none yet.
        {QStringLiteral("PropGroups"), Part::Memberships},
        {QStringLiteral("Groups"), Part::Groups},
        {QStringLiteral("RuleTypes"), Part::Rules},
        {QStringLiteral("Rules"), Part::Rules},
        {QStringLiteral("RuleVariables"), Part::Rules},
        {QStringLiteral("RuleStatementTypes"), Part::Rules},
        {QStringLiteral("RuleStatements"), Part::Rules},
        {QStringLiteral("Scripts"), Part::Scripts},
        {QStringLiteral("ScriptActions"), Part::Scripts},
        {QStringLiteral("ScriptActionTerms"), Part::Scripts},
        {QStringLiteral("ScriptConditions"), Part::Scripts},
        {QStringLiteral("Tasks"), Part::Tasks},
        {QStringLiteral("TaskGroups"), Part::Tasks},
        {QStringLiteral("TaskGoals"), Part::Tasks},
    };
    Parts parts;
    for (const RowChange &row : changes.rows) {
        const auto it = row.table ? byTable.constFind(row.table->name) : byTable.constEnd();
        if (it == byTable.constEnd())
            return Part::Everything;
        parts |= *it;
        if (row.table->name == QLatin1String("Props") && !parts.testFlag(Part::Classification)) {
            // A classification edge is a prop of a classification predicate.
            if (!m_classificationPredicates) {
                const QList<Id> ids = m_model->classificationPredicates();
                m_classificationPredicates = QSet<Id>(ids.begin(), ids.end());
            }
            const int column = int(row.table->columns.indexOf(QLatin1String("PredicateID")));
            for (const QVariantList *values : {&row.before, &row.after}) {
                if (values->size() > column &&
                    m_classificationPredicates->contains(values->at(column).toLongLong()))
                    parts |= Part::Classification;
            }
        }
    }
    return parts;
}

void Document::invalidate(Parts parts)
{
    if (parts & Part::TermNames) {
        m_termNames.reset();
        m_termsByName.reset();
    }
    if (parts & Part::Classification) {
        m_classification.reset();
        m_subclasses.clear();
        m_superclasses.clear();
        m_ancestors.clear();
    }
    if (parts & Part::Predicates)
        m_classificationPredicates.reset();
    if (parts & Part::Props) {
        m_propsByTerm.clear();
        m_propsByPredicate.clear();
    }
    if (parts & (Part::Props | Part::Memberships))
        m_membershipsByProp.clear();
    if (parts & (Part::Groups | Part::Memberships))
        m_groupSizes.reset();
    // The printer lays out the whole model; cheap to make again, it reads on demand.
    m_printer.reset();
    // The names of elements and the texts of props: a group's table shows thousands of
    // them, and a validity changes none.
    if (parts & (Part::TermNames | Part::Predicates | Part::Props | Part::Rules | Part::Scripts |
                 Part::Groups))
        m_names.reset();
}

Document::Presence Document::presence(const ElementRef &element) const
{
    const auto of = [](const auto &found) {
        return !found ? Presence::Missing : found->deleted ? Presence::Deleted : Presence::Live;
    };
    switch (element.kind) {
    case ElementKind::Term:
        return of(m_model->term(element.id));
    case ElementKind::Predicate:
        return of(m_model->predicate(element.id));
    case ElementKind::Group:
        return of(m_model->group(element.id));
    case ElementKind::Rule:
        return of(m_model->rule(element.id));
    case ElementKind::Script:
        return of(m_model->script(element.id));
    case ElementKind::Task:
        return of(m_model->task(element.id));
    case ElementKind::None:
        break;
    }
    return Presence::Missing;
}

QString Document::path() const
{
    return m_db->path();
}

QString Document::sentence(const QString &message) const
{
    QString out = message;
    if (const QString where = path() + QStringLiteral(": "); out.startsWith(where))
        out.remove(0, where.size());
    if (!out.isEmpty())
        out[0] = out[0].toUpper();
    return out;
}

QString Document::fileName() const
{
    return locationName(m_db->path());
}

bool Document::isReadOnly() const
{
    return !m_readOnlyReason.isEmpty();
}

QString Document::readOnlyReason() const
{
    return m_readOnlyReason;
}

bool Document::isPaperSchema() const
{
    return m_db->flavour() != Database::Flavour::Sema;
}

QString Document::flavourText() const
{
    return m_db->flavour() == Database::Flavour::Sema
               ? tr("Sema model")
               : tr("the paper's robot schema (from another tool, or an older Sema)");
}

// ---------------------------------------------------------------- terms

const QHash<Id, QString> &Document::termNames() const
{
    if (!m_termNames) {
        QHash<Id, QString> names;
        const QList<Term> terms = m_model->terms();
        names.reserve(terms.size());
        for (const Term &t : terms)
            names.insert(t.id, t.name);
        m_termNames = std::move(names);
    }
    return *m_termNames;
}

QString Document::termName(Id id) const
{
    const QHash<Id, QString> &names = termNames();
    auto it = names.find(id);
    return it != names.end() ? *it : m_model->termName(id);
}

QCollator Document::nameCollator()
{
    // The C locale (no LANG, as in a test or a service) would compare code points
    // and ignore the numeric mode: sort as in English then, which orders Cyrillic too.
    const QLocale system;
    QCollator collator(system.language() == QLocale::C ? QLocale(QLocale::English) : system);
    collator.setNumericMode(true);
    collator.setCaseSensitivity(Qt::CaseInsensitive);
    return collator;
}

QList<Id> Document::sortedByName(QList<Id> ids, const QHash<Id, QString> &names)
{
    if (ids.size() < 2)
        return ids;
    // A key per name, then byte comparisons: thousands of children sort several
    // times faster than with a collator comparison per pair.
    const QCollator collator = nameCollator();
    std::vector<std::pair<QCollatorSortKey, Id>> keyed;
    keyed.reserve(ids.size());
    for (Id id : ids)
        keyed.emplace_back(collator.sortKey(names.value(id)), id);
    std::sort(keyed.begin(), keyed.end(), [](const auto &a, const auto &b) {
        const int c = a.first.compare(b.first);
        return c != 0 ? c < 0 : a.second < b.second;
    });
    for (qsizetype i = 0; i < ids.size(); ++i)
        ids[i] = keyed[i].second;
    return ids;
}

const Document::Classification &Document::classification() const
{
    if (!m_classification) {
        Classification c;
        for (const auto &[sub, super] : m_model->classificationEdges()) {
            c.subclasses[super].append(sub);
            c.superclasses[sub].append(super);
        }
        m_classification = std::move(c);
    }
    return *m_classification;
}

QList<Id> Document::subclasses(Id term) const
{
    auto it = m_subclasses.find(term);
    if (it == m_subclasses.end())
        it = m_subclasses.insert(
            term, sortedByName(classification().subclasses.value(term), termNames()));
    return *it;
}

QList<Id> Document::superclasses(Id term) const
{
    auto it = m_superclasses.find(term);
    if (it == m_superclasses.end())
        it = m_superclasses.insert(
            term, sortedByName(classification().superclasses.value(term), termNames()));
    return *it;
}

bool Document::hasSubclasses(Id term) const
{
    return classification().subclasses.contains(term);
}

QSet<Id> Document::termsAbove(const QList<Id> &terms) const
{
    const QHash<Id, QList<Id>> &up = classification().superclasses;
    QSet<Id> above;
    QList<Id> todo = terms;
    while (!todo.isEmpty()) {
        const Id t = todo.takeLast();
        for (Id s : up.value(t))
            if (!above.contains(s)) {
                above.insert(s);
                todo.append(s);
            }
    }
    return above;
}

QList<Id> Document::ancestors(Id term) const
{
    auto it = m_ancestors.find(term);
    if (it == m_ancestors.end())
        it = m_ancestors.insert(term, m_model->ancestors(term));
    return *it;
}

QList<Id> Document::topLevelTerms() const
{
    const QHash<Id, QString> &names = termNames();
    QList<Id> top;
    QSet<Id> under;
    if (names.contains(RootTermId)) {
        top << RootTermId;
        const QList<Id> below = m_model->descendants(RootTermId);
        under = QSet<Id>(below.cbegin(), below.cend());
    }
    // Terms outside the root's classification: a paper-schema file may have
    // several roots, or terms nobody classified yet. Only those are asked for
    // their superclasses, so a well-formed model costs two queries here.
    QList<Id> others;
    for (auto it = names.cbegin(); it != names.cend(); ++it)
        if (it.key() != RootTermId && !under.contains(it.key()) && superclasses(it.key()).isEmpty())
            others << it.key();
    return top + sortedByName(others, names);
}

QList<Id> Document::termsByName() const
{
    if (!m_termsByName)
        m_termsByName = sortedByName(termNames().keys());
    return *m_termsByName;
}

QList<Id> Document::termsMatching(const QString &text) const
{
    QList<Id> out;
    const QHash<Id, QString> &names = termNames();
    for (auto it = names.cbegin(); it != names.cend(); ++it)
        if (it->contains(text, Qt::CaseInsensitive))
            out << it.key();
    return out;
}

// ---------------------------------------------------------------- props

QList<Id> Document::propsOfTerm(Id term) const
{
    // One indexed query per term asked about: a model of a million props costs
    // nothing until a view shows a term.
    auto it = m_propsByTerm.find(term);
    if (it == m_propsByTerm.end())
        it = m_propsByTerm.insert(term, m_model->propsWithTerm(term));
    return *it;
}

QList<Id> Document::propsOfPredicate(Id predicate) const
{
    auto it = m_propsByPredicate.find(predicate);
    if (it == m_propsByPredicate.end())
        it = m_propsByPredicate.insert(predicate, m_model->propsOfPredicate(predicate));
    return *it;
}

QList<Membership> Document::membershipsOfProp(Id prop) const
{
    auto it = m_membershipsByProp.find(prop);
    if (it == m_membershipsByProp.end())
        it = m_membershipsByProp.insert(prop, m_model->membershipsOfProp(prop));
    return *it;
}

const QHash<Id, int> &Document::groupSizes() const
{
    if (!m_groupSizes)
        m_groupSizes = m_model->membershipCounts();
    return *m_groupSizes;
}

// ---------------------------------------------------------------- notation

void Document::setNotationLanguage(notation::Language language)
{
    if (language == m_language)
        return;
    m_language = language;
    m_printer.reset();
}

const notation::Printer &Document::printer() const
{
    if (!m_printer)
        m_printer = std::make_unique<notation::Printer>(*m_model, m_language);
    return *m_printer;
}

const notation::NameTable &Document::names() const
{
    if (!m_names)
        m_names = std::make_unique<notation::NameTable>(*m_model);
    return *m_names;
}

QString Document::factText(Id propId) const
{
    return names().fact(propId);
}

} // namespace sema::ui
