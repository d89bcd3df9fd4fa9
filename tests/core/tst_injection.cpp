// Injection-proof (issue 8, item 4): names and descriptions that are SQL,
// quotes, markup, backslashes and line breaks go into every kind of element
// through the model's edits, and come back exactly — from the database, from
// the notation (dump, then load into a new model), from the robot export and
// from the DOT text. Nothing of them is ever run.
#include "export/dot.h"
#include "export/robotexport.h"
#include "model/model.h"
#include "notation/loader.h"
#include "notation/parser.h"
#include "notation/printer.h"
#include "store/database.h"
#include "testutil.h"

#include <QSqlQuery>
#include <QTest>

using namespace sema;

namespace {

QString L(const char *s)
{
    return QString::fromUtf8(s);
}

// Each is a valid name (no line break); descriptions get a line break too.
const QStringList hostile = {
    L("'); DROP TABLE Terms;--"),
    L("Robert'); DELETE FROM Props; --"),
    L("\"кавычки\""),
    L("<b>жирный</b> & <script>"),
    L("обратная\\косая"),
    L("пробелы и (скобки), запятые"),
    L("%1 %n {0} $x `cmd` $(rm -rf /)"),
    L("--"),
    L("*"),
    L("Терм"),
};

int count(const Database &db, const char *table)
{
    QSqlQuery q(db.sql());
    q.exec(QStringLiteral("SELECT COUNT(*) FROM %1").arg(QString::fromLatin1(table)));
    return q.next() ? q.value(0).toInt() : -1;
}

} // namespace

class TestInjection : public QObject
{
    Q_OBJECT

private:
    // Terms, a predicate, a group with a prop, named and described with text that
    // would be SQL, markup or a format string if anything ever took it as such.
    static bool build(Model &m, QStringList &problems)
    {
        auto ok = [&](const Result<Edit> &e) {
            if (!e)
                problems << e.error();
            return e.ok();
        };
        const Id root = *m.termId(L("Терм"));
        QList<Id> terms;
        for (qsizetype i = 0; i < hostile.size(); ++i) {
            const QString name = i == hostile.size() - 1 ? hostile[i] + L("-2") : hostile[i];
            const Result<Edit> e = m.createTerm(name, hostile[i] + L("\nвторая строка \"'"));
            if (!ok(e))
                return false;
            terms << e->id;
            if (!ok(m.addSuperclass(e->id, root)))
                return false;
        }
        Predicate p;
        p.name = L("_'); DROP TABLE Props;--_");
        p.desc = L("<i>описание</i>\n\"'");
        p.slots = {root, root};
        const Result<Edit> pred = m.createPredicate(p);
        if (!ok(pred))
            return false;
        const Result<Edit> group = m.createGroup(L("\"; DROP TABLE Groups; --"), L("<b>\\n</b>"));
        if (!ok(group))
            return false;
        for (qsizetype i = 0; i + 1 < terms.size(); ++i) {
            const Result<Edit> prop = m.createProp(pred->id, {terms[i], terms[i + 1]});
            if (!ok(prop) || !ok(m.setValidity(group->id, prop->id, 70)))
                return false;
        }
        return true;
    }

    // Every hostile name is there exactly once, with its description.
    static void verify(const Model &m)
    {
        for (qsizetype i = 0; i < hostile.size(); ++i) {
            const QString name = i == hostile.size() - 1 ? hostile[i] + L("-2") : hostile[i];
            const std::optional<Id> id = m.termId(name);
            QVERIFY2(id, qPrintable(name));
            QCOMPARE(m.term(*id)->desc, hostile[i] + L("\nвторая строка \"'"));
        }
        const std::optional<Id> pred = m.predicateId(L("_'); DROP TABLE Props;--_"));
        QVERIFY(pred);
        QCOMPARE(m.predicate(*pred)->desc, L("<i>описание</i>\n\"'"));
        const std::optional<Id> group = m.groupId(L("\"; DROP TABLE Groups; --"));
        QVERIFY(group);
        QCOMPARE(m.group(*group)->desc, L("<b>\\n</b>"));
        QCOMPARE(int(m.memberships(*group).size()), int(hostile.size()) - 1);
        QCOMPARE(int(m.propsOfPredicate(*pred).size()), int(hostile.size()) - 1);
    }

private Q_SLOTS:
    void namesRoundTripThroughTheDatabase();
    void namesRoundTripThroughTheNotation();
    void namesRoundTripThroughTheRobotExport();
    void dotEscapesEveryName();
};

