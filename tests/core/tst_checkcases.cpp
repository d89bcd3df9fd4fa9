// `sema-cli check` finds each check of docs/checks.md (data-driven).
//
// tests/data/checks/base.sql is a valid model in the paper's schema, written as
// another tool would write it (no keys, no constraints, IDs of its own). Each
// case of tests/data/checks/cases.txt applies SQL to a fresh copy of it, so
// that exactly one rule breaks; `check --json` must then report exactly the
// diagnostics the case lists — as a set of (check id, element kind, element
// id) — with the severities of docs/checks.md, the exit code those imply, and
// the file left byte for byte as it was.
#include "testutil.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QSet>
#include <QTest>

#include <sqlite3.h>

using namespace sema;

namespace {

struct Case
{
    QString name;     // "term.duplicate-name", "term.stale-closure/extra", "ok/…"
    QString title;    // what the case does
    int line = 0;     // where it starts in cases.txt
    QStringList sql;  // run after base.sql
    QStringList want; // "check kind id", sorted
    bool clean = false;
};

QString casesPath()
{
    return test::sourcePath(QStringLiteral("tests/data/checks/cases.txt"));
}

QString basePath()
{
    return test::sourcePath(QStringLiteral("tests/data/checks/base.sql"));
}

// The format is described at the top of cases.txt.
QList<Case> readCases(QString *error)
{
    QList<Case> out;
    const QStringList lines = test::readText(casesPath()).split(QLatin1Char('\n'));
    for (int i = 0; i < lines.size(); ++i) {
        const QString &line = lines[i];
        const QString where = QStringLiteral("cases.txt:%1: ").arg(i + 1);
        if (line.startsWith(QLatin1String("== "))) {
            const QString head = line.mid(3);
            const qsizetype colon = head.indexOf(QLatin1Char(':'));
            Case c;
            c.name = (colon < 0 ? head : head.left(colon)).trimmed();
            c.title = colon < 0 ? QString() : head.mid(colon + 1).trimmed();
            c.line = i + 1;
            for (const Case &o : std::as_const(out))
                if (o.name == c.name) {
                    *error =
                        where +
                        QStringLiteral("case %1 is already at line %2").arg(c.name).arg(o.line);
                    return {};
                }
            out << c;
            continue;
        }
        if (line.startsWith(QLatin1Char('#')) || line.trimmed().isEmpty())
            continue;
        if (out.isEmpty()) {
            *error = where + QStringLiteral("text before the first case");
            return {};
        }
        Case &c = out.last();
        if (line.startsWith(QLatin1String("expect "))) {
            const QStringList f = line.simplified().split(QLatin1Char(' '));
            bool numeric = false;
            if (f.size() == 4)
                f[3].toLongLong(&numeric);
            if (!numeric) {
                *error = where + QStringLiteral("expected `expect CHECK KIND ID`");
                return {};
            }
            c.want << f.mid(1).join(QLatin1Char(' '));
        } else if (line.trimmed() == QLatin1String("clean")) {
            c.clean = true;
        } else {
            c.sql << line;
        }
    }
    for (Case &c : out) {
        const QString where = QStringLiteral("cases.txt:%1: case %2: ").arg(c.line).arg(c.name);
        if (c.sql.isEmpty())
            *error = where + QStringLiteral("no SQL");
        else if (c.clean == !c.want.isEmpty())
            *error = where + QStringLiteral("needs either expect lines or `clean`");
        if (!error->isEmpty())
            return {};
        c.want.sort();
        c.want.removeDuplicates();
    }
    return out;
}

// check id -> "error" | "warning", from the tables of docs/checks.md.
QHash<QString, QString> documentedChecks()
{
    QHash<QString, QString> out;
    static const QRegularExpression row(
        QStringLiteral("^\\| `([a-z-]+\\.[a-z-]+)` \\| (error|warning) \\|"),
        QRegularExpression::MultilineOption);
    const QString doc = test::readText(test::sourcePath(QStringLiteral("docs/checks.md")));
    for (auto it = row.globalMatch(doc); it.hasNext();) {
        const auto m = it.next();
        out.insert(m.captured(1), m.captured(2));
    }
    return out;
}

QString exec(sqlite3 *h, const QString &sql)
{
    char *message = nullptr;
    if (sqlite3_exec(h, sql.toUtf8().constData(), nullptr, nullptr, &message) == SQLITE_OK)
        return {};
    const QString text = QString::fromUtf8(message ? message : sqlite3_errmsg(h));
    sqlite3_free(message);
    return text;
}

// The paper's schema, base.sql, then the case's SQL, into a new file; an empty string when it
// worked.
QString buildModel(const QString &path, const QString &caseSql)
{
    sqlite3 *h = nullptr;
    if (sqlite3_open(QFile::encodeName(path).constData(), &h) != SQLITE_OK) {
        sqlite3_close(h);
        return QStringLiteral("cannot create ") + path;
    }
    QString failure =
        exec(h, test::readText(test::sourcePath(QStringLiteral("tests/data/paper-schema.sql"))));
    if (!failure.isEmpty())
        failure.prepend(QStringLiteral("paper-schema.sql: "));
    else if (failure = exec(h, test::readText(basePath())); !failure.isEmpty())
        failure.prepend(QStringLiteral("base.sql: "));
    else if (failure = exec(h, caseSql); !failure.isEmpty())
        failure.prepend(QStringLiteral("the case's SQL: "));
    sqlite3_close(h);
    return failure;
}

QString describe(const QStringList &list)
{
    return list.isEmpty() ? QStringLiteral("(none)") : list.join(QStringLiteral("; "));
}

} // namespace

