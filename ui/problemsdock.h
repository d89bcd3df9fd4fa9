#pragma once

#include "check/diagnostic.h"
#include "workerthreads.h"

#include <QString>
#include <QWidget>

class QComboBox;
class QEvent;
class QLabel;
class QLineEdit;
class QModelIndex;
class QProgressBar;
class QPushButton;
class QSortFilterProxyModel;
class QToolButton;
class QTreeView;

// The header, not a forward declaration of the template: lupdate (Qt 6.4) loses the
// namespace of the classes below after one, and their strings would never be translated.
#include "util/result.h"

namespace sema {
struct ChangeSet;
namespace check {
class Checker;
}
} // namespace sema

namespace sema::ui {

class ProblemsModel;
class ProblemsFilter;

// The contents of the Problems dock: the checker's live diagnostics, filtered
// by severity, element kind and text. A full check runs on a worker thread
// with its own read-only connection (QtSql connections belong to the thread
// that made them; the file is in WAL mode, so it reads while the GUI writes);
// after that every edit is checked incrementally on the GUI thread.
class ProblemsWidget final : public QWidget
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(ProblemsWidget)

public:
    explicit ProblemsWidget(QWidget *parent = nullptr);
    // Cancels a running check and waits for its thread: none outlives the widget.
    ~ProblemsWidget() override;

    // Checks the whole file in the background; a check already running is
    // cancelled. The list shown stays (kept up to date by applyEdit) until the
    // new result replaces it, unless the file is another one.
    void startFullCheck(const QString &databasePath);
    // After an edit (forward) or its undo (backward) has been written.
    void applyEdit(const ChangeSet &changes, bool forward);
    // The model was closed: cancels and joins any check, empties the list.
    void clear();
    // What the Cancel button does.
    void cancelFullCheck();
    bool isChecking() const { return m_current != 0; }
    // Worker threads not yet joined: a cancelled run is joined when it stops.
    int workerCount() const { return m_workers.count(); }

    ProblemsModel *model() const { return m_model; }
    QSortFilterProxyModel *proxy() const;
    QTreeView *view() const { return m_view; }
    QToolButton *errorsButton() const { return m_errors; }
    QToolButton *warningsButton() const { return m_warnings; }
    QComboBox *kindCombo() const { return m_kind; }
    QLineEdit *filterEdit() const { return m_filter; }
    QProgressBar *progressBar() const { return m_progress; }
    QLabel *messageLabel() const { return m_message; }

Q_SIGNALS:
    // Double-click or Enter on a row: the editor shows that element and part.
    void problemActivated(sema::check::ElementRef element, sema::check::Field field);
    void countsChanged(int errors, int warnings);
    // A full check ended: ok is false when it failed or was cancelled.
    void fullCheckFinished(bool ok);

protected:
    void changeEvent(QEvent *event) override;

private:
    void launch();
    void onProgress(quint64 id, int percent);
    void onFinished(quint64 id, Result<check::Checker> &result, bool cancelled);
    void reap(quint64 id);
    void cancelAll(bool join);
    void setChecking(bool checking);
    void showMessage(const QString &text, bool error);
    void updateCounts();
    void retranslate();
    void activate(const QModelIndex &index);

    ProblemsModel *m_model;
    ProblemsFilter *m_proxy;
    QToolButton *m_errors;
    QToolButton *m_warnings;
    QComboBox *m_kind;
    QLineEdit *m_filter;
    QProgressBar *m_progress;
    QPushButton *m_cancel;
    QLabel *m_message;
    QTreeView *m_view;

    QString m_path;
    WorkerThreads m_workers;
    quint64 m_current = 0; // the run whose result will be shown; 0: none
    int m_shownCounts[2] = {-1, -1};
};

} // namespace sema::ui
