// The change history (issue 9): every edit, undo, redo and revert recorded with
// who and when, in the edit's own transaction; the history of one element; an
// old change reverted as a new edit, or refused when a later edit changed its
// rows; an older Sema's model migrated. Runs on files and (tst_history@postgresql)
// on the test server.
#include "model/history.h"
#include "model/model.h"
#include "store/database.h"
#include "testutil.h"

#include <QFileInfo>
#include <QSqlQuery>
#include <QTest>

using namespace sema;

class TestHistory : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void everyEditUndoAndRedoIsRecorded();
    void elementHistoryNamesItsEdits();
    void oldChangeIsRevertedAsNewEdit();
    void revertOfRowsChangedSinceIsRefused();
    void revertRestoresDeletedTerm();
    void bulkLoadIsRecordedWithoutRows();
    void laterRevertedFirstAcrossSeconds();
    void revertedCreationStillUsedIsRefused();
    void revertKeepsTheClassificationExact();
    void revertMakingACycleIsRefused();
    void revertBringsBackOnlyWhatStandsNow();
    void revertedCreationKeepsItsBody();
    void undoneCreationsIdIsNotReused();
    void oneEditOfManyElementsIndexesEach();
    void revertOfADeleteChecksWhatItBringsBack();
    void aTextBasisNamesTheChangeSince();
    void cliShowsTheHistoryOfADeletedTerm();
    void olderSemaModelIsMigrated();
};

namespace {

QList<history::Entry> entries(const Database &db, std::optional<history::ElementKey> key = {})
{
    Result<QList<history::Entry>> r = history::entries(db, key);
    if (!r)
        qFatal("history: %s", qPrintable(r.error()));
    return r.value();
}

QStringList descriptions(const QList<history::Entry> &list)
{
    QStringList out;
    for (const history::Entry &e : list)
        out << e.description;
    return out;
}

} // namespace

void TestHistory::everyEditUndoAndRedoIsRecorded()
{
    test::Fixture f;
    QVERIFY(history::isKept(*f.db));
    Result<Edit> create = f.model->createTerm(QStringLiteral("Стул"));
    QVERIFY2(create, qPrintable(create.error()));
    f.model->setUser(QStringLiteral("Мария"));
    Result<Edit> rename = f.model->renameTerm(create->id, QStringLiteral("Стул-офисный"));
    QVERIFY2(rename, qPrintable(rename.error()));
    QVERIFY(rename->historyId > create->historyId);
    QVERIFY(f.model->undo(*rename));
    QVERIFY(f.model->redo(*rename));

    const QList<history::Entry> list = entries(*f.db);
    QCOMPARE(list.size(), 4);
    QCOMPARE(list[3].id, create->historyId);
    QCOMPARE(list[3].kind, history::Kind::Edit);
    QCOMPARE(list[3].user, QStringLiteral("tester"));
    QCOMPARE(list[3].description, create->description);
    QCOMPARE(list[2].description, rename->description);
    QCOMPARE(list[2].user, QStringLiteral("Мария"));
    QCOMPARE(list[1].kind, history::Kind::Undo);
    QCOMPARE(list[1].target, rename->historyId);
    QCOMPARE(list[0].kind, history::Kind::Redo);
    QCOMPARE(list[0].target, rename->historyId);
    for (const history::Entry &e : list) {
        QVERIFY(e.revertible);
        QVERIFY2(QDateTime::fromString(e.date, Qt::ISODate).isValid(), qPrintable(e.date));
    }
    // The undo's rows are the edit's, inverted: reverting the undo is a redo.
    Result<ChangeSet> undone = history::changes(*f.db, list[1].id);
    QVERIFY(undone);
    QCOMPARE(undone->rows.size(), rename->changes.rows.size());
    const auto text = [](const QVariantList &row) {
        QStringList out;
        for (const QVariant &v : row)
            out << v.toString();
        return out;
    };
    QCOMPARE(text(undone->rows[0].before), text(rename->changes.rows.last().after));
    QCOMPARE(text(undone->rows[0].after), text(rename->changes.rows.last().before));
    QVERIFY(text(undone->rows[0].after).contains(QStringLiteral("Стул")));
    QCOMPARE(history::count(*f.db).value(), qint64(4));
}

