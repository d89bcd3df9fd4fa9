#include "model/model.h"
#include "notation/lexer.h"
#include "notation/loader.h"
#include "notation/parser.h"
#include "notation/printer.h"
#include "store/database.h"
#include "testutil.h"

#include <QDir>
#include <QSqlQuery>
#include <QTest>

using namespace sema;
using namespace sema::notation;

class TestNotation : public QObject
{
    Q_OBJECT

private:
    static QString paper(const char *file)
    {
        return test::sourcePath(QStringLiteral("tests/data/paper/") + QString::fromLatin1(file));
    }
    static QStringList paperExamples()
    {
        QStringList out;
        for (const QString &f : QDir(test::sourcePath(QStringLiteral("tests/data/paper")))
                                    .entryList({QStringLiteral("*.txt")}, QDir::Files, QDir::Name))
            if (f != QLatin1String("vocabulary.txt"))
                out << f;
        return out;
    }
    // Loads files into a fresh model; returns the dump.
    static QString loadAndDump(const QStringList &files, Language lang = Language::Russian);
    static void roundTrip(const QString &dump, Language lang);

private Q_SLOTS:
    void twoTermsOnALineWarn();
    void everyPaperExampleLoadsVerbatim_data();
    void everyPaperExampleLoadsVerbatim();
    void paperRulesReadAsPrinted();
    void paperPlanReadsAsPrinted();
    void classificationExampleGivesThePapersTermTypes();
    void paperExamplesRoundTrip();
    void sampleRoundTrips();
    void englishKeywordsRoundTrip();
    void oddNamesRoundTrip();
    void parseErrorsNameLineAndColumn_data();
    void parseErrorsNameLineAndColumn();
    void loadErrorsLoadNothing();
    void conflictsNameBothPlaces();
    void sameDefinitionIsLeftAlone();
    void factParserPointsAtTheCharacter();
    void planStepsMustCallActionsWithTheirArity();
    void cycleErrorPointsAtTheEdge();
    void descriptionMayComeFromALaterEntry();
    void oldMacLineEndingsAreLineBreaks();
};

QString TestNotation::loadAndDump(const QStringList &files, Language lang)
{
    test::Fixture f;
    for (const QString &file : files) {
        auto r = loadFile(*f.model, file);
        if (!r)
            qWarning("%s", qPrintable(r.error()));
        if (!r)
            return QString();
    }
    return Printer(*f.model, lang).model();
}

void TestNotation::roundTrip(const QString &dump, Language lang)
{
    QVERIFY(!dump.isEmpty());
    test::Fixture f;
    auto doc = parse(dump, QStringLiteral("dump.txt"));
    QVERIFY2(doc, qPrintable(doc.error()));
    auto r = load(*f.model, doc.value());
    QVERIFY2(r, qPrintable(r.error()));
    QVERIFY(r->warnings.isEmpty());
    const QString again = Printer(*f.model, lang).model();
    QCOMPARE(again, dump);
}

// An unquoted name with a space reads as two entries: the parser says so.
void TestNotation::twoTermsOnALineWarn()
{
    auto doc = parse(QString::fromUtf8("Термы:\n  Стул это Терм\n  Стул кухонный это Стул\n"),
                     QStringLiteral("t.txt"));
    QVERIFY2(doc, qPrintable(doc.error()));
    QCOMPARE(doc->warnings.size(), 1);
    QVERIFY2(doc->warnings.first().startsWith(QStringLiteral("t.txt:3:8: ")),
             qPrintable(doc->warnings.first()));
    QVERIFY(doc->warnings.first().contains(QString::fromUtf8("(\"Стул кухонный\")")));
}

void TestNotation::everyPaperExampleLoadsVerbatim_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<bool>("warns");
    for (const QString &f : paperExamples())
        QTest::newRow(qPrintable(f)) << f
                                     << (f == QLatin1String("action_door_to_position.txt") ||
                                         f == QLatin1String("event_chair.txt"));
}

void TestNotation::everyPaperExampleLoadsVerbatim()
{
    QFETCH(QString, file);
    QFETCH(bool, warns);
    test::Fixture f;
    auto vocabulary = loadFile(*f.model, paper("vocabulary.txt"));
    QVERIFY2(vocabulary, qPrintable(vocabulary.error()));
    auto r = loadFile(*f.model, test::sourcePath(QStringLiteral("tests/data/paper/") + file));
    QVERIFY2(r, qPrintable(r.error()));
    // The paper prints two rules with a section left open; they load, with a warning.
    QCOMPARE(!r->warnings.isEmpty(), warns);
    if (warns)
        QVERIFY(r->warnings.first().contains(QStringLiteral("not closed")));
}

