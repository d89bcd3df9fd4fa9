// sema-bench's stages: each runs in a child process of its own (see bench_core.cpp)
// and prints one JSON object with its timings.
#include "bench_stages.h"

#include "bench_util.h"
#include "export/robotexport.h"
#include "model/model.h"
#include "notation/loader.h"
#include "notation/parser.h"
#include "notation/printer.h"
#include "rng.h"
#include "store/database.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QSqlQuery>
#include <QStringDecoder>

#include <algorithm>

namespace sema::bench {

namespace {

// `sema-cli init` then `sema-cli load`, split into reading, parsing and loading.
// What-if experiments only (--sql): statements on the stage's connection that the core
// itself does not run, to measure a proposed fix without changing the core.
void whatIf(Database &db, const QStringList &statements)
{
    for (const QString &sql : statements)
        need(db.exec(sql), "--sql");
}

} // namespace

void stageLoad(const QString &dbPath,
               const QString &file,
               const QStringList &sql,
               const QStringList &sqlAfter)
{
    QElapsedTimer t;
    t.start();
    auto db = need(Database::create(dbPath, User), "init");
    const double initMs = ms(t);
    whatIf(*db, sql);
    Model model(*db, User);

    t.restart();
    QFile f(file);
    if (!f.open(QIODevice::ReadOnly))
        die(file + QStringLiteral(": ") + f.errorString());
    const QByteArray bytes = f.readAll();
    QStringDecoder decoder(QStringDecoder::Utf8);
    const QString text = decoder(bytes);
    const double readMs = ms(t);

    t.restart();
    auto doc = need(notation::parse(text, file), "parse");
    const double parseMs = ms(t);

    t.restart();
    auto loaded = need(notation::load(model, doc, false), "load");
    whatIf(*db, sqlAfter); // timed with the load: e.g. indexes dropped by --sql, rebuilt here
    const double loadMs = ms(t);

    t.restart();
    const Stats s = model.stats();
    const double statsMs = ms(t);
    printJson({{QStringLiteral("init"), initMs},
               {QStringLiteral("read"), readMs},
               {QStringLiteral("parse"), parseMs},
               {QStringLiteral("load"), loadMs},
               {QStringLiteral("total"), readMs + parseMs + loadMs},
               {QStringLiteral("stats_ms"), statsMs},
               {QStringLiteral("bytes"), qint64(bytes.size())},
               {QStringLiteral("added_props"), loaded.props},
               {QStringLiteral("stats"), statsJson(s)}});
}

// Opening a model as the editor does, and the reads its first screen needs: the
// term list, the predicates, the groups and the top of the classification tree.
void stageOpen(const QString &dbPath)
{
    QElapsedTimer t;
    t.start();
    auto db = need(Database::open(dbPath, Database::Mode::ReadWrite), "open");
    const double openMs = ms(t);
    Model model(*db, User);
    t.restart();
    const QList<Term> terms = model.terms();
    const double termsMs = ms(t);
    t.restart();
    const QList<Predicate> predicates = model.predicates();
    const QList<Group> groups = model.groups();
    const double predGroupMs = ms(t);
    t.restart();
    const QList<Id> top = model.subclasses(RootTermId);
    const double treeMs = ms(t);
    const double firstView = openMs + termsMs + predGroupMs + treeMs;
    // Not needed for the first screen, but what a full view or the status bar would read.
    t.restart();
    const Stats s = model.stats();
    const double statsMs = ms(t);
    t.restart();
    const qsizetype props = model.props().size();
    const double propsMs = ms(t);
    t.restart();
    const qsizetype members = model.memberships().size();
    const double membersMs = ms(t);
    printJson(
        {{QStringLiteral("open"), openMs},
         {QStringLiteral("terms"), termsMs},
         {QStringLiteral("predicates_groups"), predGroupMs},
         {QStringLiteral("tree_top"), treeMs},
         {QStringLiteral("total"), firstView},
         {QStringLiteral("counts"), QJsonArray{qint64(terms.size()), qint64(predicates.size()),
                                               qint64(groups.size()), qint64(top.size())}},
         {QStringLiteral("stats_ms"), statsMs},
         {QStringLiteral("props_ms"), propsMs},
         {QStringLiteral("props"), qint64(props)},
         {QStringLiteral("memberships_ms"), membersMs},
         {QStringLiteral("memberships"), qint64(members)},
         {QStringLiteral("termTypes"), s.termTypes}});
}

// `sema-cli dump`: print the whole model and write it out as UTF-8.
void stageDump(const QString &dbPath, const QString &target)
{
    QElapsedTimer t;
    t.start();
    auto db = need(Database::open(dbPath, Database::Mode::ReadOnly), "open");
    const double openMs = ms(t);
    Model model(*db, User);
    t.restart();
    const QString text = notation::Printer(model).model();
    const double printMs = ms(t);
    t.restart();
    QFile f(target);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate))
        die(target + QStringLiteral(": ") + f.errorString());
    const QByteArray bytes = text.toUtf8();
    f.write(bytes);
    f.close();
    const double writeMs = ms(t);
    printJson({{QStringLiteral("open"), openMs},
               {QStringLiteral("print"), printMs},
               {QStringLiteral("write"), writeMs},
               {QStringLiteral("total"), openMs + printMs + writeMs},
               {QStringLiteral("bytes"), qint64(bytes.size())}});
}