class TestCheckCases : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QList<Case> m_cases;
    QHash<QString, QString> m_severity;

    const Case *find(const QString &name) const
    {
        for (const Case &c : m_cases)
            if (c.name == name)
                return &c;
        return nullptr;
    }

private Q_SLOTS:
    void initTestCase();
    void everyCheckHasACase();
    void checkFindsTheBrokenRule_data();
    void checkFindsTheBrokenRule();
    void textOutputNamesSeverityCheckAndElement();
};

void TestCheckCases::initTestCase()
{
    QVERIFY(m_dir.isValid());
    QString error;
    m_cases = readCases(&error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    QVERIFY(!m_cases.isEmpty());
    m_severity = documentedChecks();
    QVERIFY2(m_severity.size() > 50, "docs/checks.md: the check tables were not found");
}

// Every check id of docs/checks.md is expected by at least one case, and every
// expected id is documented.
void TestCheckCases::everyCheckHasACase()
{
    QSet<QString> expected;
    for (const Case &c : std::as_const(m_cases)) {
        for (const QString &w : c.want) {
            const QString id = w.section(QLatin1Char(' '), 0, 0);
            QVERIFY2(m_severity.contains(id),
                     qPrintable(QStringLiteral("cases.txt:%1: %2 is not in docs/checks.md")
                                    .arg(c.line)
                                    .arg(id)));
            expected << id;
        }
        if (!c.name.startsWith(QLatin1String("ok/")))
            QVERIFY2(
                c.want.join(QLatin1Char('\n')).contains(c.name.section(QLatin1Char('/'), 0, 0)),
                qPrintable(QStringLiteral("cases.txt:%1: case %2 does not expect its own check")
                               .arg(c.line)
                               .arg(c.name)));
    }
    QStringList missing;
    for (auto it = m_severity.cbegin(); it != m_severity.cend(); ++it)
        if (!expected.contains(it.key()))
            missing << it.key();
    missing.sort();
    QVERIFY2(missing.isEmpty(), qPrintable(QStringLiteral("checks without a case: ") +
                                           missing.join(QLatin1String(", "))));
}

void TestCheckCases::checkFindsTheBrokenRule_data()
{
    QTest::addColumn<QString>("sql");
    QTest::addColumn<QStringList>("want");
    QTest::addColumn<int>("line");
    QTest::newRow("base") << QString() << QStringList() << 0;
    for (const Case &c : std::as_const(m_cases))
        QTest::newRow(qPrintable(c.name)) << c.sql.join(QLatin1Char('\n')) << c.want << c.line;
}

void TestCheckCases::checkFindsTheBrokenRule()
{
    QFETCH(QString, sql);
    QFETCH(QStringList, want);
    QFETCH(int, line);
    // A Cyrillic file name, as a knowledge engineer would name a model.
    const QString dir = m_dir.filePath(QString::number(line));
    QVERIFY(QDir().mkpath(dir));
    const QString path = dir + QStringLiteral("/модель квартиры.db");
    const QString built = buildModel(path, sql);
    QVERIFY2(built.isEmpty(), qPrintable(QStringLiteral("cases.txt:%1: %2").arg(line).arg(built)));
    const QByteArray before = test::readBytes(path);
    QVERIFY(!before.isEmpty());

    QString out, err;
    const int code =
        test::runCli({QStringLiteral("check"), path, QStringLiteral("--json")}, &out, &err);
    QCOMPARE(test::readBytes(path), before); // check never modifies the file
    QVERIFY2(code == 0 || code == 1,
             qPrintable(QStringLiteral("exit %1; stderr: %2").arg(code).arg(err)));

    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(out.toUtf8(), &parseError);
    QVERIFY2(
        parseError.error == QJsonParseError::NoError && doc.isObject(),
        qPrintable(
            QStringLiteral("not one JSON document (%1): %2").arg(parseError.errorString(), out)));
    const QJsonObject root = doc.object();
    QVERIFY2(root.value(QLatin1String("diagnostics")).isArray(), qPrintable(out));

    QSet<QString> gotSet;
    QStringList details; // every diagnostic as reported, for the failure message
    int errors = 0, warnings = 0;
    for (const QJsonValue &v : root.value(QLatin1String("diagnostics")).toArray()) {
        const QJsonObject d = v.toObject();
        const QString check = d.value(QLatin1String("check")).toString();
        const QString severity = d.value(QLatin1String("severity")).toString();
        const QJsonObject element = d.value(QLatin1String("element")).toObject();
        const QString kind = element.value(QLatin1String("kind")).toString();
        const qint64 id = element.value(QLatin1String("id")).toInteger(0);
        const QString key = QStringLiteral("%1 %2 %3").arg(check, kind).arg(id);
        gotSet << key;
        details << QStringLiteral("%1 [%2, %3] %4")
                       .arg(key, severity, d.value(QLatin1String("field")).toString(),
                            d.value(QLatin1String("message")).toString());
        QVERIFY2(m_severity.value(check) == severity,
                 qPrintable(QStringLiteral("%1 is reported as %2; docs/checks.md says %3")
                                .arg(check, severity,
                                     m_severity.value(check, QStringLiteral("nothing")))));
        QVERIFY2(!d.value(QLatin1String("message")).toString().isEmpty(), qPrintable(key));
        (severity == QLatin1String("error") ? errors : warnings) += 1;
    }
    QStringList got(gotSet.cbegin(), gotSet.cend());
    got.sort();

    QStringList missing, extra;
    for (const QString &w : std::as_const(want))
        if (!gotSet.contains(w))
            missing << w;
    for (const QString &g : std::as_const(got))
        if (!want.contains(g))
            extra << g;
    QVERIFY2(
        missing.isEmpty() && extra.isEmpty(),
        qPrintable(QStringLiteral("cases.txt:%1\n  missing: %2\n  extra:   %3\n  reported:\n    %4")
                       .arg(line)
                       .arg(describe(missing), describe(extra),
                            details.isEmpty() ? QStringLiteral("(nothing)")
                                              : details.join(QStringLiteral("\n    ")))));

    QCOMPARE(root.value(QLatin1String("errors")).toInt(-1), errors);
    QCOMPARE(root.value(QLatin1String("warnings")).toInt(-1), warnings);
    bool anError = false;
    for (const QString &w : std::as_const(want))
        anError = anError ||
                  m_severity.value(w.section(QLatin1Char(' '), 0, 0)) == QLatin1String("error");
    QCOMPARE(code, anError ? 1 : 0);
}

// Without --json: one line per diagnostic with its severity, check id and
// element, then a summary line.
void TestCheckCases::textOutputNamesSeverityCheckAndElement()
{
    const Case *dup = find(QStringLiteral("term.duplicate-name"));
    const Case *naming = find(QStringLiteral("term.naming"));
    QVERIFY(dup && naming);
    const QString path = m_dir.filePath(QStringLiteral("текст.db"));
    // Two broken rules at once: an error on terms 16 and 17, a warning on 13.
    const QString built = buildModel(path, dup->sql.join(QLatin1Char('\n')) + QLatin1Char('\n') +
                                               naming->sql.join(QLatin1Char('\n')));
    QVERIFY2(built.isEmpty(), qPrintable(built));
    const QByteArray before = test::readBytes(path);
    QString out, err;
    QCOMPARE(test::runCli({QStringLiteral("check"), path}, &out, &err), 1);
    QCOMPARE(test::readBytes(path), before);
    QStringList lines = out.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    QVERIFY2(lines.size() >= 4, qPrintable(out));
    auto lineWith = [&](const QString &severity, const QString &check, const QString &id,
                        const QString &name) {
        static const QRegularExpression word(QStringLiteral("\\s+"));
        for (const QString &l : std::as_const(lines)) {
            const QStringList w = l.split(word, Qt::SkipEmptyParts);
            if (w.value(0) == severity && w.value(1) == check && l.contains(name) &&
                QRegularExpression(QStringLiteral("\\b%1\\b").arg(id)).match(l).hasMatch())
                return true;
        }
        return false;
    };
    QVERIFY2(lineWith(QStringLiteral("error"), QStringLiteral("term.duplicate-name"),
                      QStringLiteral("16"), QStringLiteral("Стул-1")),
             qPrintable(out));
    QVERIFY2(lineWith(QStringLiteral("error"), QStringLiteral("term.duplicate-name"),
                      QStringLiteral("17"), QStringLiteral("Стул-1")),
             qPrintable(out));
    QVERIFY2(lineWith(QStringLiteral("warning"), QStringLiteral("term.naming"),
                      QStringLiteral("13"), QStringLiteral("Шкаф Платяной")),
             qPrintable(out));
    // The summary: the last line counts the errors and the warnings.
    const QString summary = lines.last();
    QVERIFY2(!summary.startsWith(QLatin1String("error")) &&
                 !summary.startsWith(QLatin1String("warning")),
             qPrintable(out));
    QVERIFY2(summary.contains(QLatin1String("error")) &&
                 summary.contains(QLatin1String("warning")) &&
                 summary.contains(QRegularExpression(QStringLiteral("\\b2\\b"))) &&
                 summary.contains(QRegularExpression(QStringLiteral("\\b1\\b"))),
             qPrintable(summary));
}

QTEST_GUILESS_MAIN(TestCheckCases)
#include "tst_checkcases.moc"