void TestNotation::paperRulesReadAsPrinted()
{
    test::Fixture f;
    QVERIFY(loadFile(*f.model, paper("vocabulary.txt")));
    for (const char *file : {"reflex_stop.txt", "event_door_closed.txt",
                             "action_door_to_position.txt", "inheritance_props.txt"})
        QVERIFY(loadFile(*f.model, paper(file)));
    const Model &m = *f.model;
    const Rule stop = *m.rule(*m.ruleId(QStringLiteral("Остановка-из-за-близости-препятствия")));
    QCOMPARE(stop.typeId, int(RuleType::Action));
    QCOMPARE(stop.params.size(), 2);
    QCOMPARE(stop.params[0].varName, QStringLiteral("?х")); // Cyrillic х, as printed
    QVERIFY(stop.params[1].isConstant());
    QCOMPARE(m.termName(stop.params[1].typeTermId), QStringLiteral("Мин-Дист"));
    QCOMPARE(stop.section(Section::Precondition).size(), 2);
    const Arg constant = stop.section(Section::Precondition)[1].args[1];
    QVERIFY(!constant.isVar);
    QCOMPARE(m.termName(constant.termId), QStringLiteral("Мин-Дист"));
    QVERIFY(stop.section(Section::EffectAdd).isEmpty());
    QVERIFY(stop.section(Section::EffectDel).isEmpty());

    const Rule closed = *m.rule(*m.ruleId(QStringLiteral("Дверь_закрылась")));
    QCOMPARE(closed.typeId, int(RuleType::Event));
    QCOMPARE(closed.params.size(), 1); // "(Параметры: Дверь-Х,)": the trailing comma adds nothing
    QVERIFY(closed.params[0].isConstant());
    QCOMPARE(m.predicate(closed.section(Section::EffectAdd)[0].predicateId)->name,
             QStringLiteral("НАХОДИТСЯ-В-СОСТОЯНИИ_"));
    QCOMPARE(m.termName(closed.section(Section::EffectDel)[0].args[1].termId),
             QStringLiteral("Открота"));

    const Rule move = *m.rule(*m.ruleId(QStringLiteral("Движение-в_от-двери_до-позиции_объекта_")));
    QCOMPARE(move.params.size(), 4);
    QCOMPARE(move.section(Section::Precondition).size(), 4);
    QCOMPARE(move.section(Section::EffectAdd).size(), 1);
    QCOMPARE(move.section(Section::EffectDel).size(), 1);
    const Arg r = move.section(Section::EffectAdd)[0].args[0];
    QVERIFY(r.isVar);
    QCOMPARE(r.varName, QStringLiteral("?r"));
    QCOMPARE(m.termName(r.termId), QStringLiteral("Объект"));

    const Rule inherit = *m.rule(*m.ruleId(QStringLiteral("Наследование-свойств")));
    QCOMPARE(inherit.typeId, int(RuleType::Logic));
    QCOMPARE(inherit.params.size(), 4);
    QCOMPARE(inherit.section(Section::Precondition).size(), 3);
}

void TestNotation::paperPlanReadsAsPrinted()
{
    test::Fixture f;
    QVERIFY(loadFile(*f.model, paper("vocabulary.txt")));
    QVERIFY(loadFile(*f.model, paper("plan_room_a_to_b.txt")));
    const Model &m = *f.model;
    const Script plan = *m.script(*m.scriptId(QStringLiteral("Движение-из-Комната-А-в-Комната-В")));
    QCOMPARE(plan.precondition.size(), 4);
    QVERIFY(plan.precondition[3].control);
    QVERIFY(!plan.precondition[0].control);
    QCOMPARE(plan.steps.size(), 3);
    QCOMPARE(m.rule(plan.steps[0].ruleOrScriptId)->name, QStringLiteral("Движение-РБ-в_от_до_"));
    QCOMPARE(plan.steps[0].terms.size(), 3);
    QCOMPARE(m.termName(plan.steps[0].terms[2]), QStringLiteral("Дверь-Х"));
    QCOMPARE(plan.steps[0].facts.size(), 3);
    QVERIFY(plan.steps[0].facts[2].control);
    QCOMPARE(plan.steps[1].facts.size(), 2);
    QVERIFY(!plan.steps[1].facts[0].control);
    QVERIFY(plan.steps[2].isScript);
    QCOMPARE(m.script(plan.steps[2].ruleOrScriptId)->name,
             QStringLiteral("Движение-в-Комната-В-до-Объект-Z"));
    // The control fact of the precondition and of step 1 is one prop.
    QCOMPARE(plan.precondition[3].propId, plan.steps[0].facts[2].propId);
}

