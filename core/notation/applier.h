#pragma once

// The edits one element's text asks for, shared by applyDefinition (which
// makes them) and checkDefinition (which only checks them). Internal to
// core/notation.

#include "notation/apply.h"
#include "notation/resolver.h"

#include <functional>

namespace sema::notation::detail {

// The model's own wording (and translation) for what is checked here before the model does.
inline QString modelTr(const char *text)
{
    return QCoreApplication::translate("Model", text);
}

// Reads one element's text and makes (or, without a writable model, only
// checks) the edits that turn the element into what the text says.
class Applier final : public Resolver
{
    Q_DECLARE_TR_FUNCTIONS(Notation)

public:
    Applier(const Model &m, Model *write, ElementType type, Id id, const Document &doc)
        : Resolver(m, QString())
        , m_write(write)
        , m_type(type)
        , m_id(id)
        , m_doc(doc)
    {}

    // The element's ID (0 for a new one in a check); fills description and changes.
    Result<Id> run();

    QString description;   // for the undo history
    int changes = 0;       // the edits made, or that a write would make
    QStringList performed; // their descriptions (write mode)

private:
    // One edit: made, or in a check, the model's checks of it that can run without writing.
    Id step(const Pos &p,
            const std::function<Result<Edit>()> &edit,
            const std::function<Status()> &check = {})
    {
        ++changes;
        if (!m_write) {
            if (check)
                this->check(p, check());
            return 0;
        }
        Result<Edit> e = edit();
        if (!e)
            fail(p, e.error());
        performed << e->description;
        return e->id;
    }
    template<class T> T live(std::optional<T> element, const char *none) const
    {
        if (!element || element->deleted)
            throw Failure{modelTr(none).arg(m_id)};
        return *element;
    }
    void describe(const QString &change, const QString &create, const QString &name)
    {
        description = (m_id ? change : create).arg(name);
    }
    // The ID a new element will get: its own name may be used before it exists.
    Id nextId(const char *table) const
    {
        Result<Id> id = m_model.nextId(QString::fromLatin1(table));
        if (!id)
            throw Failure{id.error()};
        return *id;
    }
    void expectId(Id made, Id predicted) const
    {
        if (m_write && made != predicted)
            throw Failure{QStringLiteral("internal: the new element got ID %1, not %2")
                              .arg(made)
                              .arg(predicted)};
    }

    Id prop(Id predicate, const QList<Id> &terms, const Pos &p);
    Id prop(const FactAst &f)
    {
        const auto [predicate, terms] = fact(f);
        return prop(predicate, terms, f.pos);
    }
    // In a check, facts with no prop yet (placeholder IDs) are left to the write.
    static QList<ScriptFact> existing(QList<ScriptFact> facts)
    {
        facts.removeIf([](const ScriptFact &f) { return f.propId < 0; });
        return facts;
    }
    void noDuplicates(const QString &script, int step, const QList<FactAst> &facts) const;

    Id applyTerm();
    Id applyPredicate();
    Id applyGroup();
    Id applyRule();
    Id applyScript();
    Id applyTask();

    Model *m_write;
    ElementType m_type;
    Id m_id;
    const Document &m_doc;
    QHash<QList<Id>, Id> m_placeholders; // in a check: the props a write would create
};

} // namespace sema::notation::detail
