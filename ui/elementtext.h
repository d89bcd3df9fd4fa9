#pragma once

#include "elementref.h"

#include <QCoreApplication>
#include <QString>

namespace sema::ui {

class Document;

// The text the details view shows for an element: the element in the paper's
// notation (rules, scripts and tasks exactly as notation::Printer writes them;
// terms, predicates and groups as their notation entries), followed for terms
// and predicates by what refers to them.
class ElementText final
{
    Q_DECLARE_TR_FUNCTIONS(ElementText)

public:
    explicit ElementText(const Document &document)
        : m_document(document)
    {}

    QString text(const ElementRef &element) const;
    // The name shown as the details title.
    QString title(const ElementRef &element) const;
    // One line under the title: the kind, the ID and facts about it.
    QString subtitle(const ElementRef &element) const;

    // Lists longer than this print their first entries and a count of the rest.
    static constexpr int MaxListed = 500;

private:
    QString term(Id id) const;
    QString predicate(Id id) const;
    QString group(Id id) const;
    QString termList(const QList<Id> &ids) const;
    QString factLines(const QList<Id> &props) const;
    QString memberships(Id propId) const;
    QString more(qsizetype shown, qsizetype total) const;

    const Document &m_document;
};

} // namespace sema::ui