void TestNotation::classificationExampleGivesThePapersTermTypes()
{
    test::Fixture f;
    QVERIFY(loadFile(*f.model, paper("classification.txt")));
    const Model &m = *f.model;
    const Id furniture = *m.termId(QStringLiteral("Мебель")),
             wardrobe = *m.termId(QStringLiteral("Шкаф")),
             clothes = *m.termId(QStringLiteral("Шкаф-Платяной"));
    QSet<QPair<Id, Id>> rows;
    QSqlQuery q(f.db->sql());
    q.exec(QStringLiteral("SELECT TermTypeID, TermID FROM TermTypes WHERE TermTypeID <> 1"));
    while (q.next())
        rows.insert({q.value(0).toLongLong(), q.value(1).toLongLong()});
    // Exactly the paper's three rows (besides those of the root Терм).
    const QSet<QPair<Id, Id>> expected{
        {furniture, wardrobe}, {furniture, clothes}, {wardrobe, clothes}};
    QCOMPARE(rows, expected);
    QVERIFY(m.fits(clothes, RootTermId));
}

void TestNotation::paperExamplesRoundTrip()
{
    QStringList files{paper("vocabulary.txt")};
    for (const QString &f : paperExamples())
        files << test::sourcePath(QStringLiteral("tests/data/paper/") + f);
    roundTrip(loadAndDump(files), Language::Russian);
}

void TestNotation::sampleRoundTrips()
{
    const QString dump = loadAndDump({test::sourcePath(QStringLiteral("samples/apartment.txt"))});
    roundTrip(dump, Language::Russian);
    QVERIFY(dump.contains(QStringLiteral("Группа: Стационарная-модель")));
}

void TestNotation::englishKeywordsRoundTrip()
{
    const QString sample = test::sourcePath(QStringLiteral("samples/apartment.txt"));
    const QString english = loadAndDump({sample}, Language::English);
    QVERIFY(english.contains(QStringLiteral("Action: ")));
    QVERIFY(english.contains(QStringLiteral("  Classification ЭТО(Терм, Терм)")));
    QVERIFY(!english.contains(QStringLiteral("Действие: ")));
    roundTrip(english, Language::English);
    // The same model, whichever keywords it was written with.
    test::Fixture f;
    QVERIFY(f.load(english));
    QCOMPARE(Printer(*f.model).model(), loadAndDump({sample}));
}

void TestNotation::oddNamesRoundTrip()
{
    const QString text = QStringLiteral(R"NOTATION(Предикаты:
  Свойство "ИМЕЕТ ЦВЕТ"(Терм, "это") "описание с \"кавычками\""
Термы:
  "это" это Терм
  "Стол (старый)" это Терм "строка 1\nстрока 2"
  "?x" это Терм
  "#1" это Терм
  "a,b:c" это Терм
  "*" это Терм
  _ИМЕЕТ_=_ это Терм
  "');" это Терм
Группа: "Утро, рабочий день"
  "ИМЕЕТ ЦВЕТ"("Стол (старый)", "это") : 5
  "ИМЕЕТ ЦВЕТ"("?x", "это")
)NOTATION");
    test::Fixture f;
    QVERIFY(f.load(text));
    QVERIFY(f.model->termId(QStringLiteral("Стол (старый)")));
    QCOMPARE(f.model->term(*f.model->termId(QStringLiteral("Стол (старый)")))->desc,
             QStringLiteral("строка 1\nстрока 2"));
    QVERIFY(f.model->termId(QStringLiteral("');")));
    roundTrip(Printer(*f.model).model(), Language::Russian);
}

