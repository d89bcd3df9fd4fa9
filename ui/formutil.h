#pragma once

#include "model/types.h"

#include <QFont>
#include <QString>

#include <functional>
#include <optional>

class QLabel;
class QScrollArea;
class QToolButton;
class QWidget;

namespace sema::ui {

class TermPicker;

// Small pieces the element forms share, so that they look and behave alike.
namespace form {

// The notation's font: facts read as the text pane prints them.
QFont monoFont();
// A flat tool button with a short text (↑, ↓, ✕) and the tooltip that says what it does.
QToolButton *toolButton(QWidget *parent, const QString &text, const QString &toolTip);
// A grey caption in a smaller font, for the notes under a section.
QLabel *caption(QWidget *parent, const QString &text = {});
// Shows text in a dock's message line: red for an error, grey otherwise.
void showMessage(QLabel *label, const QString &text, bool error);
// Scrolls the scroll area the widget is in (the editor's) so that it is visible.
void ensureVisible(QWidget *widget);

// Applies a picker's term when it names a candidate different from the stored
// one: on Enter, on a completion chosen, and when the picker loses the focus.
// Enter with text that names no candidate reports the picker's problem; losing
// the focus with such text puts the stored term back, so the form never shows
// a term the model does not hold.
void connectPicker(TermPicker *picker,
                   QWidget *context,
                   const std::function<std::optional<Id>()> &stored,
                   const std::function<void(Id)> &apply,
                   const std::function<void(const QString &)> &problem);

} // namespace form

} // namespace sema::ui
