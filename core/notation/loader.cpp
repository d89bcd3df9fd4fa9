#include "loader.h"

#include "model/rows.h"
#include "model/sqlutil.h"
#include "model/validation.h"
#include "notation/parser.h"
#include "store/database.h"
#include "store/schema.h"
#include "store/writer.h"
#include "util/text.h"

#include <QElapsedTimer>
#include <QFile>
#include <QStringDecoder>

namespace sema::notation {

namespace {

struct Failure
{
    QString message;
};

// Where an element was first defined in the file, for conflict messages.
struct Seen
{
    Pos pos;
    QString definition;
};

class Loader
{
    Q_DECLARE_TR_FUNCTIONS(Loader)

public:
    Loader(Model &m, const Document &doc)
        : m_model(m)
        , m_db(m.database())
        , m_doc(doc)
    {}
    Result<Id> run(Writer &w);
    LoadReport report;

private:
    [[noreturn]] void fail(const Pos &p, const QString &message) const
    {
        throw Failure{
            QStringLiteral("%1:%2:%3: %4").arg(m_doc.file).arg(p.line).arg(p.column).arg(message)};
    }
    void check(const Pos &p, const Status &s) const
    {
        if (!s)
            fail(p, s.error());
    }
    Id nextId(const QString &table)
    {
        auto it = m_next.find(table);
        if (it == m_next.end()) {
            Result<Id> id = m_model.nextId(table);
            it = m_next.insert(table, id ? *id : 1);
        }
        return (*it)++;
    }
    QString here(const Pos &p) const { return tr("line %1").arg(p.line); }
    QString inModel(const QString &what, Id id) const
    {
        return tr("%1 in %2 (%3)").arg(what, m_db.path()).arg(id);
    }

    Id termId(const Name &n) const
    {
        auto it = m_terms.find(n.text);
        if (it == m_terms.end())
            fail(n.pos,
                 tr("unknown term '%1' (expected a term defined in the model or in this file)")
                     .arg(n.text));
        return *it;
    }
    Id predicateId(const Name &n) const
    {
        auto it = m_predicates.find(n.text);
        if (it == m_predicates.end())
            fail(n.pos, tr("unknown predicate '%1' (expected a predicate defined in the model or "
                           "in this file)")
                            .arg(n.text));
        return *it;
    }
    static QList<Id> propKey(Id predicate, const QList<Id> &terms)
    {
        QList<Id> k;
        k.reserve(terms.size() + 1);
        k << predicate << terms;
        return k;
    }
    bool fits(Id t, Id type) const { return t == type || m_ancestors.value(t).contains(type); }

    // A load that brings many more facts than the model holds (a first load of
    // a large model) builds the big tables' indexes after their rows. Nothing
    // during the load reads through them: the loader keeps its own maps.
    bool isBulk() const
    {
        qsizetype facts = m_doc.ungroupedProps.size();
        for (const GroupAst &g : m_doc.groups)
            facts += g.facts.size();
        if (facts < 20000)
            return false;
        QSqlQuery q = runQuery(m_db, L("SELECT COUNT(*) FROM Props"));
        return q.next() && q.value(0).toLongLong() < facts;
    }
    void loadTerms(Writer &w);
    void loadPredicates(Writer &w);
    void loadGroups(Writer &w);
    void loadProps(Writer &w);
    void loadRules(Writer &w);
    void loadScripts(Writer &w);
    void loadTasks(Writer &w);
    std::pair<Id, QList<Id>> resolveFact(const FactAst &f) const;
    Id prop(Writer &w, const FactAst &f);
    Id insertProp(Writer &w, Id predicate, const QList<Id> &terms);