void TestNotation::parseErrorsNameLineAndColumn_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("expected");
    QTest::newRow("no header") << QStringLiteral("Стол\n")
                               << QStringLiteral(
                                      "bad.txt:1:1: found 'Стол', expected a section header");
    QTest::newRow("unknown header")
        << QStringLiteral("Термы: А\nМебел: Б\n")
        << QStringLiteral("bad.txt:2:1: found 'Мебел', expected a section header");
    QTest::newRow("unclosed fact")
        << QStringLiteral("Группа: Г\n  _НАХОДИТСЯ-В_(Стол, Кабинет\nГруппа: Д\n")
        << QStringLiteral(
               "bad.txt:3:1: found 'Группа', expected ',' or ')' in the terms of _НАХОДИТСЯ-В_");
    QTest::newRow("validity range")
        << QStringLiteral("Группа: Г\n  Ф(А) : 120\n")
        << QStringLiteral("bad.txt:2:10: found '120', expected a validity 0..100");
    QTest::newRow("string") << QStringLiteral("Термы:\n  А \"нет конца\n")
                            << QStringLiteral("bad.txt:2:5: unterminated string");
    QTest::newRow("rule section") << QStringLiteral("Действие: Д\n(Условие: Ф(А))\n")
                                  << QStringLiteral(
                                         "bad.txt:2:2: found 'Условие', expected a rule section");
    QTest::newRow("parameter")
        << QStringLiteral("Логика: Л\n(Параметры: ?x)\n")
        << QStringLiteral("bad.txt:2:13: found '?x', expected the parameter's type before ?x");
    QTest::newRow("task") << QStringLiteral("Задача: З\n(Ожидание: может-быть)\n")
                          << QStringLiteral(
                                 "bad.txt:2:12: found 'может-быть', expected план or нет-плана");
}

void TestNotation::parseErrorsNameLineAndColumn()
{
    QFETCH(QString, text);
    QFETCH(QString, expected);
    auto doc = parse(text, QStringLiteral("bad.txt"));
    QVERIFY(!doc);
    QVERIFY2(doc.error().startsWith(expected), qPrintable(doc.error()));
}

void TestNotation::loadErrorsLoadNothing()
{
    test::Fixture f;
    const QString before = test::snapshot(*f.db);
    // Everything before the last line is fine; the last names a term that does not exist.
    auto doc = parse(
        QStringLiteral("Предикаты:\n  Позиция П(Терм, Терм)\nТермы:\n  А это Терм\n  Б это Терм\n"
                       "Группа: Г\n  П(А, Б)\n  П(А, Бэ)\n"),
        QStringLiteral("late.txt"));
    QVERIFY(doc);
    auto r = load(*f.model, doc.value());
    QVERIFY(!r);
    QCOMPARE(r.error(), QStringLiteral("late.txt:8:8: unknown term 'Бэ' (expected a term defined "
                                       "in the model or in this file)"));
    QCOMPARE(test::snapshot(*f.db), before);
}

void TestNotation::conflictsNameBothPlaces()
{
    test::Fixture f;
    QVERIFY(f.load(QStringLiteral("Термы:\n  Стол это Терм \"письменный\"\n")));
    auto doc = parse(QStringLiteral("Термы:\n  Стол \"обеденный\"\n"), QStringLiteral("b.txt"));
    auto r = load(*f.model, doc.value());
    QVERIFY(!r);
    QVERIFY2(r.error().startsWith(
                 QStringLiteral("b.txt:2:3: term 'Стол' is already defined differently")),
             qPrintable(r.error()));
    QVERIFY2(r.error().contains(f.path), qPrintable(r.error()));
    auto twice =
        parse(QStringLiteral("Логика: Л\n(Параметры: Терм ?x)\nЛогика: Л\n(Параметры: Терм ?y)\n"),
              QStringLiteral("c.txt"));
    auto r2 = load(*f.model, twice.value());
    QVERIFY(!r2);
    QVERIFY2(
        r2.error().contains(QStringLiteral("c.txt:3:9: rule 'Л' is defined differently at line 1")),
        qPrintable(r2.error()));
    auto validity = parse(QStringLiteral("Группа: Г\n  Стол это Терм : 50\n  Стол это Терм : 60\n"),
                          QStringLiteral("d.txt"));
    auto r3 = load(*f.model, validity.value());
    QVERIFY(!r3);
    QVERIFY2(r3.error().contains(QStringLiteral("d.txt:3:3")) &&
                 r3.error().contains(QStringLiteral("line 2")),
             qPrintable(r3.error()));
}

void TestNotation::sameDefinitionIsLeftAlone()
{
    test::Fixture f;
    const QString sample =
        test::readText(test::sourcePath(QStringLiteral("samples/apartment.txt")));
    QVERIFY(f.load(sample));
    const QString before = test::snapshot(*f.db);
    auto doc = parse(sample, QStringLiteral("apartment.txt"));
    auto r = load(*f.model, doc.value());
    QVERIFY2(r, qPrintable(r.error()));
    QCOMPARE(r->terms + r->props + r->rules + r->scripts + r->memberships, 0);
    QCOMPARE(test::snapshot(*f.db), before);
}

