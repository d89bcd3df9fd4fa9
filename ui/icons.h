#pragma once

#include <QIcon>

namespace sema::ui {

// The element icons of resources/icons, compiled into the library (qt_add_resources).
class Icons final
{
public:
    Icons() = delete;

    static QIcon app();
    static QIcon typeTerm();
    static QIcon constantTerm();
    static QIcon predicate();
    static QIcon group();
    static QIcon rules();
    static QIcon rule(int ruleTypeId); // Logic, Action, Event
    static QIcon script();
    static QIcon task();
};

} // namespace sema::ui
