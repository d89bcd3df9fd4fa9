// The checker on real models: the sample apartment checks clean, checks that
// ordinary editing can trigger are found, and after any sequence of edits the
// incremental re-check agrees with a full check of the file.
#include "check/checker.h"
#include "model/model.h"
#include "store/database.h"
#include "store/writer.h"
#include "testutil.h"
#include "util/text.h"

#include <QRandomGenerator>
#include <QSqlQuery>
#include <QSqlRecord>
#include <QTest>

using namespace sema;
using namespace sema::check;

namespace {

QStringList describe(const Checker &c, const QList<Diagnostic> &list)
{
    QStringList out;
    for (const Diagnostic &d : list)
        out << QLatin1String(info(d.check).id) + QLatin1Char(' ') + c.location(d) +
                   QStringLiteral(": ") + c.message(d);
    return out;
}

QStringList ids(const QList<Diagnostic> &list)
{
    QStringList out;
    for (const Diagnostic &d : list)
        out << QLatin1String(info(d.check).id);
    return out;
}

Checker checked(const Database &db)
{
    auto c = Checker::run(db);
    if (!c)
        qFatal("check failed: %s", qPrintable(c.error()));
    return std::move(c).value();
}

QVariant pick(const Database &db, QRandomGenerator &rng, const QString &sql)
{
    QSqlQuery count(db.sql());
    count.exec(QStringLiteral("SELECT count(*) FROM (%1) AS picked").arg(sql));
    count.next();
    const int n = count.value(0).toInt();
    if (n == 0)
        return {};
    QSqlQuery q(db.sql());
    q.exec(QStringLiteral("%1 LIMIT 1 OFFSET %2").arg(sql).arg(rng.bounded(n)));
    q.next();
    QVariantList row;
    for (int i = 0; i < q.record().count(); ++i)
        row << q.value(i);
    return row;
}

} // namespace

class TestCheck : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void sampleChecksClean();
    void editsRaiseAndClearDiagnostics();
    void messagesNameTheElements();
    void updatesThatOnceLeftStaleDiagnostics();
    void fullCheckReportsProgressAndCancels();
    void incrementalAgreesWithFull_data();
    void incrementalAgreesWithFull();
    void manyTermsSharingOneVolume();
};

void TestCheck::sampleChecksClean()
{
    QTemporaryDir dir;
    auto db = Database::open(test::sampleCopy(dir), Database::Mode::ReadOnly);
    QVERIFY2(db, qPrintable(db.error()));
    const Checker c = checked(*db.value());
    QCOMPARE(c.count(Severity::Error), 0);
    // The one warning samples/apartment.txt explains: the paper's rule kept as an example.
    const QList<Diagnostic> all = c.diagnostics();
    QCOMPARE(describe(c, all).size(), 1);
    QCOMPARE(ids(all), QStringList{QStringLiteral("rule.never-applicable")});
    QCOMPARE(c.elementName(all[0].element), L("Движение-в_от-двери_до-позиции_объекта_"));
    QCOMPARE(Checker::fieldText(all[0].element.kind, all[0].field),
             QStringLiteral("precondition 2"));
}