void TestNotation::factParserPointsAtTheCharacter()
{
    auto ok = parseFact(QStringLiteral("РБ-НАХОДИТСЯ-НА_(Позиция-Кухня)"));
    QVERIFY(ok);
    QCOMPARE(ok->predicate.text, QStringLiteral("РБ-НАХОДИТСЯ-НА_"));
    QCOMPARE(ok->terms.size(), 1);
    auto bad = parseFact(QStringLiteral("РБ-НАХОДИТСЯ-НА_(Позиция-Кухня"));
    QVERIFY(!bad);
    QVERIFY2(bad.error().contains(QStringLiteral(":1:31:")), qPrintable(bad.error()));
}

namespace {

QString loadError(test::Fixture &f, const QString &text)
{
    auto doc = parse(text, QStringLiteral("t.txt"));
    if (!doc)
        return doc.error();
    auto r = load(*f.model, doc.value());
    return r ? QString() : r.error();
}

} // namespace

void TestNotation::planStepsMustCallActionsWithTheirArity()
{
    test::Fixture f;
    QVERIFY(f.load(QStringLiteral("Термы:\n  Дверь это Терм\n  Д1 это Дверь\n"
                                  "Действие: Открыть (Параметры: Дверь ?д)\n"
                                  "Событие: Закрылась (Параметры: Дверь ?д)\n")));
    QCOMPARE(loadError(f, QStringLiteral("План: П\n(1: Открыть(Д1, Д1))\n")),
             QStringLiteral("t.txt:2:5: Открыть takes 1 term(s) (its parameters), found 2"));
    QCOMPARE(
        loadError(f, QStringLiteral("План: П\n(1: Закрылась(Д1))\n")),
        QStringLiteral("t.txt:2:5: 'Закрылась' is not an Action rule (a plan step is an action "
                       "or a sub-plan)"));
    QCOMPARE(loadError(f, QStringLiteral("План: П\n(1: Открыть(Д1))\n")), QString());
}

void TestNotation::cycleErrorPointsAtTheEdge()
{
    test::Fixture f;
    const QString e = loadError(f, QStringLiteral("Термы:\n  А это Терм\n  Б это А\n  В это Б\n"
                                                  "Группа: Г\n  А это В\n"));
    QVERIFY2(e.startsWith(QStringLiteral("t.txt:")), qPrintable(e));
    QVERIFY2(e.contains(QStringLiteral("classification cycle")), qPrintable(e));
    QVERIFY2(e.contains(QStringLiteral("t.txt:6:3")) || e.contains(QStringLiteral("t.txt:3:")) ||
                 e.contains(QStringLiteral("t.txt:4:")),
             qPrintable(e));
}

void TestNotation::descriptionMayComeFromALaterEntry()
{
    test::Fixture f;
    QVERIFY(f.load(QStringLiteral("Термы:\n  Стол это Терм\n  Стол \"Письменный\"\n"
                                  "Группа: Г\nГруппа: Г \"Утро\"\n")));
    QCOMPARE(f.model->term(*f.model->termId(QStringLiteral("Стол")))->desc,
             QStringLiteral("Письменный"));
    QCOMPARE(f.model->group(*f.model->groupId(QStringLiteral("Г")))->desc, QStringLiteral("Утро"));
    test::Fixture g;
    const QString e = loadError(g, QStringLiteral("Термы:\n  Стол \"А\"\n  Стол \"Б\"\n"));
    QCOMPARE(e, QStringLiteral("t.txt:3:3: term 'Стол' is described differently at line 2"));
}

void TestNotation::oldMacLineEndingsAreLineBreaks()
{
    test::Fixture f;
    QVERIFY(f.load(QStringLiteral("# комментарий\rТермы:\r  Стол это Терм\r")));
    QVERIFY(f.model->termId(QStringLiteral("Стол")));
    auto doc = parse(QStringLiteral("Термы:\r  Стол\rМебел: Б\r"), QStringLiteral("cr.txt"));
    QVERIFY(!doc);
    QVERIFY2(doc.error().startsWith(QStringLiteral("cr.txt:3:1:")), qPrintable(doc.error()));
}

QTEST_GUILESS_MAIN(TestNotation)
#include "tst_notation.moc"