void TestHistory::elementHistoryNamesItsEdits()
{
    test::Fixture f;
    Result<Edit> furniture = f.model->createTerm(QStringLiteral("Мебель"));
    Result<Edit> chair = f.model->createTerm(QStringLiteral("Стул"));
    Result<Edit> table = f.model->createTerm(QStringLiteral("Стол"));
    QVERIFY(furniture && chair && table);
    Result<Edit> isA = f.model->addSuperclass(chair->id, furniture->id);
    QVERIFY2(isA, qPrintable(isA.error()));
    QVERIFY(f.model->describeTerm(table->id, QStringLiteral("обеденный")));

    const QStringList ofChair =
        descriptions(entries(*f.db, {{QStringLiteral("Terms"), chair->id}}));
    QCOMPARE(ofChair, (QStringList{isA->description, chair->description}));
    const QStringList ofFurniture =
        descriptions(entries(*f.db, {{QStringLiteral("Terms"), furniture->id}}));
    QCOMPARE(ofFurniture, (QStringList{isA->description, furniture->description}));
    QCOMPARE(entries(*f.db, {{QStringLiteral("Terms"), table->id}}).size(), 2);
    QCOMPARE(history::count(*f.db, history::ElementKey{QStringLiteral("Terms"), table->id}).value(),
             qint64(2));
    QVERIFY(entries(*f.db, {{QStringLiteral("Rules"), 1}}).isEmpty());
}

void TestHistory::oldChangeIsRevertedAsNewEdit()
{
    test::Fixture f;
    Result<Edit> create = f.model->createTerm(QStringLiteral("Стул"));
    QVERIFY(create);
    Result<Edit> rename = f.model->renameTerm(create->id, QStringLiteral("Стул-офисный"));
    QVERIFY(rename);
    Result<Edit> other = f.model->createTerm(QStringLiteral("Стол"));
    QVERIFY(other);

    f.model->setUser(QStringLiteral("Мария"));
    Result<Edit> revert = f.model->revertChange(rename->historyId);
    QVERIFY2(revert, qPrintable(revert.error()));
    QCOMPARE(f.model->term(create->id)->name, QStringLiteral("Стул"));
    QVERIFY(f.model->termId(QStringLiteral("Стол")));
    // A new edit by the one who reverted, stamped now, and itself undoable.
    QSqlQuery q(f.db->sql());
    QVERIFY(q.exec(QStringLiteral("SELECT RecUser FROM Terms WHERE ID = %1").arg(create->id)));
    QVERIFY(q.next());
    QCOMPARE(q.value(0).toString(), QStringLiteral("Мария"));
    const history::Entry latest = entries(*f.db).first();
    QCOMPARE(latest.id, revert->historyId);
    QCOMPARE(latest.kind, history::Kind::Revert);
    QCOMPARE(latest.target, rename->historyId);
    QCOMPARE(latest.user, QStringLiteral("Мария"));
    QVERIFY(latest.description.contains(rename->description));
    QVERIFY(f.model->undo(*revert));
    QCOMPARE(f.model->term(create->id)->name, QStringLiteral("Стул-офисный"));
}

