// TermTypes must always be the exact transitive closure of the classification.
// Random DAGs and random edit sequences are compared with a brute-force closure.
#include "model/model.h"
#include "model/sqlutil.h"
#include "store/database.h"
#include "testutil.h"

#include <QRandomGenerator>
#include <QSqlQuery>
#include <QTest>

using namespace sema;

class TestClosure : public QObject
{
    Q_OBJECT

private:
    static QSet<QPair<Id, Id>> stored(const Database &db)
    {
        QSet<QPair<Id, Id>> out;
        QSqlQuery q(db.sql());
        q.exec(QStringLiteral("SELECT TermTypeID, TermID FROM TermTypes WHERE Deleted = 0"));
        while (q.next())
            out.insert({q.value(0).toLongLong(), q.value(1).toLongLong()});
        return out;
    }
    // Every (ancestor, descendant) pair, by a search from every term over the live edges.
    static QSet<QPair<Id, Id>> bruteForce(const Model &m)
    {
        QHash<Id, QList<Id>> parents;
        for (const Prop &p : m.props())
            if (p.predicateId == ClassificationPredicateId)
                parents[p.terms[0]] << p.terms[1];
        QSet<QPair<Id, Id>> out;
        for (auto it = parents.cbegin(); it != parents.cend(); ++it) {
            QList<Id> stack = it.value();
            QSet<Id> seen;
            while (!stack.isEmpty()) {
                const Id a = stack.takeLast();
                if (seen.contains(a))
                    continue;
                seen.insert(a);
                out.insert({a, it.key()});
                stack << parents.value(a);
            }
        }
        return out;
    }

private Q_SLOTS:
    void randomEditsKeepTheClosureExact_data();
    void randomEditsKeepTheClosureExact();
    void bulkLoadBuildsTheClosure();
};

void TestClosure::randomEditsKeepTheClosureExact_data()
{
    QTest::addColumn<quint32>("seed");
    for (quint32 seed : {1u, 2u, 3u, 4u, 5u})
        QTest::newRow(qPrintable(QStringLiteral("seed %1").arg(seed))) << seed;
}

void TestClosure::randomEditsKeepTheClosureExact()
{
    QFETCH(quint32, seed);
    QRandomGenerator rng(seed);
    test::Fixture f;
    QList<Id> terms{RootTermId};
    for (int i = 0; i < 40; ++i) {
        auto e = f.model->createTerm(QStringLiteral("Т-%1").arg(i));
        QVERIFY(e);
        terms << e->id;
    }
    QList<Edit> history;
    int refused = 0;
    for (int step = 0; step < 250; ++step) {
        const Id a = terms[rng.bounded(terms.size())], b = terms[rng.bounded(terms.size())];
        const QList<Id> parents = f.model->superclasses(a);
        Result<Edit> e = (!parents.isEmpty() && rng.bounded(3) == 0)
                             ? f.model->removeSuperclass(a, parents[rng.bounded(parents.size())])
                             : f.model->addSuperclass(a, b);
        if (!e) {
            ++refused; // a cycle, a self-edge or an edge that is already there
            QCOMPARE(stored(*f.db), bruteForce(*f.model));
            continue;
        }
        history << e.value();
        QCOMPARE(stored(*f.db), bruteForce(*f.model));
        if (rng.bounded(5) == 0 && !history.isEmpty()) {
            QVERIFY(f.model->undo(history.takeLast()));
            QCOMPARE(stored(*f.db), bruteForce(*f.model));
        }
    }
    QVERIFY(refused > 0);
    QVERIFY(history.size() > 50);
    while (!history.isEmpty())
        QVERIFY(f.model->undo(history.takeLast()));
    QVERIFY(stored(*f.db).isEmpty());
}

void TestClosure::bulkLoadBuildsTheClosure()
{
    QRandomGenerator rng(7);
    QString text = QStringLiteral("Термы:\n");
    for (int i = 0; i < 300; ++i) {
        text += QStringLiteral("  Т-%1 это ").arg(i);
        QStringList parents{i == 0 ? QStringLiteral("Терм")
                                   : QStringLiteral("Т-%1").arg(rng.bounded(i))};
        if (i > 5 && rng.bounded(4) == 0)
            parents << QStringLiteral("Т-%1").arg(rng.bounded(i));
        parents.removeDuplicates();
        text += parents.join(QStringLiteral(", ")) + QLatin1Char('\n');
    }
    test::Fixture f;
    QVERIFY(f.load(text));
    QCOMPARE(stored(*f.db), bruteForce(*f.model));
    // A second file that adds edges in the middle of the existing DAG.
    QVERIFY(f.load(QStringLiteral("Термы:\n  Т-250 это Т-3\n  Т-100 это Т-2\n")));
    QCOMPARE(stored(*f.db), bruteForce(*f.model));
    // A cycle in a file is refused as a whole.
    const QString before = test::snapshot(*f.db);
    QVERIFY(!f.load(QStringLiteral("Термы:\n  Т-0 это Т-299\n")));
    QCOMPARE(test::snapshot(*f.db), before);
}

QTEST_GUILESS_MAIN(TestClosure)
#include "tst_closure.moc"
