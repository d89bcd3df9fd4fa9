#pragma once

// The loader's state, shared by loader.cpp (terms, predicates, groups, props)
// and loader_plans.cpp (rules, scripts, tasks). Internal to core/notation.

#include "model/rows.h"
#include "model/sqlutil.h"
#include "model/validation.h"
#include "notation/loader.h"
#include "notation/parser.h"
#include "notation/resolver.h"
#include "store/database.h"
#include "store/schema.h"
#include "store/writer.h"
#include "util/text.h"

#include <QElapsedTimer>
#include <QFile>
#include <QStringDecoder>

namespace sema::notation::detail {

// Where an element was first defined in the file, for conflict messages.
struct Seen
{
    Pos pos;
};

class Loader : public Resolver
{
    Q_DECLARE_TR_FUNCTIONS(Loader)

public:
    Loader(Model &m, const Document &doc)
        : Resolver(m, doc.file)
        , m_writable(m)
        , m_db(m.database())
        , m_doc(doc)
    {}
    Result<Id> run(Writer &w);
    LoadReport report;

private:
    Id nextId(const QString &table)
    {
        auto it = m_next.find(table);
        if (it == m_next.end()) {
            Result<Id> id = m_model.nextId(table);
            it = m_next.insert(table, id ? *id : 1);
        }
        return (*it)++;
    }
    QString inModel(const QString &what, Id id) const
    {
        return tr("%1 in %2 (%3)").arg(what, m_db.path()).arg(id);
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
    // The description of each name listed one or more times: the one given, and
    // an error when two entries give different ones.
    template<class Entry, class Get>
    QHash<QString, std::optional<QString>>
    mergedDescriptions(const QList<Entry> &entries, Get get, const QString &what) const
    {
        QHash<QString, std::pair<Pos, std::optional<QString>>> out;
        for (const Entry &e : entries) {
            const auto [name, desc] = get(e);
            auto it = out.find(name.text);
            if (it == out.end()) {
                out.insert(name.text, {name.pos, desc});
            } else if (desc) {
                if (it->second && *it->second != *desc)
                    fail(name.pos, tr("%1 '%2' is described differently at %3")
                                       .arg(what, name.text, here(it->first)));
                it->second = desc;
                it->first = name.pos;
            }
        }
        QHash<QString, std::optional<QString>> descs;
        for (auto it = out.cbegin(); it != out.cend(); ++it)
            descs.insert(it.key(), it->second);
        return descs;
    }
    void loadTerms(Writer &w);
    void loadPredicates(Writer &w);
    void loadGroups(Writer &w);
    void loadProps(Writer &w);
    void loadRules(Writer &w);
    void loadScripts(Writer &w);
    void loadTasks(Writer &w);
    Id prop(Writer &w, const FactAst &f);
    Id insertProp(Writer &w, Id predicate, const QList<Id> &terms);

    Model &m_writable; // the model's reads go through the Resolver's m_model
    Database &m_db;
    const Document &m_doc;
    QHash<QString, Id> m_next;
    QHash<QList<Id>, Id> m_props; // propKey -> id
    QHash<Id, QSet<Id>> m_ancestors;
    QHash<QString, Seen> m_seen; // kind:name -> first place in this file
    QSet<QString> m_new;         // kind:name created by this load
};

} // namespace sema::notation::detail