void TestHistory::revertOfRowsChangedSinceIsRefused()
{
    test::Fixture f;
    Result<Edit> create = f.model->createTerm(QStringLiteral("Стул"));
    Result<Edit> rename = f.model->renameTerm(create->id, QStringLiteral("Стул-офисный"));
    QVERIFY(create && rename);
    // A second client on the same model renames it again.
    Result<std::unique_ptr<Database>> second = Database::open(f.path, Database::Mode::ReadWrite);
    QVERIFY2(second, qPrintable(second.error()));
    Model maria(*second.value(), QStringLiteral("Мария"));
    QVERIFY(maria.renameTerm(create->id, QStringLiteral("Стул-кухонный")));

    const QString before = test::snapshot(*f.db);
    const qint64 count = history::count(*f.db).value();
    Result<Edit> revert = f.model->revertChange(rename->historyId);
    QVERIFY(!revert);
    QVERIFY2(
        revert.error().contains(QStringLiteral("cannot revert change #%1").arg(rename->historyId)),
        qPrintable(revert.error()));
    QVERIFY2(revert.error().contains(QStringLiteral("changed by Мария")),
             qPrintable(revert.error()));
    QVERIFY2(revert.error().contains(QStringLiteral("nothing was changed")),
             qPrintable(revert.error()));
    QCOMPARE(test::snapshot(*f.db), before);
    QCOMPARE(history::count(*f.db).value(), count);
    // Reverting the latest change first, then the older one, works.
    const qint64 latest = entries(*f.db).first().id;
    QVERIFY(f.model->revertChange(latest));
    Result<Edit> older = f.model->revertChange(rename->historyId);
    QVERIFY2(older, qPrintable(older.error()));
    QCOMPARE(f.model->term(create->id)->name, QStringLiteral("Стул"));
    QVERIFY(!f.model->revertChange(9999));
}

void TestHistory::revertRestoresDeletedTerm()
{
    test::Fixture f;
    Result<Edit> create =
        f.model->createTerm(QStringLiteral("Стул"), QStringLiteral("для сидения"));
    QVERIFY(create);
    Result<Edit> removed = f.model->deleteTerm(create->id);
    QVERIFY2(removed, qPrintable(removed.error()));
    QVERIFY(!f.model->termId(QStringLiteral("Стул")));
    f.model->setUser(QStringLiteral("Мария"));
    QVERIFY(f.model->revertChange(removed->historyId));
    QCOMPARE(f.model->termId(QStringLiteral("Стул")), std::optional<Id>(create->id));
    QCOMPARE(f.model->term(create->id)->desc, QStringLiteral("для сидения"));
    // The term holds what its creation made (Мария's stamp aside): reverting the
    // creation deletes it again.
    QVERIFY(f.model->revertChange(create->historyId));
    QVERIFY(!f.model->termId(QStringLiteral("Стул")));
    // It is as its deletion left it again, so that can be reverted once more.
    QVERIFY(f.model->revertChange(removed->historyId));
    QVERIFY(f.model->termId(QStringLiteral("Стул")));
}

void TestHistory::bulkLoadIsRecordedWithoutRows()
{
    test::Fixture f;
    QVERIFY(f.load(QStringLiteral("Термы:\n  Стул это Терм\n")));
    const QList<history::Entry> list = entries(*f.db);
    QCOMPARE(list.size(), 1);
    QVERIFY(!list[0].revertible);
    Result<Edit> revert = f.model->revertChange(list[0].id);
    QVERIFY(!revert);
    QVERIFY2(revert.error().contains(QStringLiteral("bulk load")), qPrintable(revert.error()));
}

void TestHistory::olderSemaModelIsMigrated()
{
    test::Fixture f;
    QVERIFY(f.model->createTerm(QStringLiteral("Стул")));
    // Make it a model of schema version 1, before the history existed.
    QVERIFY(f.db->exec(QStringLiteral("DROP TABLE HistoryElements")));
    QVERIFY(f.db->exec(QStringLiteral("DROP TABLE History")));
    QVERIFY(
        f.db->exec(f.db->isServer()
                       ? QStringLiteral("UPDATE sema_meta SET value = 1 WHERE key = 'user_version'")
                       : QStringLiteral("PRAGMA user_version = 1")));
    f.model.reset();
    f.db.reset();

    Result<std::unique_ptr<Database>> reading = Database::open(f.path, Database::Mode::ReadOnly);
    QVERIFY2(reading, qPrintable(reading.error()));
    QVERIFY(reading.value()->isOlderSema());
    QCOMPARE(reading.value()->flavour(), Database::Flavour::Sema);
    QVERIFY(!history::isKept(*reading.value()));
    QVERIFY(entries(*reading.value()).isEmpty());
    reading.value().reset();

    Result<std::unique_ptr<Database>> writing = Database::open(f.path, Database::Mode::ReadWrite);
    QVERIFY2(writing, qPrintable(writing.error()));
    QVERIFY(!writing.value()->isOlderSema());
    QVERIFY(history::isKept(*writing.value()));
    if (!writing.value()->isServer()) {
        // A file is backed up first, as every upgrade is.
        const QStringList backups = QFileInfo(f.path).dir().entryList(
            {QFileInfo(f.path).fileName() + QStringLiteral(".before-sema-*")});
        QCOMPARE(backups.size(), 1);
    }
    Model model(*writing.value(), QStringLiteral("tester"));
    QVERIFY(model.termId(QStringLiteral("Стул")));
    QVERIFY(model.createTerm(QStringLiteral("Стол")));
    QCOMPARE(entries(*writing.value()).size(), 1);
    f.db = std::move(writing).value();
}

