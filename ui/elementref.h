#pragma once

#include "model/types.h"

#include <QMetaType>
#include <QString>
#include <Qt>

namespace sema::ui {

// What the navigator can select and the details view can show.
enum class ElementKind { None, Term, Predicate, Group, Rule, Script, Task };

struct ElementRef
{
    ElementKind kind = ElementKind::None;
    Id id = 0;

    bool isNull() const { return kind == ElementKind::None; }
    friend bool operator==(const ElementRef &, const ElementRef &) = default;
};

// The table holding an element's own row: Terms, Predicates, …; empty for None.
inline QString tableOf(ElementKind kind)
{
    static const char *const names[] = {"",      "Terms",   "Predicates", "Groups",
                                        "Rules", "Scripts", "Tasks"};
    return QString::fromLatin1(names[int(kind)]);
}

// Item data roles shared by the navigator's models.
enum ItemRole {
    ElementKindRole = Qt::UserRole + 1, // int(ElementKind); None for a heading row
    ElementIdRole,                      // Id
    ElementNameRole,                    // the bare name, which the filter matches
    FirstModelRole,                     // a model's own roles start here
};

} // namespace sema::ui

Q_DECLARE_METATYPE(sema::ui::ElementRef)
