#include "notation/apply.h"

#include "notation/applier.h"
#include "notation/parser.h"
#include "notation/resolver.h"

#include <QRegularExpression>

namespace sema::notation {

namespace {

using detail::Applier;

bool before(const Pos &a, const Pos &b)
{
    return a.line != b.line ? a.line < b.line : a.column < b.column;
}

// The text must hold one element of the type and nothing else.
Status exactlyOne(const Document &doc, ElementType type)
{
    struct Kind
    {
        std::optional<ElementType> type; // none: props in no group
        QList<Pos> at;
        QString what;
    };
    QList<Kind> kinds{{ElementType::Term, {}, Applier::tr("a term definition")},
                      {ElementType::Predicate, {}, Applier::tr("a predicate definition")},
                      {ElementType::Group, {}, Applier::tr("a group")},
                      {std::nullopt, {}, Applier::tr("props in no group")},
                      {ElementType::Rule, {}, Applier::tr("a rule")},
                      {ElementType::Script, {}, Applier::tr("a script")},
                      {ElementType::Task, {}, Applier::tr("a task")}};
    for (const TermAst &e : doc.terms)
        kinds[0].at << e.name.pos;
    for (const PredicateAst &e : doc.predicates)
        kinds[1].at << e.type.pos;
    for (const GroupAst &e : doc.groups)
        kinds[2].at << e.name.pos;
    for (const FactAst &e : doc.ungroupedProps)
        kinds[3].at << e.pos;
    for (const RuleAst &e : doc.rules)
        kinds[4].at << e.name.pos;
    for (const ScriptAst &e : doc.scripts)
        kinds[5].at << e.name.pos;
    for (const TaskAst &e : doc.tasks)
        kinds[6].at << e.name.pos;
    const Kind *wanted = nullptr, *other = nullptr;
    for (const Kind &k : std::as_const(kinds)) {
        if (k.type == type)
            wanted = &k;
        else if (!k.at.isEmpty() && (!other || before(k.at.first(), other->at.first())))
            other = &k;
    }
    auto at = [](const Pos &p) {
        return QStringLiteral("%1:%2: ").arg(p.line).arg(p.column);
    };
    if (other)
        return Error{at(other->at.first()) +
                     Applier::tr("found %1, expected %2").arg(other->what, wanted->what)};
    const int n = int(wanted->at.size());
    if (n == 1)
        return {};
    const QString one = type == ElementType::Term        ? Applier::tr("term")
                        : type == ElementType::Predicate ? Applier::tr("predicate")
                        : type == ElementType::Group     ? Applier::tr("group")
                        : type == ElementType::Rule      ? Applier::tr("rule")
                        : type == ElementType::Script    ? Applier::tr("script")
                                                         : Applier::tr("task");
    // n is 2 or more here: the English source is plural; translations add their forms.
    const QString many = type == ElementType::Term        ? Applier::tr("%n terms", nullptr, n)
                         : type == ElementType::Predicate ? Applier::tr("%n predicates", nullptr, n)
                         : type == ElementType::Group     ? Applier::tr("%n groups", nullptr, n)
                         : type == ElementType::Rule      ? Applier::tr("%n rules", nullptr, n)
                         : type == ElementType::Script    ? Applier::tr("%n scripts", nullptr, n)
                                                          : Applier::tr("%n tasks", nullptr, n);
    if (n == 0)
        return Error{at({1, 1}) + Applier::tr("expected exactly one %1 here, found none").arg(one)};
    return Error{at(wanted->at[1]) +
                 Applier::tr("expected exactly one %1 here, found %2").arg(one, many)};
}

Result<Document> parseOne(ElementType type, const QString &text)
{
    Result<Document> doc = parse(text, QString());
    if (!doc)
        return doc;
    if (Status s = exactlyOne(*doc, type); !s)
        return Error{s.error()};
    return doc;
}

} // namespace

Result<Edit> applyDefinition(Model &m, ElementType type, Id id, const QString &text)
{
    const Result<Document> doc = parseOne(type, text);
    if (!doc)
        return Error{doc.error()};
    // A check first: most errors are found without a transaction, and an
    // unchanged text writes nothing at all.
    Applier dry(m, nullptr, type, id, *doc);
    if (Result<Id> r = dry.run(); !r)
        return Error{r.error()};
    if (dry.changes == 0)
        return Edit{dry.description, {}, id};
    Applier wet(m, &m, type, id, *doc);
    Result<Edit> e = m.edit(dry.description, [&](Writer &) { return wet.run(); });
    if (!e)
        return e;
    Edit out = std::move(e).value();
    if (wet.performed.size() == 1)
        out.description = wet.performed.first();
    return out;
}

Status checkDefinition(const Model &m, ElementType type, Id id, const QString &text)
{
    const Result<Document> doc = parseOne(type, text);
    if (!doc)
        return Error{doc.error()};
    Applier dry(m, nullptr, type, id, *doc);
    if (Result<Id> r = dry.run(); !r)
        return Error{r.error()};
    return {};
}

Result<std::pair<Id, QList<Id>>> resolveFact(const Model &m, const FactAst &fact)
{
    detail::Resolver resolver(m, QString());
    resolver.lookUpModel();
    try {
        if (fact.isClassification)
            resolver.readClassification();
        return resolver.fact(fact);
    } catch (const detail::Failure &failure) {
        return Error{failure.message};
    }
}

Result<std::pair<Id, QList<Id>>> resolveFact(const Model &m, const QString &text)
{
    const Result<FactAst> f = parseFact(text);
    Result<std::pair<Id, QList<Id>>> r = f ? resolveFact(m, *f) : Error{f.error()};
    if (r)
        return r;
    // A one-line text: "1:7: message" reads better as "column 7: message".
    if (const std::optional<TextPosition> p = errorPosition(r.error()))
        return Error{QStringLiteral("column %1: %2").arg(p->column).arg(p->message)};
    return r;
}

std::optional<TextPosition> errorPosition(const QString &error)
{
    // Without a file first: a file name may itself hold colons and digits.
    static const QRegularExpression bare(QStringLiteral("^(\\d+):(\\d+): (.*)$"),
                                         QRegularExpression::DotMatchesEverythingOption);
    static const QRegularExpression inFile(QStringLiteral("^.+?:(\\d+):(\\d+): (.*)$"),
                                           QRegularExpression::DotMatchesEverythingOption);
    QRegularExpressionMatch m = bare.match(error);
    if (!m.hasMatch())
        m = inFile.match(error);
    if (!m.hasMatch())
        return std::nullopt;
    return TextPosition{m.captured(1).toInt(), m.captured(2).toInt(), m.captured(3)};
}

} // namespace sema::notation