// The revert's own stamps (another second, another user) do not make the
// older change look changed since.
void TestHistory::laterRevertedFirstAcrossSeconds()
{
    test::Fixture f;
    Result<Edit> create = f.model->createTerm(QStringLiteral("Стул"));
    Result<Edit> first = f.model->renameTerm(create->id, QStringLiteral("Стул-офисный"));
    QTest::qWait(1100);
    Result<Edit> second = f.model->renameTerm(create->id, QStringLiteral("Стул-кухонный"));
    QVERIFY(create && first && second);
    QTest::qWait(1100);
    f.model->setUser(QStringLiteral("Мария"));
    QVERIFY(f.model->revertChange(second->historyId));
    QTest::qWait(1100);
    Result<Edit> older = f.model->revertChange(first->historyId);
    QVERIFY2(older, qPrintable(older.error()));
    QCOMPARE(f.model->term(create->id)->name, QStringLiteral("Стул"));
}

void TestHistory::revertedCreationStillUsedIsRefused()
{
    test::Fixture f;
    Result<Edit> furniture = f.model->createTerm(QStringLiteral("Мебель"));
    Result<Edit> chair = f.model->createTerm(QStringLiteral("Стул"));
    QVERIFY(furniture && chair);
    QVERIFY(f.model->addSuperclass(chair->id, furniture->id));
    const QString before = test::snapshot(*f.db);
    Result<Edit> refused = f.model->revertChange(chair->historyId);
    QVERIFY(!refused);
    QVERIFY2(refused.error().contains(QStringLiteral("still use")), qPrintable(refused.error()));
    QCOMPARE(test::snapshot(*f.db), before);
    // A creation nothing uses is reverted as a delete: the ID is never reused.
    Result<Edit> table = f.model->createTerm(QStringLiteral("Стол"));
    QVERIFY(f.model->revertChange(table->historyId));
    QVERIFY(!f.model->termId(QStringLiteral("Стол")));
    QVERIFY(f.model->term(table->id)->deleted);
    Result<Edit> next = f.model->createTerm(QStringLiteral("Полка"));
    QVERIFY(next && next->id != table->id);
}

void TestHistory::revertKeepsTheClassificationExact()
{
    test::Fixture f;
    const Id furniture = f.model->createTerm(QStringLiteral("Мебель"))->id;
    const Id chair = f.model->createTerm(QStringLiteral("Стул"))->id;
    const Id office = f.model->createTerm(QStringLiteral("Стул-офисный"))->id;
    Result<Edit> chairIsFurniture = f.model->addSuperclass(chair, furniture);
    QVERIFY(chairIsFurniture);
    QVERIFY(f.model->addSuperclass(office, chair));
    QVERIFY(f.model->fits(office, furniture));
    Result<Edit> revert = f.model->revertChange(chairIsFurniture->historyId);
    QVERIFY2(revert, qPrintable(revert.error()));
    // TermTypes is made again from the classification, below the term too.
    QVERIFY(!f.model->fits(chair, furniture));
    QVERIFY(!f.model->fits(office, furniture));
    QVERIFY(f.model->fits(office, chair));
    QVERIFY(f.model->undo(*revert));
    QVERIFY(f.model->fits(office, furniture));
}

