#pragma once

#include "elementref.h"

#include <QWidget>

class QAction;
class QCheckBox;
class QEvent;
class QLabel;
class QShowEvent;
class QStandardItemModel;
class QToolButton;
class QTreeView;

namespace sema::ui {

class Document;

// The Change History dock: who changed what and when, of the whole model or of
// the element shown, read from the model's history table (core/model/history.h),
// which every client of a shared model writes to. Revert Change undoes an old
// change as a new edit of this window, itself undoable.
class ChangeHistoryWidget final : public QWidget
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(ChangeHistoryWidget)

public:
    // What first: a narrow dock still shows what each change did.
    enum Column { NumberColumn, WhatColumn, UserColumn, DateColumn, ColumnCount };
    enum Role { EntryIdRole = Qt::UserRole + 1, RevertibleRole };
    // The latest changes shown; the count says how many more there are.
    static constexpr int Shown = 1000;

    explicit ChangeHistoryWidget(QWidget *parent = nullptr);

    void setDocument(Document *document);
    // The element whose history "Current element only" shows.
    void setElement(const ElementRef &element);
    // Reads the history again: after an edit, an undo or another client's commit.
    void refresh();

    bool elementOnly() const;
    void setElementOnly(bool on);
    // The entry selected; 0: none.
    qint64 selectedEntry() const;

    QTreeView *view() const { return m_view; }
    QStandardItemModel *model() const { return m_model; }
    QAction *revertAction() const { return m_revertAction; }
    QLabel *summaryLabel() const { return m_summary; }

Q_SIGNALS:
    // Revert Change on the selected entry (the window makes the edit).
    void revertRequested(qint64 entry);

protected:
    void changeEvent(QEvent *event) override;
    void showEvent(QShowEvent *event) override;

private:
    void retranslate();
    void updateActions();

    QCheckBox *m_elementOnly;
    QLabel *m_summary;
    QAction *m_revertAction;
    QToolButton *m_revertButton;
    QTreeView *m_view;
    QStandardItemModel *m_model;
    Document *m_document = nullptr;
    ElementRef m_element;
    bool m_stale = false; // changed while hidden
};

} // namespace sema::ui
