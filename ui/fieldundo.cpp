#include "fieldundo.h"

#include <QAbstractSpinBox>
#include <QApplication>
#include <QKeyEvent>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QTextDocument>

namespace sema::ui {

namespace {

// Whether the focused widget should handle undo (or redo) itself.
bool fieldKeeps(QWidget *field, bool undo)
{
    if (qobject_cast<QAbstractSpinBox *>(field))
        return false;
    if (auto *line = qobject_cast<QLineEdit *>(field))
        return !line->isReadOnly() && line->isModified() &&
               (undo ? line->isUndoAvailable() : line->isRedoAvailable());
    if (auto *text = qobject_cast<QPlainTextEdit *>(field))
        return !text->isReadOnly() &&
               (undo ? text->document()->isUndoAvailable() : text->document()->isRedoAvailable());
    return true; // a widget we do not know keeps what it asks for
}

} // namespace

FieldUndo::FieldUndo(QWidget *window)
    : QObject(window)
    , m_window(window)
{
    qApp->installEventFilter(this);
}

FieldUndo::~FieldUndo() = default;

void FieldUndo::typingRecorded()
{
    if (auto *line = qobject_cast<QLineEdit *>(QApplication::focusWidget());
        line && line->window() == m_window)
        line->setModified(false);
}

bool FieldUndo::eventFilter(QObject *watched, QEvent *event)
{
    if (event->type() != QEvent::ShortcutOverride)
        return false;
    auto *widget = qobject_cast<QWidget *>(watched);
    if (!widget || widget != QApplication::focusWidget() || widget->window() != m_window)
        return false;
    auto *key = static_cast<QKeyEvent *>(event);
    const bool undo = key->matches(QKeySequence::Undo);
    if (!undo && !key->matches(QKeySequence::Redo))
        return false;
    if (fieldKeeps(widget, undo))
        return false;
    // Not accepted: the shortcut map hands the keys to the window's action.
    event->ignore();
    return true;
}

} // namespace sema::ui