void TestHistory::revertMakingACycleIsRefused()
{
    test::Fixture f;
    const Id a = f.model->createTerm(QStringLiteral("Альфа"))->id;
    const Id b = f.model->createTerm(QStringLiteral("Бета"))->id;
    QVERIFY(f.model->addSuperclass(a, b));
    Result<Edit> removed = f.model->removeSuperclass(a, b);
    QVERIFY(removed);
    QVERIFY(f.model->addSuperclass(b, a));
    const QString before = test::snapshot(*f.db);
    Result<Edit> refused = f.model->revertChange(removed->historyId);
    QVERIFY(!refused);
    QVERIFY2(refused.error().contains(QStringLiteral("cycle")), qPrintable(refused.error()));
    QCOMPARE(test::snapshot(*f.db), before);
}

// A revert writes rows back into the model as it is now: a superclass edge to a
// term deleted since, or a name another element has taken since, would leave
// the model broken (or fail on the database's unique index); both are refused
// with a message of the model's own.
void TestHistory::revertBringsBackOnlyWhatStandsNow()
{
    test::Fixture f;
    const Id furniture = f.model->createTerm(QStringLiteral("Мебель"))->id;
    const Id chair = f.model->createTerm(QStringLiteral("Стул"))->id;
    QVERIFY(f.model->addSuperclass(chair, furniture));
    Result<Edit> removed = f.model->removeSuperclass(chair, furniture);
    QVERIFY(removed);
    Result<Edit> gone = f.model->deleteTerm(furniture);
    QVERIFY2(gone, qPrintable(gone.error()));
    QString before = test::snapshot(*f.db);
    Result<Edit> refused = f.model->revertChange(removed->historyId);
    QVERIFY(!refused);
    QVERIFY2(refused.error().startsWith(QStringLiteral("cannot revert change #")) &&
                 refused.error().contains(QStringLiteral("names no term")) &&
                 refused.error().endsWith(QStringLiteral("nothing was changed")),
             qPrintable(refused.error()));
    QCOMPARE(test::snapshot(*f.db), before);
    // Restored first, the edge comes back.
    QVERIFY(f.model->revertChange(gone->historyId));
    QVERIFY2(f.model->revertChange(removed->historyId), "after the restore");
    QVERIFY(f.model->fits(chair, furniture));

    Result<Edit> renamed = f.model->renameTerm(chair, QStringLiteral("Табурет"));
    QVERIFY(renamed);
    QVERIFY(f.model->createTerm(QStringLiteral("Стул")));
    before = test::snapshot(*f.db);
    refused = f.model->revertChange(renamed->historyId);
    QVERIFY(!refused);
    QVERIFY2(refused.error().contains(QStringLiteral("would be named “Стул”")),
             qPrintable(refused.error()));
    QCOMPARE(test::snapshot(*f.db), before);
}

// Reverting a creation deletes the element as the model deletes one: its body
// (a predicate's slots, a rule's statements) stays, so a Restore brings it back whole.
void TestHistory::revertedCreationKeepsItsBody()
{
    test::Fixture f;
    const Id object = f.model->createTerm(QStringLiteral("Объект"))->id;
    const Id room = f.model->createTerm(QStringLiteral("Помещение"))->id;
    Predicate p;
    p.name = QStringLiteral("НАХОДИТСЯ-В");
    p.typeId = int(PredicateType::Position);
    p.slots = {object, room};
    Result<Edit> created = f.model->createPredicate(p);
    QVERIFY2(created, qPrintable(created.error()));
    const Predicate made = *f.model->predicate(created->id);
    Result<Edit> reverted = f.model->revertChange(created->historyId);
    QVERIFY2(reverted, qPrintable(reverted.error()));
    QVERIFY(f.model->predicate(created->id)->deleted);
    QVERIFY(f.model->restorePredicate(created->id));
    QCOMPARE(*f.model->predicate(created->id), made);
}

// An undone creation removes its rows; the next element must not get its ID,
// or the history of the one would show the other's changes.
void TestHistory::undoneCreationsIdIsNotReused()
{
    test::Fixture f;
    Result<Edit> chair = f.model->createTerm(QStringLiteral("Стул"));
    QVERIFY(chair);
    QVERIFY(f.model->undo(*chair));
    QVERIFY(!f.model->term(chair->id));
    Result<Edit> table = f.model->createTerm(QStringLiteral("Стол"));
    QVERIFY(table);
    QVERIFY(table->id != chair->id);
    QCOMPARE(
        descriptions(::entries(*f.db, history::ElementKey{QStringLiteral("Terms"), table->id})),
        QStringList{table->description});
}