void TestInjection::namesRoundTripThroughTheDatabase()
{
    test::Fixture f;
    const int groups = count(*f.db, "Groups");
    QStringList problems;
    QVERIFY2(build(*f.model, problems), qPrintable(problems.join(L("; "))));
    verify(*f.model);
    // The tables are all there, with the rows the edits made.
    QVERIFY(count(*f.db, "Terms") >= int(hostile.size()));
    QVERIFY(count(*f.db, "Props") >= 2 * (int(hostile.size()) - 1));
    QCOMPARE(count(*f.db, "Groups"), groups + 1);
    // And again from the file, through a new connection.
    Result<std::unique_ptr<Database>> again = Database::open(f.path, Database::Mode::ReadOnly);
    QVERIFY2(again, qPrintable(again.error()));
    verify(Model(*again.value()));
}

void TestInjection::namesRoundTripThroughTheNotation()
{
    test::Fixture f;
    QStringList problems;
    QVERIFY2(build(*f.model, problems), qPrintable(problems.join(L("; "))));
    for (const notation::Language lang :
         {notation::Language::Russian, notation::Language::English}) {
        const QString text = notation::Printer(*f.model, lang).model();
        Result<notation::Document> doc = notation::parse(text, L("dump.txt"));
        QVERIFY2(doc, qPrintable(doc ? QString() : doc.error()));
        test::Fixture g;
        Result<notation::LoadReport> loaded = notation::load(*g.model, *doc);
        QVERIFY2(loaded, qPrintable(loaded ? QString() : loaded.error()));
        verify(*g.model);
        // The same text again: a fixed point.
        QCOMPARE(notation::Printer(*g.model, lang).model(), text);
    }
}

void TestInjection::namesRoundTripThroughTheRobotExport()
{
    test::Fixture f;
    QStringList problems;
    QVERIFY2(build(*f.model, problems), qPrintable(problems.join(L("; "))));
    const QString robot = f.dir.filePath(L("робот.db"));
    Result<RobotExportReport> r = exportRobotDatabase(*f.model, robot, L("t"));
    QVERIFY2(r, qPrintable(r ? QString() : r.error()));
    Result<std::unique_ptr<Database>> db = Database::open(robot, Database::Mode::ReadOnly);
    QVERIFY2(db, qPrintable(db ? QString() : db.error()));
    const Model exported(*db.value());
    for (qsizetype i = 0; i + 1 < hostile.size(); ++i)
        QVERIFY2(exported.termId(hostile[i]), qPrintable(hostile[i]));
    QVERIFY(exported.predicateId(L("_'); DROP TABLE Props;--_")));
}

void TestInjection::dotEscapesEveryName()
{
    // A DOT string holds the text and nothing else: parsing it back gives the text.
    for (const QString &h : hostile) {
        const QString withBreak = h + L("\nстрока");
        const QByteArray quoted = dotString(withBreak);
        QVERIFY(quoted.startsWith('"') && quoted.endsWith('"'));
        // Unescape as Graphviz does: \" is ", \\ is \, \n a line break.
        QString back;
        const QString inner = QString::fromUtf8(quoted.mid(1, quoted.size() - 2));
        for (qsizetype k = 0; k < inner.size(); ++k) {
            if (inner[k] == QLatin1Char('\\') && k + 1 < inner.size()) {
                const QChar c = inner[++k];
                back += c == QLatin1Char('n') ? QLatin1Char('\n') : c;
            } else {
                QVERIFY2(inner[k] != QLatin1Char('"'), qPrintable(inner)); // no bare quote
                back += inner[k];
            }
        }
        QCOMPARE(back, withBreak);
        // A label also keeps '&' from being read as an entity.
        QVERIFY(!dotLabel(h).contains("&") || dotLabel(h).contains("&amp;"));
    }
}

QTEST_GUILESS_MAIN(TestInjection)
#include "tst_injection.moc"