    Model &m_model;
    Database &m_db;
    const Document &m_doc;
    QHash<QString, Id> m_next;
    QHash<QString, Id> m_terms, m_predicates, m_groups, m_rules, m_scripts;
    QHash<Id, Predicate> m_predicateDefs;
    QHash<QList<Id>, Id> m_props; // propKey -> id
    QHash<Id, QSet<Id>> m_ancestors;
    QHash<QString, Seen> m_seen; // kind:name -> first place in this file
    QSet<QString> m_new;         // kind:name created by this load
    Id m_classification = 0;
};

void Loader::loadTerms(Writer &w)
{
    QHash<QString, Term> existing;
    for (const Term &t : m_model.terms())
        existing.insert(t.name, t);
    for (auto it = existing.cbegin(); it != existing.cend(); ++it)
        m_terms.insert(it.key(), it->id);
    for (const TermAst &t : m_doc.terms) {
        const QString key = L("term:") + t.name.text;
        if (auto s = m_seen.find(key); s != m_seen.end()) {
            if (t.desc && s->definition != *t.desc && !s->definition.isNull())
                fail(t.name.pos,
                     tr("term '%1' is described differently at %2").arg(t.name.text, here(s->pos)));
            if (t.desc)
                s->definition = *t.desc;
            continue;
        }
        m_seen.insert(key, {t.name.pos, t.desc ? *t.desc : QString()});
        if (auto e = existing.find(t.name.text); e != existing.end()) {
            if (t.desc && *t.desc != e->desc)
                fail(t.name.pos,
                     tr("term '%1' is already defined differently: here \"%2\", %3 \"%4\"")
                         .arg(t.name.text, *t.desc, inModel(tr("term"), e->id), e->desc));
            continue;
        }
        check(t.name.pos, m_model.checkName(tr("Term"), t.name.text));
        const QString desc = t.desc.value_or(QString());
        check(t.name.pos, validation::checkDesc(tr("term"), t.name.text, desc));
        const Id id = nextId(L("Terms"));
        check(t.name.pos, rows::insertTerm(w, {id, t.name.text, desc, false}));
        m_terms.insert(t.name.text, id);
        m_new.insert(key);
        ++report.terms;
    }
}

void Loader::loadPredicates(Writer &w)
{
    for (const Predicate &p : m_model.predicates()) {
        m_predicates.insert(p.name, p.id);
        m_predicateDefs.insert(p.id, p);
    }
    QHash<QString, int> types;
    const QHash<int, QString> dbTypes = m_model.predicateTypes();
    for (auto it = dbTypes.cbegin(); it != dbTypes.cend(); ++it)
        types.insert(it.value(), it.key());
    const char *english[] = {"Property", "Classification", "State", "Position", "Part-of"};
    for (int i = 0; i < 5; ++i)
        types.insert(L(english[i]), i + 1);
    for (const PredicateAst &p : m_doc.predicates) {
        Predicate def;
        def.name = p.name.text;
        def.desc = p.desc.value_or(QString());
        bool numeric = false;
        const int typeNo = p.type.text.toInt(&numeric);
        if (numeric && dbTypes.contains(typeNo))
            def.typeId = typeNo;
        else if (types.contains(p.type.text))
            def.typeId = types.value(p.type.text);
        else
            fail(p.type.pos, tr("unknown predicate type '%1' (expected Свойство, Классификация, "
                                "Состояние, Позиция or Принадлежность)")
                                 .arg(p.type.text));
        for (const Name &s : p.slots)
            def.slots << termId(s);
        const QString key = L("predicate:") + def.name;
        auto same = [&](const Predicate &other) {
            return other.typeId == def.typeId && other.slots == def.slots &&
                   (!p.desc || other.desc == def.desc);
        };
        if (auto s = m_seen.find(key); s != m_seen.end()) {
            if (!same(m_predicateDefs.value(m_predicates.value(def.name))))
                fail(p.name.pos,
                     tr("predicate '%1' is defined differently at %2").arg(def.name, here(s->pos)));
            continue;
        }
        m_seen.insert(key, {p.name.pos, {}});
        if (auto e = m_predicates.find(def.name); e != m_predicates.end()) {
            if (!same(m_predicateDefs.value(*e)))
                fail(p.name.pos, tr("predicate '%1' is already defined differently (%2)")
                                     .arg(def.name, inModel(tr("predicate"), *e)));
            continue;
        }
        check(p.name.pos, m_model.checkName(tr("Predicate"), def.name));
        if (def.slots.isEmpty())
            fail(p.name.pos,
                 tr("predicate '%1' has no slots (expected at least one type-term)").arg(def.name));
        if (def.typeId == int(PredicateType::Classification) && def.slots.size() != 2)
            fail(p.name.pos, tr("classification predicate '%1' has %2 slots (expected 2)")
                                 .arg(def.name)
                                 .arg(def.slots.size()));
        check(p.name.pos, validation::checkDesc(tr("predicate"), def.name, def.desc));
        def.id = nextId(L("Predicates"));
        check(p.name.pos, rows::insertPredicate(w, def));
        m_predicates.insert(def.name, def.id);
        m_predicateDefs.insert(def.id, def);
        ++report.predicates;
    }
    const QList<Id> cls = m_model.classificationPredicates();
    m_classification = cls.contains(ClassificationPredicateId) ? ClassificationPredicateId
                       : cls.isEmpty()                         ? 0
                                                               : cls.first();
}

void Loader::loadGroups(Writer &w)
{
    QHash<QString, Group> existing;
    for (const Group &g : m_model.groups())
        existing.insert(g.name.isEmpty() ? QString::number(g.id) : g.name, g);
    for (const GroupAst &g : m_doc.groups) {
        const QString key = L("group:") + g.name.text;
        if (auto s = m_seen.find(key); s != m_seen.end()) {
            if (g.desc && !s->definition.isNull() && *g.desc != s->definition)
                fail(
                    g.name.pos,
                    tr("group '%1' is described differently at %2").arg(g.name.text, here(s->pos)));
            continue;
        }
        m_seen.insert(key, {g.name.pos, g.desc ? *g.desc : QString()});
        if (auto e = existing.find(g.name.text); e != existing.end()) {
            if (g.desc && *g.desc != e->desc)
                fail(g.name.pos,
                     tr("group '%1' is already described differently: here \"%2\", %3 \"%4\"")
                         .arg(g.name.text, *g.desc, inModel(tr("group"), e->id), e->desc));
            m_groups.insert(g.name.text, e->id);
            continue;
        }
        check(g.name.pos, m_model.checkName(tr("Group"), g.name.text));
        const Id id = nextId(L("Groups"));
        check(g.name.pos,
              rows::insertGroup(w, {id, g.name.text, g.desc.value_or(QString()), false}));
        m_groups.insert(g.name.text, id);
        ++report.groups;
    }
}

std::pair<Id, QList<Id>> Loader::resolveFact(const FactAst &f) const
{
    Id predicate = 0;
    if (f.isClassification) {
        if (!m_classification)
            fail(f.pos, tr("'это' needs a classification predicate such as ЭТО in the model"));
        predicate = m_classification;
    } else {
        predicate = predicateId(f.predicate);
    }
    const Predicate &def = m_predicateDefs[predicate];
    if (f.terms.size() != def.slots.size())
        fail(f.pos, tr("%1 takes %2 terms, found %3")
                        .arg(def.name)
                        .arg(def.slots.size())
                        .arg(f.terms.size()));
    QList<Id> terms;
    for (const Name &n : f.terms)
        terms << termId(n);
    return {predicate, terms};
}

Id Loader::insertProp(Writer &w, Id predicate, const QList<Id> &terms)
{
    const Id id = nextId(L("Props"));
    if (Status s = rows::insertProp(w, {id, predicate, terms, false}); !s)
        throw Failure{s.error()};
    m_props.insert(propKey(predicate, terms), id);
    ++report.props;
    return id;
}

// The prop a fact names, created when it does not exist yet. Classification
// props exist already (loadProps makes them first); others must fit their slots.
Id Loader::prop(Writer &w, const FactAst &f)
{
    const auto [predicate, terms] = resolveFact(f);
    if (auto it = m_props.find(propKey(predicate, terms)); it != m_props.end())
        return *it;
    const Predicate &def = m_predicateDefs[predicate];
    if (def.typeId == int(PredicateType::Classification))
        fail(f.pos, tr("internal: classification prop %1 was not created first").arg(def.name));
    for (qsizetype i = 0; i < terms.size(); ++i)
        if (!fits(terms[i], def.slots[i]))
            fail(f.terms[i].pos,
                 tr("'%1' does not fit slot %2 of %3 (expected %4 or a term below it)")
                     .arg(f.terms[i].text)
                     .arg(i + 1)
                     .arg(def.name, m_model.termName(def.slots[i])));
    return insertProp(w, predicate, terms);
}

void Loader::loadProps(Writer &w)
{
    for (const Prop &p : m_model.props())
        m_props.insert(propKey(p.predicateId, p.terms), p.id);
    // Every fact of the file, with where it comes from.
    QList<const FactAst *> all;
    for (const GroupAst &g : m_doc.groups)
        for (const FactAst &f : g.facts)
            all << &f;
    for (const FactAst &f : m_doc.ungroupedProps)
        all << &f;
    for (const ScriptAst &s : m_doc.scripts) {
        for (const FactAst &f : s.precondition)
            all << &f;
        for (const StepAst &st : s.steps)
            for (const FactAst &f : st.facts)
                all << &f;
    }
    for (const TaskAst &t : m_doc.tasks)
        for (const FactAst &f : t.goal)
            all << &f;
    // Classification first: it decides what fits where.
    QSet<Id> changed;
    auto edge = [&](Id predicate, const QList<Id> &terms) {
        if (m_props.contains(propKey(predicate, terms)))
            return;
        insertProp(w, predicate, terms);
        changed.insert(terms[0]);
    };
    for (const TermAst &t : m_doc.terms)
        for (const Name &p : t.parents) {
            if (!m_classification)
                fail(p.pos, tr("'это' needs a classification predicate such as ЭТО in the model"));
            edge(m_classification, {termId(t.name), termId(p)});
        }
    for (const FactAst *f : std::as_const(all)) {
        const auto [predicate, terms] = resolveFact(*f);
        if (m_predicateDefs[predicate].typeId == int(PredicateType::Classification))
            edge(predicate, terms);
    }
    QElapsedTimer t;
    t.start();
    if (Status s = m_model.closureRebuild(w, changed); !s)
        throw Failure{m_doc.file + QStringLiteral(": ") + s.error()};
    if (qEnvironmentVariableIsSet("SEMA_PROFILE"))
        qInfo("load:   closure    %6lld ms", t.restart());
    QSqlQuery q = runQuery(m_db, L("SELECT TermTypeID, TermID FROM TermTypes"));
    while (q.next())
        m_ancestors[q.value(1).toLongLong()].insert(q.value(0).toLongLong());

    // Memberships.
    struct Row
    {
        int validity;
        bool deleted;
    };
    QHash<QPair<Id, Id>, Row> rows;
    {
        QSqlQuery r =
            runQuery(m_db, L("SELECT GroupID, PropID, PropValidity, Deleted FROM PropGroups"));
        while (r.next())
            rows.insert({r.value(0).toLongLong(), r.value(1).toLongLong()},
                        {r.value(2).toInt(), r.value(3).toInt() != 0});
    }
    QHash<QPair<Id, Id>, Pos> placed;
    for (const GroupAst &g : m_doc.groups) {
        const Id group = m_groups.value(g.name.text);
        for (const FactAst &f : g.facts) {
            const Id p = prop(w, f);
            const int v = f.validity.value_or(100);
            const QPair<Id, Id> key{group, p};
            if (auto it = placed.find(key); it != placed.end()) {
                if (rows.value(key).validity != v)
                    fail(f.pos, tr("this prop is already in group '%1' at %2 with validity %3")
                                    .arg(g.name.text, here(*it))
                                    .arg(rows.value(key).validity));
                continue;
            }
            placed.insert(key, f.pos);
            auto it = rows.find(key);
            if (it != rows.end() && !it->deleted) {
                if (it->validity != v)
                    fail(f.pos, tr("this prop has validity %1 in group '%2' of %3; here %4")
                                    .arg(it->validity)
                                    .arg(g.name.text, m_db.path())
                                    .arg(v));
                continue;
            }
            if (it != rows.end())
                check(f.pos, w.update(L("PropGroups"), {group, p},
                                      {{L("PropValidity"), v}, {L("Deleted"), 0}}));
            else
                check(f.pos, w.insertRow(L("PropGroups"), {group, p, v}));
            rows.insert(key, {v, false});
            ++report.memberships;
        }
    }
    for (const FactAst &f : m_doc.ungroupedProps)
        prop(w, f);
    if (qEnvironmentVariableIsSet("SEMA_PROFILE"))
        qInfo("load:   members    %6lld ms", t.restart());
}

void Loader::loadRules(Writer &w)
{
    for (const Rule &r : m_model.rules())
        m_rules.insert(r.name, r.id);
    QHash<QString, Rule> defined; // this file's definitions
    for (const RuleAst &ast : m_doc.rules) {
        Rule r;
        r.name = ast.name.text;
        r.typeId = ast.type;
        r.threshold = ast.threshold;
        r.probability = ast.probability;
        r.desc = ast.desc.value_or(QString());
        QHash<QString, Id> varTypes;
        for (const ParamAst &p : ast.params) {
            r.params << RuleParam{termId(p.type), p.var};
            if (!p.var.isEmpty()) {
                if (varTypes.contains(p.var))
                    fail(p.type.pos,
                         tr("parameter %1 is declared twice in rule '%2'").arg(p.var, r.name));
                varTypes.insert(p.var, r.params.last().typeTermId);
            }
        }
        for (int s = 0; s < SectionCount; ++s)
            for (const StatementAst &st : ast.sections[s]) {
                Statement out;
                out.predicateId = predicateId(st.predicate);
                const Predicate &def = m_predicateDefs[out.predicateId];
                if (st.args.size() != def.slots.size())
                    fail(st.predicate.pos, tr("%1 takes %2 terms, found %3")
                                               .arg(def.name)
                                               .arg(def.slots.size())
                                               .arg(st.args.size()));
                for (const ArgAst &a : st.args) {
                    Arg arg;
                    if (!a.var.isEmpty()) {
                        arg.isVar = true;
                        arg.varName = a.var;
                        if (a.term)
                            arg.termId = termId(*a.term);
                        else if (varTypes.contains(a.var))
                            arg.termId = varTypes.value(a.var);
                        else
                            fail(a.pos, tr("variable %1 is not a parameter of rule '%2' and has no "
                                           "type here (expected Type %1)")
                                            .arg(a.var, r.name));
                    } else {
                        arg.termId = termId(*a.term);
                    }
                    out.args << arg;
                }
                r.sections[s] << out;
            }
        const QString key = L("rule:") + r.name;
        if (auto s = m_seen.find(key); s != m_seen.end()) {
            Rule first = defined.value(r.name);
            r.id = first.id;
            if (!ast.desc)
                r.desc = first.desc;
            if (!(first == r))
                fail(ast.name.pos,
                     tr("rule '%1' is defined differently at %2").arg(r.name, here(s->pos)));
            continue;
        }
        m_seen.insert(key, {ast.name.pos, {}});
        if (auto e = m_rules.find(r.name); e != m_rules.end()) {
            std::optional<Rule> old = m_model.rule(*e);
            r.id = *e;
            if (!ast.desc)
                r.desc = old->desc;
            if (!(*old == r))
                fail(ast.name.pos, tr("rule '%1' is already defined differently (%2)")
                                       .arg(r.name, inModel(tr("rule"), *e)));
            defined.insert(r.name, r);
            continue;
        }
        r.id = nextId(L("Rules"));
        check(ast.name.pos, m_model.checkRule(r));
        check(ast.name.pos, rows::insertRule(w, r));
        m_rules.insert(r.name, r.id);
        defined.insert(r.name, r);
        ++report.rules;
    }
}

void Loader::loadScripts(Writer &w)
{
    for (const Script &s : m_model.scripts())
        m_scripts.insert(s.name, s.id);
    // Names first, so steps may name plans defined later in the file.
    QHash<QString, Id> fresh;
    for (const ScriptAst &ast : m_doc.scripts) {
        if (m_scripts.contains(ast.name.text))
            continue;
        check(ast.name.pos, m_model.checkName(tr("Script"), ast.name.text));
        const Id id = nextId(L("Scripts"));
        Script row;
        row.id = id;
        row.name = ast.name.text;
        row.desc = ast.desc.value_or(QString());
        row.steps.resize(ast.steps.size());
        check(ast.name.pos, rows::insertScriptRow(w, row));
        m_scripts.insert(ast.name.text, id);
        fresh.insert(ast.name.text, id);
    }
    QHash<QString, Script> defined;
    for (const ScriptAst &ast : m_doc.scripts) {
        Script sc;
        sc.name = ast.name.text;
        sc.desc = ast.desc.value_or(QString());
        sc.id = m_scripts.value(sc.name);
        for (const FactAst &f : ast.precondition)
            sc.precondition << ScriptFact{prop(w, f), f.control};
        for (qsizetype i = 0; i < ast.steps.size(); ++i) {
            const StepAst &st = ast.steps[i];
            if (st.no != i + 1)
                fail(st.pos,
                     tr("step %1 found where step %2 was expected (steps are numbered 1, 2, …)")
                         .arg(st.no)
                         .arg(i + 1));
            ScriptStep out;
            out.isScript = st.isScript;
            if (st.isScript) {
                auto it = m_scripts.find(st.action.text);
                if (it == m_scripts.end())
                    fail(st.action.pos, tr("unknown plan '%1' (expected a plan defined in the "
                                           "model or in this file)")
                                            .arg(st.action.text));
                out.ruleOrScriptId = *it;
            } else {
                auto it = m_rules.find(st.action.text);
                if (it == m_rules.end())
                    fail(st.action.pos, tr("unknown action '%1' (expected an Action rule defined "
                                           "in the model or in this file)")
                                            .arg(st.action.text));
                out.ruleOrScriptId = *it;
                for (const Name &n : st.terms)
                    out.terms << termId(n);
            }
            for (const FactAst &f : st.facts)
                out.facts << ScriptFact{prop(w, f), f.control};
            sc.steps << out;
        }
        const QString key = L("script:") + sc.name;
        if (auto s = m_seen.find(key); s != m_seen.end()) {
            Script first = defined.value(sc.name);
            if (!ast.desc)
                sc.desc = first.desc;
            if (!(first == sc))
                fail(ast.name.pos,
                     tr("plan '%1' is defined differently at %2").arg(sc.name, here(s->pos)));
            continue;
        }
        m_seen.insert(key, {ast.name.pos, {}});
        defined.insert(sc.name, sc);
        if (!fresh.contains(sc.name)) {
            std::optional<Script> old = m_model.script(sc.id);
            if (!ast.desc)
                sc.desc = old->desc;
            if (!(*old == sc))
                fail(ast.name.pos, tr("plan '%1' is already defined differently (%2)")
                                       .arg(sc.name, inModel(tr("script"), sc.id)));
            continue;
        }
        check(ast.name.pos, m_model.checkScript(sc));
        check(ast.name.pos, rows::writeScriptBody(w, sc));
        ++report.scripts;
    }
}

void Loader::loadTasks(Writer &w)
{
    QHash<QString, Task> defined;
    for (const TaskAst &ast : m_doc.tasks) {
        Task t;
        t.name = ast.name.text;
        t.desc = ast.desc.value_or(QString());
        for (const Name &g : ast.context) {
            Id id = m_groups.value(g.text);
            if (!id) {
                std::optional<Id> existing = m_model.groupId(g.text);
                if (!existing)
                    fail(g.pos, tr("unknown group '%1' (expected a group defined in the model or "
                                   "in this file)")
                                    .arg(g.text));
                id = *existing;
            }
            t.context << id;
        }
        for (const FactAst &f : ast.goal)
            t.goal << prop(w, f);
        t.expect = ast.expectPlan ? ExpectedOutcome::Plan : ExpectedOutcome::NoPlan;
        t.maxSteps = ast.maxSteps;
        t.minValidity = ast.minValidity;
        t.minSuccess = ast.minSuccess;
        t.runs = ast.runs;
        const QString key = L("task:") + t.name;
        if (auto s = m_seen.find(key); s != m_seen.end()) {
            Task first = defined.value(t.name);
            t.id = first.id;
            if (!ast.desc)
                t.desc = first.desc;
            if (!(first == t))
                fail(ast.name.pos,
                     tr("task '%1' is defined differently at %2").arg(t.name, here(s->pos)));
            continue;
        }
        m_seen.insert(key, {ast.name.pos, {}});
        if (std::optional<Id> e = m_model.taskId(t.name)) {
            std::optional<Task> old = m_model.task(*e);
            t.id = *e;
            if (!ast.desc)
                t.desc = old->desc;
            if (!(*old == t))
                fail(ast.name.pos, tr("task '%1' is already defined differently (%2)")
                                       .arg(t.name, inModel(tr("task"), *e)));
            defined.insert(t.name, t);
            continue;
        }
        t.id = nextId(L("Tasks"));
        check(ast.name.pos, m_model.checkTask(t));
        check(ast.name.pos, rows::insertTask(w, t));
        defined.insert(t.name, t);
        ++report.tasks;
    }
}

Result<Id> Loader::run(Writer &w)
{
    try {
        QElapsedTimer t;
        t.start();
        auto phase = [&](const char *name) {
            if (qEnvironmentVariableIsSet("SEMA_PROFILE"))
                qInfo("load: %-12s %6lld ms", name, t.restart());
        };
        loadTerms(w);
        phase("terms");
        loadPredicates(w);
        phase("predicates");
        loadGroups(w);
        phase("groups");
        const bool rebuildIndexes = isBulk();
        if (rebuildIndexes)
            for (const auto &[index, ddl] : schema::bulkIndexes())
                if (Status s = m_db.exec(QStringLiteral("DROP INDEX %1").arg(index)); !s)
                    throw Failure{s.error()};
        loadProps(w);
        phase("props");
        if (rebuildIndexes)
            for (const auto &[index, ddl] : schema::bulkIndexes())
                if (Status s = m_db.exec(ddl); !s)
                    throw Failure{s.error()};
        phase("indexes");
        loadRules(w);
        phase("rules");
        loadScripts(w);
        phase("scripts");
        loadTasks(w);
        phase("tasks");
    } catch (const Failure &f) {
        return Error{f.message};
    }
    return Id(0);
}

} // namespace

Result<LoadReport> load(Model &model, const Document &doc, bool journal)
{
    Loader loader(model, doc);
    Result<Edit> e = model.edit(
        QCoreApplication::translate("Loader", "Import %1").arg(doc.file),
        [&](Writer &w) { return loader.run(w); }, journal);
    if (!e)
        return Error{e.error()};
    loader.report.warnings = doc.warnings;
    loader.report.edit = std::move(e).value();
    return loader.report;
}

Result<LoadReport> loadFile(Model &model, const QString &path, bool journal)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return Error{QStringLiteral("%1: %2").arg(path, f.errorString())};
    const QByteArray bytes = f.readAll();
    QStringDecoder decoder(QStringDecoder::Utf8);
    const QString text = decoder(bytes);
    if (decoder.hasError())
        return Error{QCoreApplication::translate("Loader",
                                                 "%1: not valid UTF-8 text (the notation is UTF-8)")
                         .arg(path)};
    QElapsedTimer timer;
    timer.start();
    Result<Document> doc = parse(text, path);
    if (qEnvironmentVariableIsSet("SEMA_PROFILE"))
        qInfo("load: %-12s %6lld ms", "parse", timer.elapsed());
    if (!doc)
        return Error{doc.error()};
    return load(model, doc.value(), journal);
}

} // namespace sema::notation