// A macro making 450 terms at once: one entry, found from each of them (the
// index is written many rows to a statement).
void TestHistory::oneEditOfManyElementsIndexesEach()
{
    test::Fixture f;
    QList<Id> made;
    Result<Edit> macro = f.model->edit(QStringLiteral("Комнаты"), [&](Writer &) -> Result<Id> {
        for (int i = 1; i <= 450; ++i) {
            Result<Edit> e = f.model->createTerm(QStringLiteral("Комната-%1").arg(i));
            if (!e)
                return Error{e.error()};
            made << e->id;
        }
        return Id(0);
    });
    QVERIFY2(macro, qPrintable(macro.error()));
    QCOMPARE(made.size(), 450);
    for (const Id id : {made.first(), made[199], made[200], made.last()})
        QCOMPARE(descriptions(::entries(*f.db, history::ElementKey{QStringLiteral("Terms"), id})),
                 QStringList{QStringLiteral("Комнаты")});
    QSqlQuery q(f.db->sql());
    QVERIFY(q.exec(QStringLiteral("SELECT COUNT(*) FROM HistoryElements WHERE HistoryID = %1")
                       .arg(macro->historyId)) &&
            q.next());
    QCOMPARE(q.value(0).toInt(), 450);
}

// Reverting a delete brings back what the delete took: a term with a fact typed
// by its superclass (the classification is made again before the fact is
// judged); a fact made again since is not brought back twice; a rule whose
// predicate was deleted since is not brought back naming it.
void TestHistory::revertOfADeleteChecksWhatItBringsBack()
{
    test::Fixture f;
    const auto term = [&](const char *name) {
        return f.model->createTerm(QString::fromUtf8(name))->id;
    };
    const Id furniture = term("Мебель"), wardrobe = term("Шкаф"), room = term("Помещение"),
             bedroom = term("Спальня");
    QVERIFY(f.model->addSuperclass(wardrobe, furniture));
    QVERIFY(f.model->addSuperclass(bedroom, room));
    Predicate standsIn;
    standsIn.name = QStringLiteral("СТОИТ-В");
    standsIn.typeId = int(PredicateType::Position);
    standsIn.slots = {furniture, room};
    const Id predicate = f.model->createPredicate(standsIn)->id;
    const Id fact = f.model->createProp(predicate, {wardrobe, bedroom})->id;

    Result<Edit> gone = f.model->deleteTerm(wardrobe);
    QVERIFY2(gone, qPrintable(gone.error()));
    Result<Edit> back = f.model->revertChange(gone->historyId);
    QVERIFY2(back, qPrintable(back.error()));
    QVERIFY(f.model->fits(wardrobe, furniture));
    QVERIFY(!f.model->prop(fact)->deleted);

    Result<Edit> removed = f.model->deleteProp(fact);
    QVERIFY(removed);
    Result<Edit> again = f.model->createProp(predicate, {wardrobe, bedroom});
    QVERIFY(again && again->id != fact);
    QString before = test::snapshot(*f.db);
    Result<Edit> refused = f.model->revertChange(removed->historyId);
    QVERIFY(!refused);
    QVERIFY2(refused.error().contains(QStringLiteral("would be there twice")),
             qPrintable(refused.error()));
    QCOMPARE(test::snapshot(*f.db), before);

    Predicate near;
    near.name = QStringLiteral("ОКОЛО");
    near.typeId = int(PredicateType::Position);
    near.slots = {furniture, furniture};
    const Id nearId = f.model->createPredicate(near)->id;
    Rule r;
    r.name = QStringLiteral("Подойти");
    r.params = {{furniture, QStringLiteral("?м")}};
    Statement st;
    st.predicateId = nearId;
    st.args = {{true, QStringLiteral("?м"), furniture}, {false, {}, wardrobe}};
    r.section(Section::Precondition) << st;
    const Id rule = f.model->createRule(r)->id;
    Result<Edit> ruleGone = f.model->deleteRule(rule);
    QVERIFY(ruleGone);
    QVERIFY2(f.model->deletePredicate(nearId), "no live rule names it");
    before = test::snapshot(*f.db);
    refused = f.model->revertChange(ruleGone->historyId);
    QVERIFY(!refused);
    QVERIFY2(refused.error().contains(QStringLiteral("RuleStatements")) &&
                 refused.error().contains(QStringLiteral("which has been deleted since")),
             qPrintable(refused.error()));
    QCOMPARE(test::snapshot(*f.db), before);
}