// `sema-cli export --robot`.
void stageExport(const QString &dbPath, const QString &target)
{
    QFile::remove(target);
    QElapsedTimer t;
    t.start();
    auto db = need(Database::open(dbPath, Database::Mode::ReadOnly), "open");
    const double openMs = ms(t);
    Model model(*db, User);
    t.restart();
    const RobotExportReport r = need(exportRobotDatabase(model, target, User), "export");
    const double exportMs = ms(t);
    printJson({{QStringLiteral("open"), openMs},
               {QStringLiteral("export"), exportMs},
               {QStringLiteral("total"), openMs + exportMs},
               {QStringLiteral("propRows"), r.propRows},
               {QStringLiteral("termTypes"), r.termTypes},
               {QStringLiteral("bytes"), QFileInfo(target).size()}});
}

namespace {

QSet<Id> asSet(const QList<Id> &l)
{
    return QSet<Id>(l.cbegin(), l.cend());
}

// Superclass edits as the editor makes them: each one Model call, one transaction,
// journalled for undo, with the TermTypes closure updated. Each edit is checked
// against the closure afterwards (not timed), so the timings are of correct edits.
} // namespace

void stageEdit(const QString &dbPath, int edits, quint64 seed, const QStringList &sql)
{
    auto db = need(Database::open(dbPath, Database::Mode::ReadWrite), "open");
    whatIf(*db, sql);
    Model model(*db, User);
    Rng rng(seed * 0x9E3779B97F4A7C15ULL + 7);

    // Setup (not timed): type-terms are the TermTypeIDs; leaves are the other terms.
    QList<Id> typeTerms, leaves;
    {
        QSet<Id> types;
        QSqlQuery q(db->sql());
        q.setForwardOnly(true);
        if (!q.exec(QStringLiteral("SELECT DISTINCT TermTypeID FROM TermTypes WHERE Deleted = 0 "
                                   "ORDER BY TermTypeID")))
            die(QStringLiteral("cannot read TermTypes"));
        while (q.next())
            types.insert(q.value(0).toLongLong());
        for (const Term &t : model.terms()) {
            if (types.contains(t.id))
                typeTerms << t.id;
            else
                leaves << t.id;
        }
    }
    if (leaves.isEmpty() || typeTerms.size() < 3)
        die(QStringLiteral("the model has too few terms for the edit benchmark"));
    typeTerms.removeAll(RootTermId);

    auto pickParent = [&](Id child) -> Id {
        for (;;) {
            const Id p = typeTerms[rng.below(typeTerms.size())];
            if (p != child && !model.fits(child, p) && !model.fits(p, child))
                return p;
        }
    };
    auto checkAdded = [&](Id child, Id parent, const char *what) {
        const QSet<Id> anc = asSet(model.ancestors(child));
        QSet<Id> expected = asSet(model.ancestors(parent));
        expected.insert(parent);
        if (!anc.contains(expected))
            die(QStringLiteral("%1: TermTypes of %2 lacks the ancestors of %3")
                    .arg(QString::fromUtf8(what))
                    .arg(child)
                    .arg(parent));
    };
    auto checkSame = [&](Id child, const QSet<Id> &before, const char *what) {
        if (asSet(model.ancestors(child)) != before)
            die(QStringLiteral("%1: TermTypes of %2 differs from before the edit")
                    .arg(QString::fromUtf8(what))
                    .arg(child));
    };

    QList<double> add, remove, undoAdd, undo, typeAdd, typeRemove, floor;
    qint64 typeBelow = 0;
    QElapsedTimer t;
    // The floor of any edit: one unchanged row rewritten in one journalled transaction
    // (BEGIN IMMEDIATE, UPDATE, COMMIT with the WAL sync), no closure work.
    for (int i = 0; i < edits; ++i) {
        const Id c = leaves[rng.below(leaves.size())];
        const std::optional<Term> term = model.term(c);
        t.start();
        need(model.describeTerm(c, term->desc), "describeTerm");
        floor << ms(t);
    }
    // Leaf terms: add a superclass, then remove it.
    for (int i = 0; i < edits; ++i) {
        const Id c = leaves[rng.below(leaves.size())];
        const Id p = pickParent(c);
        const QSet<Id> before = asSet(model.ancestors(c));
        t.start();
        need(model.addSuperclass(c, p), "addSuperclass");
        add << ms(t);
        checkAdded(c, p, "addSuperclass");
        t.start();
        need(model.removeSuperclass(c, p), "removeSuperclass");
        remove << ms(t);
        checkSame(c, before, "removeSuperclass");
    }
    // Leaf terms: add a superclass, then undo the edit from its journal.
    for (int i = 0; i < edits; ++i) {
        const Id c = leaves[rng.below(leaves.size())];
        const Id p = pickParent(c);
        const QSet<Id> before = asSet(model.ancestors(c));
        t.start();
        Edit e = need(model.addSuperclass(c, p), "addSuperclass");
        undoAdd << ms(t);
        t.start();
        need(model.undo(e), "undo");
        undo << ms(t);
        checkSame(c, before, "undo");
    }
    // Type-terms (with everything below them): a second superclass, then removed.
    const int typeEdits = qMax(1, edits / 4);
    for (int i = 0; i < typeEdits; ++i) {
        const Id c = typeTerms[rng.below(typeTerms.size())];
        const Id p = pickParent(c);
        const QSet<Id> before = asSet(model.ancestors(c));
        typeBelow += model.descendants(c).size();
        t.start();
        need(model.addSuperclass(c, p), "addSuperclass (type-term)");
        typeAdd << ms(t);
        checkAdded(c, p, "addSuperclass (type-term)");
        t.start();
        need(model.removeSuperclass(c, p), "removeSuperclass (type-term)");
        typeRemove << ms(t);
        checkSame(c, before, "removeSuperclass (type-term)");
    }
    printJson({{QStringLiteral("floor"), toJson(summarize(floor))},
               {QStringLiteral("add"), toJson(summarize(add))},
               {QStringLiteral("remove"), toJson(summarize(remove))},
               {QStringLiteral("add_for_undo"), toJson(summarize(undoAdd))},
               {QStringLiteral("undo"), toJson(summarize(undo))},
               {QStringLiteral("type_add"), toJson(summarize(typeAdd))},
               {QStringLiteral("type_remove"), toJson(summarize(typeRemove))},
               {QStringLiteral("type_below_mean"), double(typeBelow) / typeEdits},
               {QStringLiteral("leaves"), qint64(leaves.size())},
               {QStringLiteral("typeTerms"), qint64(typeTerms.size())}});
}
} // namespace sema::bench
