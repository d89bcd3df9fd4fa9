#include "notation/keywords.h"
#include "notation/loaderimpl.h"

namespace sema::notation {

namespace detail {

void Loader::loadTerms(Writer &w)
{
    QHash<QString, Term> existing;
    for (const Term &t : m_model.terms())
        existing.insert(t.name, t);
    for (auto it = existing.cbegin(); it != existing.cend(); ++it)
        m_terms.insert(it.key(), it->id);
    // A term may be listed more than once; its description is whichever entry gives one.
    const QHash<QString, std::optional<QString>> descs = mergedDescriptions(
        m_doc.terms, [](const TermAst &t) { return std::pair(t.name, t.desc); }, tr("term"));
    for (const TermAst &entry : m_doc.terms) {
        TermAst t = entry;
        t.desc = descs.value(t.name.text);
        const QString key = L("term:") + t.name.text;
        if (m_seen.contains(key))
            continue;
        m_seen.insert(key, {t.name.pos});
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
    for (const PredicateAst &p : m_doc.predicates) {
        Predicate def = predicate(p);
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
        m_seen.insert(key, {p.name.pos});
        if (auto e = m_predicates.find(def.name); e != m_predicates.end()) {
            if (!same(m_predicateDefs.value(*e)))
                fail(p.name.pos, tr("predicate '%1' is already defined differently (%2)")
                                     .arg(def.name, inModel(tr("predicate"), *e)));
            continue;
        }
        checkNewPredicate(p, def);
        def.id = nextId(L("Predicates"));
        check(p.name.pos, rows::insertPredicate(w, def));
        m_predicates.insert(def.name, def.id);
        m_predicateDefs.insert(def.id, def);
        ++report.predicates;
    }
    readClassification();
}

void Loader::loadGroups(Writer &w)
{
    QHash<QString, Group> existing;
    for (const Group &g : m_model.groups())
        existing.insert(g.name.isEmpty() ? QString::number(g.id) : g.name, g);
    const QHash<QString, std::optional<QString>> descs = mergedDescriptions(
        m_doc.groups, [](const GroupAst &g) { return std::pair(g.name, g.desc); }, tr("group"));
    for (const GroupAst &entry : m_doc.groups) {
        GroupAst g = entry;
        g.desc = descs.value(g.name.text);
        const QString key = L("group:") + g.name.text;
        if (m_seen.contains(key))
            continue;
        m_seen.insert(key, {g.name.pos});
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
    const auto [predicate, terms] = fact(f);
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
    QHash<QPair<Id, Id>, Pos> edgeAt; // where each new edge is written, to place a cycle
    auto edge = [&](Id predicate, const QList<Id> &terms, const Pos &pos) {
        if (m_props.contains(propKey(predicate, terms)))
            return;
        insertProp(w, predicate, terms);
        changed.insert(terms[0]);
        edgeAt.insert({terms[0], terms[1]}, pos);
    };
    for (const TermAst &t : m_doc.terms)
        for (const Name &p : t.parents) {
            const Id cls = classification(p.pos);
            edge(cls, {termId(t.name), termId(p)}, p.pos);
        }
    for (const FactAst *f : std::as_const(all)) {
        // Only classification facts are resolved here; the rest once, below.
        if (!f->isClassification) {
            auto it = m_predicates.constFind(f->predicate.text);
            if (it == m_predicates.cend() ||
                m_predicateDefs.value(*it).typeId != int(PredicateType::Classification))
                continue;
        }
        const auto [predicate, terms] = fact(*f);
        edge(predicate, terms, f->pos);
    }
    QElapsedTimer t;
    t.start();
    QList<Id> cycle;
    if (Status s = m_writable.closureRebuild(w, changed, &cycle); !s) {
        // Point at an edge of the cycle that this file adds.
        for (qsizetype i = 0; i + 1 < cycle.size(); ++i)
            if (auto at = edgeAt.find({cycle[i], cycle[i + 1]}); at != edgeAt.end())
                fail(*at, s.error());
        throw Failure{m_doc.file + QStringLiteral(": ") + s.error()};
    }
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

} // namespace detail

using detail::Loader;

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

Result<QString> readTextFile(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return Error{QStringLiteral("%1: %2").arg(path, f.errorString())};
    const QByteArray bytes = f.readAll();
    QStringDecoder decoder(QStringDecoder::Utf8);
    QString text = decoder(bytes);
    if (decoder.hasError())
        return Error{QCoreApplication::translate("Loader",
                                                 "%1: not valid UTF-8 text (the notation is UTF-8)")
                         .arg(path)};
    return text;
}

Result<LoadReport> loadFile(Model &model, const QString &path, bool journal)
{
    const Result<QString> text = readTextFile(path);
    if (!text)
        return Error{text.error()};
    QElapsedTimer timer;
    timer.start();
    Result<Document> doc = parse(*text, path);
    if (qEnvironmentVariableIsSet("SEMA_PROFILE"))
        qInfo("load: %-12s %6lld ms", "parse", timer.elapsed());
    if (!doc)
        return Error{doc.error()};
    return load(model, doc.value(), journal);
}

} // namespace sema::notation
