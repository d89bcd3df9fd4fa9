#pragma once

#include "diagnostic.h"
#include "mirror.h"

#include <QCoreApplication>

#include <functional>

namespace sema {

class Database;
struct ChangeSet;

namespace check {

// The consistency checks of a whole model (docs/checks.md). Reads the model
// once, checks all of it, and after each edit re-checks only what the edit's
// journal can affect, reporting the diagnostics that appeared and went away.
class Checker final
{
    Q_DECLARE_TR_FUNCTIONS(Checks)

public:
    // progress(percent) is called now and then on this thread; returning false
    // cancels the check, which then fails with "the check was cancelled".
    using Progress = std::function<bool(int percent)>;
    static Result<Checker> run(const Database &db, const Progress &progress = {});

    struct Delta
    {
        QList<Diagnostic> added, removed;
        bool isEmpty() const { return added.isEmpty() && removed.isEmpty(); }
    };
    // After an edit (forward) or its undo (backward).
    Delta update(const ChangeSet &changes, bool forward = true);

    // Every diagnostic, in a stable order (element, field, check).
    QList<Diagnostic> diagnostics() const;
    QList<Diagnostic> diagnostics(const ElementRef &element) const
    {
        return m_byOwner.value(element);
    }
    int count(Severity severity) const;
    // The errors that refuse a robot export: those the export does not repair
    // itself (the robot would act on them), in diagnostics() order.
    QList<Diagnostic> exportBlockers() const;
    const Mirror &mirror() const { return m_mirror; }

    // Texts, made now: current names, current language.
    QString message(const Diagnostic &d) const;
    QString fix(const Diagnostic &d) const;      // empty when there is none
    QString location(const Diagnostic &d) const; // "Terms 17 «Шкаф»"
    QString elementName(const ElementRef &e) const;
    // "slot 2", "step 3", "TermCount", …; empty for the whole element. Column
    // names stay as they are; translated, the words around them are in the
    // current language (for people), otherwise English (for JSON and scripts).
    static QString fieldText(Kind kind, const Field &f, bool translated = false);
    static QString kindName(Kind kind); // "term", "prop", … (stable, for JSON)

private:
    explicit Checker(Mirror mirror);
    bool checkAll(const Progress &progress = {}); // false: cancelled
    QList<Diagnostic> checkOne(const ElementRef &e) const;
    QSet<ElementRef> affected(const Touched &t) const;
    static bool recheckEverything(const Touched &t);
    Delta recheck(const QSet<ElementRef> &owners);
    QString render(const Arg &a) const;
    QString fill(const char *text, const Diagnostic &d) const;

    Mirror m_mirror;
    QHash<ElementRef, QList<Diagnostic>> m_byOwner;
};

} // namespace check
} // namespace sema
