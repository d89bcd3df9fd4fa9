#pragma once

#include "elementref.h"

#include <QCoreApplication>
#include <QString>

namespace sema::ui {

class Document;

// The editor's heading for an element: its name, and a line about it (the
// kind, the ID and facts about it).
class ElementText final
{
    Q_DECLARE_TR_FUNCTIONS(ElementText)

public:
    explicit ElementText(const Document &document)
        : m_document(document)
    {}

    QString title(const ElementRef &element) const;
    QString subtitle(const ElementRef &element) const;

private:
    const Document &m_document;
};

} // namespace sema::ui