void TestCheck::editsRaiseAndClearDiagnostics()
{
    test::Fixture f;
    QVERIFY(f.load(QString::fromUtf8(R"(
Предикаты:
  Состояние _СОСТОЯНИЕ_(Дверь, Состояние-двери)
Термы:
  Дверь это Терм
  Дверь-1 это Дверь
  Дверь-2 это Дверь
  Состояние-двери это Терм
  Открыта это Состояние-двери
  Закрыта это Состояние-двери
Группа: Утро
  _СОСТОЯНИЕ_(Дверь-1, Открыта)
  _СОСТОЯНИЕ_(Дверь-2, Закрыта)
)")));
    Checker c = checked(*f.db);
    QCOMPARE(describe(c, c.diagnostics()), QStringList());

    Model &m = *f.model;
    const Id group = *m.groupId(L("Утро"));
    const Id state = *m.predicateId(L("_СОСТОЯНИЕ_"));
    // A second state of Дверь-1 as a fact in the same group.
    auto prop = m.createProp(state, {*m.termId(L("Дверь-1")), *m.termId(L("Закрыта"))});
    QVERIFY2(prop, qPrintable(prop.error()));
    Checker::Delta d = c.update(prop->changes);
    QCOMPARE(ids(d.added), QStringList{QStringLiteral("prop.no-group")});
    QVERIFY(d.removed.isEmpty());
    auto member = m.setValidity(group, prop->id, 100);
    QVERIFY(member);
    d = c.update(member->changes);
    QCOMPARE(ids(d.added), QStringList{QStringLiteral("group.conflicting-states")});
    QCOMPARE(ids(d.removed), QStringList{QStringLiteral("prop.no-group")});
    // An assumption is no conflict.
    auto lower = m.setValidity(group, prop->id, 40);
    QVERIFY(lower);
    d = c.update(lower->changes);
    QCOMPARE(ids(d.removed), QStringList{QStringLiteral("group.conflicting-states")});
    // Undo brings it back; the journal backwards is the same as a fresh check.
    QVERIFY(m.undo(*lower));
    d = c.update(lower->changes, false);
    QCOMPARE(ids(d.added), QStringList{QStringLiteral("group.conflicting-states")});
    QCOMPARE(c.diagnostics(), checked(*f.db).diagnostics());

    // Two terms that nothing tells apart; a name with a space.
    auto t1 = m.createTerm(L("Дверь-3"));
    QVERIFY(t1);
    c.update(t1->changes);
    auto t1up = m.addSuperclass(t1->id, *m.termId(L("Дверь")), group);
    QVERIFY(t1up);
    d = c.update(t1up->changes);
    QVERIFY(d.added.isEmpty()); // Дверь-1 and Дверь-2 have states, Дверь-3 is alone in its volume
    auto t2 = m.createTerm(L("Дверь 4"));
    QVERIFY(t2);
    c.update(t2->changes);
    auto t2up = m.addSuperclass(t2->id, *m.termId(L("Дверь")), group);
    QVERIFY(t2up);
    d = c.update(t2up->changes);
    QCOMPARE(ids(d.added),
             (QStringList{QStringLiteral("term.same-volume"), QStringLiteral("term.same-volume")}));
    QCOMPARE(ids(c.diagnostics({Kind::Term, t2->id})),
             (QStringList{QStringLiteral("term.same-volume"), QStringLiteral("term.naming")}));
    QCOMPARE(c.diagnostics(), checked(*f.db).diagnostics());
}

void TestCheck::messagesNameTheElements()
{
    test::Fixture f;
    QVERIFY(f.load(QString::fromUtf8(R"(
Предикаты:
  Позиция _НАХОДИТСЯ-В_(Объект, Помещение)
Термы:
  Объект это Терм
  Стол это Объект
  Помещение это Терм
  Кухня это Помещение
Группа: Утро
  _НАХОДИТСЯ-В_(Стол, Кухня)
)")));
    Model &m = *f.model;
    // A raw write, as another tool could make: the prop's slot 2 now holds Стол.
    const Id prop = *m.findProp(*m.predicateId(L("_НАХОДИТСЯ-В_")),
                                {*m.termId(L("Стол")), *m.termId(L("Кухня"))});
    auto e = m.edit(QStringLiteral("raw"), [&](Writer &w) -> Result<Id> {
        if (Status s = w.update(L("Props"), {prop, 2}, {{L("TermID"), *m.termId(L("Стол"))}}); !s)
            return Error{s.error()};
        return prop;
    });
    QVERIFY(e);
    Checker c = checked(*f.db);
    const QList<Diagnostic> all = c.diagnostics();
    QCOMPARE(ids(all), QStringList{QStringLiteral("prop.slot-type")});
    QCOMPARE(c.location(all[0]), L("Props %1 _НАХОДИТСЯ-В_(Стол, Стол)").arg(prop));
    QCOMPARE(c.message(all[0]), L("Slot 2 holds «Стол», which is not a «Помещение»."));
    QCOMPARE(c.fix(all[0]),
             L("Choose a term of type «Помещение», or classify «Стол» under «Помещение»."));
    // Names are looked up when shown: a rename shows at once.
    auto renamed = m.renameTerm(*m.termId(L("Стол")), L("Стол-обеденный"));
    QVERIFY(renamed);
    QVERIFY(c.update(renamed->changes).isEmpty());
    QCOMPARE(c.message(all[0]), L("Slot 2 holds «Стол-обеденный», which is not a «Помещение»."));
}

// Edits a review found the incremental check missed; each now equals a full check.
void TestCheck::updatesThatOnceLeftStaleDiagnostics()
{
    test::Fixture f;
    QVERIFY(f.load(QString::fromUtf8(R"(
Предикаты:
  Позиция _НАХОДИТСЯ-В_(Объект, Помещение)
Термы:
  Объект это Терм
  Стол это Объект
  Стул это Объект
  Помещение это Терм
  Кухня это Помещение
  Спальня это Помещение
Группа: Утро
  _НАХОДИТСЯ-В_(Стол, Кухня)
  _НАХОДИТСЯ-В_(Стул, Спальня)
Действие: Убрать
(Параметры: Объект ?x, Помещение ?y)
(Предусловие: _НАХОДИТСЯ-В_(Объект ?x, Помещение ?y))
(Эффект-: _НАХОДИТСЯ-В_(Объект ?x, Помещение ?y))
)")));
    Model &m = *f.model;
    Checker c = checked(*f.db);
    auto same = [&] {
        return describe(c, c.diagnostics()) == describe(c, checked(*f.db).diagnostics());
    };
    QVERIFY(same());

    // Deleting the only group makes the rule's precondition unsatisfiable.
    auto deleted = m.deleteGroup(*m.groupId(L("Утро")));
    QVERIFY2(deleted, qPrintable(deleted.error()));
    QCOMPARE(ids(c.update(deleted->changes).added).count(QStringLiteral("rule.never-applicable")),
             1);
    QVERIFY(same());
    QVERIFY(m.undo(*deleted));
    c.update(deleted->changes, false);
    QVERIFY(same());

    // A raw delete of a term with no cascade: its look-alike is alone again.
    auto twin = m.createTerm(L("Стул-2"));
    QVERIFY(twin);
    c.update(twin->changes);
    auto up = m.addSuperclass(twin->id, *m.termId(L("Объект")));
    QVERIFY(up);
    c.update(up->changes);
    auto lone = m.createTerm(L("Стул-3"));
    QVERIFY(lone);
    c.update(lone->changes);
    auto up3 = m.addSuperclass(lone->id, *m.termId(L("Объект")));
    QVERIFY(up3);
    c.update(up3->changes);
    QCOMPARE(ids(c.diagnostics({Kind::Term, twin->id})),
             QStringList{QStringLiteral("term.same-volume")});
    auto raw = m.edit(QStringLiteral("raw"), [&](Writer &w) -> Result<Id> {
        if (Status s = w.update(L("Terms"), {lone->id}, {{L("Deleted"), 1}}); !s)
            return Error{s.error()};
        return lone->id;
    });
    QVERIFY(raw);
    c.update(raw->changes);
    QVERIFY(c.diagnostics({Kind::Term, twin->id}).isEmpty());
    QVERIFY(same());

    // One journal that changes a row twice, undone: the first state comes back.
    const Id table = *m.termId(L("Стол"));
    auto twice = m.edit(QStringLiteral("raw"), [&](Writer &w) -> Result<Id> {
        for (const char *name : {"Табурет", "Стол 2"})
            if (Status s = w.update(L("Terms"), {table}, {{L("Name"), L(name)}}); !s)
                return Error{s.error()};
        return table;
    });
    QVERIFY(twice);
    c.update(twice->changes);
    QCOMPARE(c.mirror().terms.value(table).name, L("Стол 2"));
    QVERIFY(m.undo(*twice));
    c.update(twice->changes, false);
    QCOMPARE(c.mirror().terms.value(table).name, L("Стол"));
    QVERIFY(same());
}

void TestCheck::fullCheckReportsProgressAndCancels()
{
    QTemporaryDir dir;
    auto db = Database::open(test::sampleCopy(dir), Database::Mode::ReadOnly);
    QVERIFY(db);
    QList<int> seen;
    auto c = Checker::run(*db.value(), [&](int percent) {
        seen << percent;
        return true;
    });
    QVERIFY(c);
    QVERIFY(seen.size() > 3);
    QVERIFY(std::is_sorted(seen.begin(), seen.end()));
    QCOMPARE(seen.first(), 0);
    QCOMPARE(seen.last(), 100);
    QCOMPARE(c->diagnostics(), checked(*db.value()).diagnostics());
    // Cancelled while reading, and while checking.
    for (int at : {0, 50}) {
        auto cancelled = Checker::run(*db.value(), [at](int percent) { return percent < at; });
        QVERIFY(!cancelled);
        QCOMPARE(cancelled.error(), QStringLiteral("the check was cancelled"));
    }
}

void TestCheck::incrementalAgreesWithFull_data()
{
    QTest::addColumn<quint32>("seed");
    QTest::newRow("seed 1") << 1u;
    QTest::newRow("seed 2") << 2u;
    QTest::newRow("seed 3") << 3u;
}

// Random edits of the sample — through the Model, and raw writes that break
// the rules as another tool could — each followed by an incremental update,
// sometimes undone and redone; after each, the checker must equal a full check.
void TestCheck::incrementalAgreesWithFull()
{
    QFETCH(quint32, seed);
    QRandomGenerator rng(seed);
    QTemporaryDir dir;
    const QString path = test::sampleCopy(dir, L("модель.db"));
    auto opened = Database::open(path, Database::Mode::ReadWrite);
    QVERIFY2(opened, qPrintable(opened.error()));
    Database &db = *opened.value();
    Model m(db, QStringLiteral("tester"));
    Checker c = checked(db);
    QList<Edit> done;

    auto raw = [&](const QString &table, const QVariantList &key, const QVariantMap &values) {
        return m.edit(QStringLiteral("raw"), [&](Writer &w) -> Result<Id> {
            if (Status s = w.update(table, key, values); !s)
                return Error{s.error()};
            return 0;
        });
    };
    auto randomTerm = [&] {
        return pick(db, rng, L("SELECT ID FROM Terms WHERE Deleted = 0 ORDER BY ID"))
            .toList()
            .value(0)
            .toLongLong();
    };
    auto randomName = [&] {
        return pick(db, rng, L("SELECT Name FROM Terms ORDER BY ID")).toList().value(0).toString();
    };

    int applied = 0;
    for (int step = 0; step < 120; ++step) {
        Result<Edit> e = Error{QString()};
        const int op = rng.bounded(18);
        switch (op) {
        case 0:
            e = m.renameTerm(randomTerm(),
                             rng.bounded(2) ? randomName() + L(" копия") : L("Терм-%1").arg(step));
            break;
        case 1:
            e = m.addSuperclass(randomTerm(), randomTerm(), m.groupId(L("Стационарная-модель")));
            break;
        case 2: {
            const QVariantList edge =
                pick(db, rng,
                     L("SELECT a.TermID, b.TermID FROM Props a JOIN Props b ON "
                       "b.ID = a.ID AND b.TermNo = 2 WHERE a.TermNo = 1 AND "
                       "a.PredicateID = 1 AND a.Deleted = 0 ORDER BY a.ID"))
                    .toList();
            if (!edge.isEmpty())
                e = m.removeSuperclass(edge[0].toLongLong(), edge[1].toLongLong());
            break;
        }
        case 3: { // a prop row now names another term: types, volumes, maybe the classification
            const QVariantList row =
                pick(db, rng,
                     L("SELECT ID, TermNo FROM Props WHERE Deleted = 0 ORDER BY ID, TermNo"))
                    .toList();
            if (!row.isEmpty())
                e = raw(L("Props"), row, {{L("TermID"), randomTerm()}});
            break;
        }
        case 4: {
            const QVariantList row =
                pick(db, rng, L("SELECT GroupID, PropID FROM PropGroups ORDER BY GroupID, PropID"))
                    .toList();
            if (!row.isEmpty())
                e = raw(L("PropGroups"), row, {{L("PropValidity"), rng.bounded(101)}});
            break;
        }
        case 5: {
            const QVariantList row =
                pick(db, rng, L("SELECT GroupID, PropID FROM PropGroups ORDER BY GroupID, PropID"))
                    .toList();
            if (!row.isEmpty())
                e = m.removeFromGroup(row[0].toLongLong(), row[1].toLongLong());
            break;
        }
        case 6: // a term deleted without its cascade: references to it break
            e = raw(L("Terms"), {randomTerm()}, {{L("Deleted"), 1}});
            break;
        case 7: {
            const QVariantList row =
                pick(db, rng,
                     L("SELECT ID FROM Predicates WHERE Deleted = 0 AND ID > 1 ORDER BY ID"))
                    .toList();
            if (!row.isEmpty())
                e = raw(L("Predicates"), row,
                        {{rng.bounded(2) ? L("TypeID") : L("TermCount"), 1 + rng.bounded(5)}});
            break;
        }
        case 8: {
            const QVariantList row = pick(db, rng,
                                          L("SELECT RuleID, TypeID, PredicateNo, TermNo FROM "
                                            "RuleStatements ORDER BY 1, 2, 3, 4"))
                                         .toList();
            if (!row.isEmpty())
                e = raw(L("RuleStatements"), row,
                        rng.bounded(2) ? QVariantMap{{L("TermID"), randomTerm()}}
                                       : QVariantMap{{L("VarName"), L("?новая")}});
            break;
        }
        case 9: {
            const QVariantList row =
                pick(db, rng,
                     L("SELECT ScriptID, StepNo, TermNo FROM ScriptActionTerms "
                       "ORDER BY 1, 2, 3"))
                    .toList();
            if (!row.isEmpty())
                e = raw(L("ScriptActionTerms"), row, {{L("TermID"), randomTerm()}});
            break;
        }
        case 10: {
            const QVariantList row =
                pick(db, rng, L("SELECT ID FROM Rules WHERE Deleted = 0 ORDER BY ID")).toList();
            if (!row.isEmpty())
                e = raw(L("Rules"), row,
                        {{rng.bounded(2) ? L("TypeID") : L("Probability"), rng.bounded(4)}});
            break;
        }
        case 11: {
            const QVariantList row =
                pick(db, rng,
                     L("SELECT ID FROM Props WHERE Deleted = 0 AND TermNo = 1 ORDER BY ID"))
                    .toList();
            if (!row.isEmpty())
                e = m.deleteProp(row[0].toLongLong());
            break;
        }
        case 12: {
            const QVariantList row =
                pick(db, rng,
                     L("SELECT ID FROM Predicates WHERE Deleted = 0 AND ID > 1 ORDER BY ID"))
                    .toList();
            if (!row.isEmpty()) {
                const Id p = row[0].toLongLong();
                QList<Id> terms;
                for (int i = 0; i < m.predicate(p)->slots.size(); ++i)
                    terms << randomTerm();
                e = m.createProp(p, terms);
            }
            break;
        }
        case 13:
            e = m.edit(QStringLiteral("raw"), [&](Writer &w) -> Result<Id> {
                if (Status s = w.insert(L("TermTypes"), {{L("TermTypeID"), randomTerm()},
                                                         {L("TermID"), randomTerm()}});
                    !s)
                    return Error{s.error()};
                return 0;
            });
            break;
        case 14:
            if (!done.isEmpty()) {
                const Edit last = done.takeLast();
                QVERIFY(m.undo(last));
                c.update(last.changes, false);
                ++applied;
                break;
            }
            Q_FALLTHROUGH();
        case 15: {
            const QVariantList row =
                pick(db, rng, L("SELECT ScriptID, StepNo FROM ScriptActions ORDER BY 1, 2"))
                    .toList();
            if (!row.isEmpty())
                e = raw(L("ScriptActions"), row, {{L("RuleOrScriptID"), 1 + rng.bounded(16)}});
            break;
        }
        case 16: { // the same prop once more under a new ID
            const QVariantList row =
                pick(db, rng,
                     L("SELECT ID FROM Props WHERE Deleted = 0 AND TermNo = 1 ORDER BY ID"))
                    .toList();
            if (row.isEmpty())
                break;
            const Prop p = *m.prop(row[0].toLongLong());
            e = m.edit(QStringLiteral("raw"), [&](Writer &w) -> Result<Id> {
                const Id id = *m.nextId(L("Props"));
                for (int i = 0; i < p.terms.size(); ++i)
                    if (Status s = w.insert(L("Props"), {{L("ID"), id},
                                                         {L("TermNo"), i + 1},
                                                         {L("PredicateID"), p.predicateId},
                                                         {L("TermID"), p.terms[i]}});
                        !s)
                        return Error{s.error()};
                return id;
            });
            break;
        }
        case 17:
            e = m.createTerm(L("Новый-%1").arg(step));
            break;
        }
        if (e) {
            c.update(e->changes);
            done << e.value();
            ++applied;
        }
        const Checker full = checked(db);
        if (c.diagnostics() != full.diagnostics()) {
            const QStringList inc = describe(c, c.diagnostics()),
                              ful = describe(full, full.diagnostics());
            QStringList onlyInc, onlyFull;
            for (const QString &s : inc)
                if (!ful.contains(s))
                    onlyInc << s;
            for (const QString &s : ful)
                if (!inc.contains(s))
                    onlyFull << s;
            QFAIL(qPrintable(QStringLiteral("step %1 (op %2): incremental only: %3\nfull only: %4")
                                 .arg(step)
                                 .arg(op)
                                 .arg(onlyInc.join(L("\n  ")), onlyFull.join(L("\n  ")))));
        }
    }
    QVERIFY2(applied > 60, qPrintable(QString::number(applied)));
    QVERIFY(c.count(Severity::Error) > 0); // the raw writes did break things
}

// Terms entered before any of their props all share one volume: each is warned
// about, naming a few of the others and the count, and an edit that sets one
// apart is checked incrementally without asking every term about every other
// (that was a million steps per thousand terms).
void TestCheck::manyTermsSharingOneVolume()
{
    constexpr int Count = 3000;
    test::Fixture f;
    QString text = L("Термы:\n  Вещь это Терм\n  Красный это Терм\n");
    for (int i = 1; i <= Count; ++i)
        text += L("  Вещь-%1 это Вещь\n").arg(i);
    QVERIFY(f.load(text));
    Checker c = checked(*f.db);
    int sameVolume = 0;
    for (const Diagnostic &d : c.diagnostics())
        if (d.check == CheckId::TermSameVolume)
            ++sameVolume;
    QCOMPARE(sameVolume, Count);
    const Id first = f.model->termId(L("Вещь-1")).value();
    QString message;
    for (const Diagnostic &d : c.diagnostics())
        if (d.check == CheckId::TermSameVolume && d.element.id == first)
            message = c.message(d);
    QVERIFY2(message.contains(L("«Вещь-2»")) && message.contains(L("and %1 more").arg(Count - 11)),
             qPrintable(message));

    // Вещь-7 becomes a Красный thing too: its volume is its own now.
    const Id seventh = f.model->termId(L("Вещь-7")).value();
    const Result<Edit> e = f.model->addSuperclass(seventh, f.model->termId(L("Красный")).value());
    QVERIFY2(e, qPrintable(e.error()));
    c.update(e->changes);
    QCOMPARE(c.diagnostics(), checked(*f.db).diagnostics());
    sameVolume = 0;
    for (const Diagnostic &d : c.diagnostics())
        if (d.check == CheckId::TermSameVolume)
            ++sameVolume;
    QCOMPARE(sameVolume, Count - 1);
}

QTEST_GUILESS_MAIN(TestCheck)
#include "tst_check.moc"