// The notation pane's basis: an edit is refused when the element's text has
// changed since, naming the change from the history; only that refusal counts
// as stale (the pane then takes the element as it reads now).
void TestHistory::aTextBasisNamesTheChangeSince()
{
    test::Fixture f;
    const Id chair = f.model->createTerm(QStringLiteral("Стул"))->id;
    Model::Basis basis = f.model->basisOf(QStringLiteral("Terms"), chair);
    QString text = QStringLiteral("Стул");
    basis.text = text;
    basis.textNow = [&] {
        return text;
    };
    Model maria(*f.db, QStringLiteral("Мария"));
    QVERIFY(maria.describeTerm(chair, QStringLiteral("Стул на кухне")));
    text = QStringLiteral("Стул \"Стул на кухне\"");
    f.model->expectBasis(basis);
    Result<Edit> refused = f.model->renameTerm(chair, QStringLiteral("Табурет"));
    QVERIFY(!refused);
    QVERIFY(f.model->refusedAsStale());
    QVERIFY2(refused.error().contains(QStringLiteral("Мария changed the element at ")) &&
                 refused.error().contains(QStringLiteral("(“Describe term Стул”)")) &&
                 refused.error().contains(QStringLiteral("so “Rename term Стул to Табурет” was "
                                                         "not made")),
             qPrintable(refused.error()));
    QCOMPARE(f.model->term(chair)->name, QStringLiteral("Стул"));
    // Held, the edit goes on to its own checks; their refusal is not a stale one.
    basis = f.model->basisOf(QStringLiteral("Terms"), chair);
    basis.text = text;
    basis.textNow = [&] {
        return text;
    };
    f.model->expectBasis(basis);
    QVERIFY(!f.model->renameTerm(chair, QString()));
    QVERIFY(!f.model->refusedAsStale());
    f.model->expectBasis(basis);
    QVERIFY(f.model->renameTerm(chair, QStringLiteral("Табурет")));
}

// Who deleted Стул? The history of an element asked for by name finds it deleted too.
void TestHistory::cliShowsTheHistoryOfADeletedTerm()
{
    test::Fixture f;
    Result<Edit> create = f.model->createTerm(QStringLiteral("Стул"));
    QVERIFY(create);
    f.model->setUser(QStringLiteral("Мария"));
    Result<Edit> removed = f.model->deleteTerm(create->id);
    QVERIFY(removed);
    QVERIFY(f.model->createTerm(QStringLiteral("Стол")));
    QString out, err;
    QCOMPARE(test::runCli({QStringLiteral("history"), f.path, QStringLiteral("--element"),
                           QStringLiteral("term:Стул")},
                          &out, &err),
             0);
    const QStringList lines = out.trimmed().split(QLatin1Char('\n'));
    QCOMPARE(lines.size(), 2);
    QVERIFY2(lines[0].startsWith(QStringLiteral("#%1\t").arg(removed->historyId)) &&
                 lines[0].contains(QStringLiteral("\tМария\t")) &&
                 lines[0].endsWith(removed->description),
             qPrintable(lines[0]));
    QVERIFY2(lines[1].endsWith(create->description), qPrintable(lines[1]));
    QCOMPARE(test::runCli({QStringLiteral("history"), f.path, QStringLiteral("--element"),
                           QStringLiteral("term:Нет-такого")},
                          &out, &err),
             2);
    QVERIFY2(err.contains(QStringLiteral("no term named 'Нет-такого'")), qPrintable(err));
}

QTEST_GUILESS_MAIN(TestHistory)
#include "tst_history.moc"
