#pragma once

#include <QObject>

namespace sema::ui {

// Ctrl+Z and Ctrl+Shift+Z in a window whose fields have undo of their own.
// A text field takes the keys only while it holds typing not yet recorded as an
// edit; otherwise they reach the window's Undo and Redo, as if the field were not
// there (a user who just renamed a term and presses Ctrl+Z expects the rename
// undone, not the letters). Spin boxes record every change at once and never
// keep the keys.
class FieldUndo final : public QObject
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(FieldUndo)

public:
    // Watches the shortcuts of widgets in window (installed on the application).
    explicit FieldUndo(QWidget *window);
    ~FieldUndo() override;

    // An edit was recorded: the focused field's typing is now part of it.
    void typingRecorded();

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    QWidget *m_window;
};

} // namespace sema::ui
