#include "schema.h"

#include <QHash>
#include <QRegularExpression>

namespace sema::schema {

namespace {

QList<Table> makeTables()
{
    const QStringList audit{QStringLiteral("Deleted"), QStringLiteral("RecDate"),
                            QStringLiteral("RecUser")};
    auto t = [&](const char *name, QStringList keys, QStringList rest, bool audited = true) {
        QStringList cols = keys + rest;
        if (audited)
            cols += audit;
        return Table{QString::fromLatin1(name), keys, cols, audited};
    };
    auto l = [](std::initializer_list<const char *> names) {
        QStringList out;
        for (const char *n : names)
            out << QString::fromLatin1(n);
        return out;
    };
    return {
        t("Terms", l({"ID"}), l({"Name", "Desc"})),
        t("TermTypes", l({"TermTypeID", "TermID"}), {}),
        t("PredicateTypes", l({"ID"}), l({"Name"}), false),
        t("Predicates", l({"ID"}), l({"Name", "Desc", "TypeID", "TermCount"})),
        t("PredicateTerms", l({"PredicateID", "TermNo"}), l({"TermID"})),
        t("Props", l({"ID", "TermNo"}), l({"PredicateID", "TermID"})),
        t("Groups", l({"ID"}), l({"Name", "Desc"})),
        t("PropGroups", l({"GroupID", "PropID"}), l({"PropValidity"})),
        t("RuleTypes", l({"ID"}), l({"Name"}), false),
        t("Rules", l({"ID"}),
          l({"Name", "Desc", "TypeID", "ParamCount", "Threshold", "Probability"})),
        t("RuleVariables", l({"RuleID", "VarNo"}), l({"VarTermID", "VarName"})),
        t("RuleStatementTypes", l({"ID"}), l({"Name"}), false),
        t("RuleStatements", l({"RuleID", "TypeID", "PredicateNo", "TermNo"}),
          l({"PredicateID", "VarOrTerm", "VarName", "TermID"})),
        t("Scripts", l({"ID"}), l({"Name", "Desc", "StepCount"})),
        t("ScriptActions", l({"ScriptID", "StepNo"}), l({"RuleOrScript", "RuleOrScriptID"})),
        t("ScriptActionTerms", l({"ScriptID", "StepNo", "TermNo"}), l({"TermID"})),
        t("ScriptConditions", l({"ScriptID", "StepNo", "FactID"}), l({"Contr", "FactNo"})),
        t("Tasks", l({"ID"}),
          l({"Name", "Desc", "Expect", "MaxSteps", "MinValidity", "MinSuccess", "Runs"})),
        t("TaskGroups", l({"TaskID", "Pos"}), l({"GroupID"})),
        t("TaskGoals", l({"TaskID", "GoalNo"}), l({"FactID"})),
    };
}

} // namespace

const QList<Table> &tables()
{
    static const QList<Table> all = makeTables();
    return all;
}

const QList<Table> &historyTables()
{
    static const QList<Table> all{
        {QStringLiteral("History"),
         {QStringLiteral("ID")},
         {QStringLiteral("ID"), QStringLiteral("Kind"), QStringLiteral("Target"),
          QStringLiteral("Description"), QStringLiteral("RowCount"), QStringLiteral("Changes"),
          QStringLiteral("RecDate"), QStringLiteral("RecUser")},
         false},
        {QStringLiteral("HistoryElements"),
         {QStringLiteral("ElementTable"), QStringLiteral("ElementID"), QStringLiteral("HistoryID")},
         {QStringLiteral("ElementTable"), QStringLiteral("ElementID"), QStringLiteral("HistoryID")},
         false},
    };
    return all;
}

const Table &table(const QString &name)
{
    static const QHash<QString, const Table *> index = [] {
        QHash<QString, const Table *> h;
        for (const QList<Table> *list : {&tables(), &historyTables()})
            for (const Table &t : *list)
                h.insert(t.name, &t);
        return h;
    }();
    static const Table unknown;
    const Table *t = index.value(name);
    return t ? *t : unknown;
}

const QStringList &paperTables()
{
    static const QStringList names{
        QStringLiteral("Terms"),
        QStringLiteral("TermTypes"),
        QStringLiteral("PredicateTypes"),
        QStringLiteral("Predicates"),
        QStringLiteral("PredicateTerms"),
        QStringLiteral("Props"),
        QStringLiteral("PropGroups"),
        QStringLiteral("RuleTypes"),
        QStringLiteral("Rules"),
        QStringLiteral("RuleVariables"),
        QStringLiteral("RuleStatementTypes"),
        QStringLiteral("RuleStatements"),
        QStringLiteral("Scripts"),
        QStringLiteral("ScriptActions"),
        QStringLiteral("ScriptActionTerms"),
        QStringLiteral("ScriptConditions"),
    };
    return names;
}

// Audit columns: DESIGN §2. RecDate is UTC ISO 8601.
#define AUDIT "Deleted INTEGER NOT NULL DEFAULT 0, RecDate TEXT, RecUser TEXT"

QString sqlName(const QString &column)
{
    return column == QLatin1String("Desc") ? QStringLiteral("\"Desc\"") : column;
}

QString quoted(const QString &identifier)
{
    QString inner = identifier;
    inner.replace(QLatin1Char('"'), QStringLiteral("\"\""));
    return QLatin1Char('"') + inner + QLatin1Char('"');
}

bool isTextColumn(const QString &column)
{
    static const QStringList text{QStringLiteral("Name"),    QStringLiteral("Desc"),
                                  QStringLiteral("VarName"), QStringLiteral("RecDate"),
                                  QStringLiteral("RecUser"), QStringLiteral("Description"),
                                  QStringLiteral("Changes"), QStringLiteral("ElementTable")};
    return text.contains(column);
}

QStringList createStatements(Dialect dialect)
{
    const char *ddl[] = {
        "CREATE TABLE Terms (ID INTEGER PRIMARY KEY, Name TEXT NOT NULL, \"Desc\" TEXT NOT NULL "
        "DEFAULT '' CHECK (length(\"Desc\") <= 255), " AUDIT ")",
        "CREATE UNIQUE INDEX Terms_LiveName ON Terms(Name) WHERE Deleted = 0",
        "CREATE TABLE TermTypes (TermTypeID INTEGER NOT NULL, TermID INTEGER NOT NULL, " AUDIT
        ", PRIMARY KEY (TermTypeID, TermID)) WITHOUT ROWID",
        "CREATE INDEX TermTypes_Term ON TermTypes(TermID, TermTypeID)",
        "CREATE TABLE PredicateTypes (ID INTEGER PRIMARY KEY, Name TEXT NOT NULL UNIQUE)",
        "CREATE TABLE Predicates (ID INTEGER PRIMARY KEY, Name TEXT NOT NULL, \"Desc\" TEXT NOT "
        "NULL DEFAULT '', TypeID INTEGER NOT NULL, TermCount INTEGER NOT NULL, " AUDIT ")",
        "CREATE UNIQUE INDEX Predicates_LiveName ON Predicates(Name) WHERE Deleted = 0",
        "CREATE TABLE PredicateTerms (PredicateID INTEGER NOT NULL, TermNo INTEGER NOT NULL, "
        "TermID INTEGER NOT NULL, " AUDIT ", PRIMARY KEY (PredicateID, TermNo)) WITHOUT ROWID",
        "CREATE INDEX PredicateTerms_Term ON PredicateTerms(TermID)",
        "CREATE TABLE Props (ID INTEGER NOT NULL, TermNo INTEGER NOT NULL, PredicateID INTEGER "
        "NOT NULL, TermID INTEGER NOT NULL, " AUDIT ", PRIMARY KEY (ID, TermNo)) WITHOUT ROWID",
        "CREATE INDEX Props_Term ON Props(TermID, TermNo)",
        // One entry per prop (its first slot), not per row: a full index on 1M rows
        // costs a third of a bulk load.
        "CREATE INDEX Props_Predicate ON Props(PredicateID) WHERE TermNo = 1",
        "CREATE TABLE Groups (ID INTEGER PRIMARY KEY, Name TEXT NOT NULL, \"Desc\" TEXT NOT NULL "
        "DEFAULT '', " AUDIT ")",
        "CREATE UNIQUE INDEX Groups_LiveName ON Groups(Name) WHERE Deleted = 0",
        "CREATE TABLE PropGroups (GroupID INTEGER NOT NULL, PropID INTEGER NOT NULL, "
        "PropValidity INTEGER NOT NULL CHECK (PropValidity BETWEEN 0 AND 100), " AUDIT
        ", PRIMARY KEY (GroupID, PropID)) WITHOUT ROWID",
        "CREATE INDEX PropGroups_Prop ON PropGroups(PropID)",
        "CREATE TABLE RuleTypes (ID INTEGER PRIMARY KEY, Name TEXT NOT NULL UNIQUE)",
        "CREATE TABLE Rules (ID INTEGER PRIMARY KEY, Name TEXT NOT NULL, \"Desc\" TEXT NOT NULL "
        "DEFAULT '', TypeID INTEGER NOT NULL, ParamCount INTEGER NOT NULL, "
        "Threshold INTEGER CHECK (Threshold BETWEEN 0 AND 100), "
        "Probability INTEGER CHECK (Probability BETWEEN 0 AND 100), " AUDIT ")",
        "CREATE UNIQUE INDEX Rules_LiveName ON Rules(Name) WHERE Deleted = 0",
        "CREATE TABLE RuleVariables (RuleID INTEGER NOT NULL, VarNo INTEGER NOT NULL, "
        "VarTermID INTEGER NOT NULL, VarName TEXT NOT NULL DEFAULT '', " AUDIT
        ", PRIMARY KEY (RuleID, VarNo)) WITHOUT ROWID",
        "CREATE INDEX RuleVariables_Term ON RuleVariables(VarTermID)",
        "CREATE TABLE RuleStatementTypes (ID INTEGER PRIMARY KEY, Name TEXT NOT NULL UNIQUE)",
        "CREATE TABLE RuleStatements (RuleID INTEGER NOT NULL, TypeID INTEGER NOT NULL, "
        "PredicateNo INTEGER NOT NULL, TermNo INTEGER NOT NULL, PredicateID INTEGER NOT NULL, "
        "VarOrTerm INTEGER NOT NULL, VarName TEXT NOT NULL DEFAULT '', TermID INTEGER NOT "
        "NULL, " AUDIT ", PRIMARY KEY (RuleID, TypeID, PredicateNo, TermNo)) WITHOUT ROWID",
        "CREATE INDEX RuleStatements_Term ON RuleStatements(TermID)",
        "CREATE INDEX RuleStatements_Predicate ON RuleStatements(PredicateID)",
        "CREATE TABLE Scripts (ID INTEGER PRIMARY KEY, Name TEXT NOT NULL, \"Desc\" TEXT NOT NULL "
        "DEFAULT '', StepCount INTEGER NOT NULL, " AUDIT ")",
        "CREATE UNIQUE INDEX Scripts_LiveName ON Scripts(Name) WHERE Deleted = 0",
        "CREATE TABLE ScriptActions (ScriptID INTEGER NOT NULL, StepNo INTEGER NOT NULL, "
        "RuleOrScript INTEGER NOT NULL, RuleOrScriptID INTEGER NOT NULL, " AUDIT
        ", PRIMARY KEY (ScriptID, StepNo)) WITHOUT ROWID",
        "CREATE TABLE ScriptActionTerms (ScriptID INTEGER NOT NULL, StepNo INTEGER NOT NULL, "
        "TermNo INTEGER NOT NULL, TermID INTEGER NOT NULL, " AUDIT
        ", PRIMARY KEY (ScriptID, StepNo, TermNo)) WITHOUT ROWID",
        "CREATE INDEX ScriptActionTerms_Term ON ScriptActionTerms(TermID)",
        "CREATE TABLE ScriptConditions (ScriptID INTEGER NOT NULL, StepNo INTEGER NOT NULL, "
        "FactID INTEGER NOT NULL, Contr INTEGER NOT NULL DEFAULT 0, FactNo INTEGER, " AUDIT
        ", PRIMARY KEY (ScriptID, StepNo, FactID)) WITHOUT ROWID",
        "CREATE INDEX ScriptConditions_Fact ON ScriptConditions(FactID)",
        "CREATE TABLE Tasks (ID INTEGER PRIMARY KEY, Name TEXT NOT NULL, \"Desc\" TEXT NOT NULL "
        "DEFAULT '', Expect INTEGER NOT NULL DEFAULT 1, MaxSteps INTEGER, MinValidity INTEGER, "
        "MinSuccess INTEGER, Runs INTEGER, " AUDIT ")",
        "CREATE UNIQUE INDEX Tasks_LiveName ON Tasks(Name) WHERE Deleted = 0",
        "CREATE TABLE TaskGroups (TaskID INTEGER NOT NULL, Pos INTEGER NOT NULL, GroupID INTEGER "
        "NOT NULL, " AUDIT ", PRIMARY KEY (TaskID, Pos)) WITHOUT ROWID",
        "CREATE TABLE TaskGoals (TaskID INTEGER NOT NULL, GoalNo INTEGER NOT NULL, FactID INTEGER "
        "NOT NULL, " AUDIT ", PRIMARY KEY (TaskID, GoalNo)) WITHOUT ROWID",
        // Kind: history.h; Target: the entry an undo, redo or revert acts on;
        // Changes: the edit's rows as JSON, '' for a bulk load; RowCount: how many
        // (0 for a bulk load), so lists need not read Changes.
        "CREATE TABLE History (ID INTEGER PRIMARY KEY, Kind INTEGER NOT NULL, Target INTEGER, "
        "Description TEXT NOT NULL, RowCount INTEGER NOT NULL, Changes TEXT NOT NULL, RecDate "
        "TEXT NOT NULL, RecUser TEXT NOT NULL)",
        "CREATE TABLE HistoryElements (ElementTable TEXT NOT NULL, ElementID INTEGER NOT NULL, "
        "HistoryID INTEGER NOT NULL, PRIMARY KEY (ElementTable, ElementID, HistoryID)) WITHOUT "
        "ROWID",
    };
    static const QRegularExpression integer(QStringLiteral("\\bINTEGER\\b"));
    static const QRegularExpression text(QStringLiteral("\\bTEXT\\b"));
    QStringList out;
    for (const char *s : ddl) {
        QString statement = QString::fromUtf8(s);
        if (dialect == Dialect::PostgreSQL) {
            statement.replace(integer, QStringLiteral("BIGINT"));
            statement.replace(text, QStringLiteral("TEXT COLLATE \"C\""));
            statement.remove(QStringLiteral(" WITHOUT ROWID"));
        }
        out << statement;
    }
    return out;
}

QList<QPair<QString, QString>> bulkIndexes()
{
    QList<QPair<QString, QString>> out;
    for (const QString &s : createStatements())
        for (const char *name :
             {"Props_Term", "Props_Predicate", "TermTypes_Term", "PropGroups_Prop"})
            if (s.startsWith(QStringLiteral("CREATE INDEX %1 ").arg(QString::fromLatin1(name))))
                out.append({QString::fromLatin1(name), s});
    return out;
}

QStringList seedStatements()
{
    const char *rows[] = {
        "INSERT INTO PredicateTypes VALUES (1, 'Свойство'), (2, 'Классификация'), "
        "(3, 'Состояние'), (4, 'Позиция'), (5, 'Принадлежность')",
        "INSERT INTO RuleTypes VALUES (1, 'Логика'), (2, 'Действие'), (3, 'Событие')",
        "INSERT INTO RuleStatementTypes VALUES (1, 'Предусловие'), (2, 'Эффект+'), "
        "(3, 'Эффект-')",
        "INSERT INTO Terms (ID, Name, \"Desc\") VALUES (1, 'Терм', 'Корень классификации')",
        "INSERT INTO Predicates (ID, Name, \"Desc\", TypeID, TermCount) VALUES (1, 'ЭТО', "
        "'Терм 1 - подкласс терма 2', 2, 2)",
        "INSERT INTO PredicateTerms (PredicateID, TermNo, TermID) VALUES (1, 1, 1), (1, 2, 1)",
    };
    QStringList out;
    for (const char *s : rows)
        out << QString::fromUtf8(s);
    return out;
}

} // namespace sema::schema
