#pragma once

#include "check/diagnostic.h"
#include "document.h"
#include "elementref.h"
#include "util/result.h"

#include <QMainWindow>

#include <memory>

class QAction;
class QDockWidget;
class QFrame;
class QLabel;
class QMenu;
class QMimeData;
class QPushButton;
class QStackedWidget;
class QTimer;
class QUndoGroup;
class QUndoView;

namespace sema {
struct ChangeSet;
}

namespace sema::ui {

class ClassGraphWidget;
class PlanDebugger;
class ElementEditor;
class FieldUndo;
class Navigator;
class ProblemsWidget;
class SummaryView;
class TableInspector;
class TasksWidget;
class ChangeHistoryWidget;

// The editor's main window: the navigator on the left, the selected element's
// editor in the middle, the Problems, Tables and Tasks docks at the bottom, the
// Graph and Undo History docks on the right. Every edit is committed to the
// file as it is made and can be undone; window layout, recent files and
// preferences persist in QSettings.
class MainWindow final : public QMainWindow
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(MainWindow)

public:
    explicit MainWindow(QWidget *parent = nullptr);
    ~MainWindow() override;

    // Opens a model; on failure says why in a message box and keeps the open model.
    bool openFile(const QString &path);
    // Opens a model without any dialog; the error is the core's message.
    Status loadFile(const QString &path);
    // Opens the model that was open when Sema last quit, if it still exists.
    bool openLastFile();
    void closeFile();
    // Makes a new empty model at path (which must not exist) and opens it.
    Status newFile(const QString &path);
    // Loads a notation file into the open model as one undoable edit.
    Status importNotation(const QString &path);
    Status exportNotation(const QString &path);
    // Refuses while the model has errors the export does not repair (as
    // sema-cli does), unless force; exportRobotDialog asks the user first.
    Status exportRobot(const QString &path, bool force = false);
    // Those errors as "location: message" lines, from the Problems dock's live
    // check, or from a check made now while the first one still runs.
    Result<QStringList> exportBlockers() const;
    // Copies a paper-schema file to a new Sema model at path and opens that.
    Status saveAsSemaModel(const QString &path);

    Document *document() const { return m_document.get(); }
    Navigator *navigator() const { return m_navigator; }
    SummaryView *summaryView() const { return m_summary; }
    ElementEditor *editor() const { return m_editor; }
    ProblemsWidget *problems() const { return m_problems; }
    TasksWidget *tasks() const { return m_tasks; }
    ChangeHistoryWidget *changeHistory() const { return m_changeHistory; }
    ClassGraphWidget *graph() const { return m_graph; }
    TableInspector *tables() const { return m_tables; }
    PlanDebugger *planDebugger() const { return m_planDebugger; }
    // Shows the plan debugger's window, raised; with a task, planning for it.
    void showPlanDebugger(Id task = 0);
    QUndoGroup *undoGroup() const { return m_undoGroup; }
    QFrame *readOnlyBanner() const { return m_banner; }
    QStringList recentFiles() const;
    // The element shown in the editor; null when the summary is shown.
    ElementRef currentElement() const;
    // Shows an element: in the navigator, the editor and the graph; recorded in
    // the history that Alt+Left and Alt+Right walk.
    void openElement(const ElementRef &element);
    void goBack();
    void goForward();
    // Soft-deletes the element shown (undoable).
    bool deleteCurrentElement();
    // Opens the element a diagnostic is about, with the offending field focused.
    void openProblem(const check::ElementRef &element, const check::Field &field);

    static constexpr int MaxRecentFiles = 8;
    // Files the window accepts when dropped on it.
    static bool isModelFileName(const QString &path);

protected:
    void closeEvent(QCloseEvent *event) override;
    void dragEnterEvent(QDragEnterEvent *event) override;
    void dropEvent(QDropEvent *event) override;

private:
    static constexpr int StatusMessageMs = 6000; // how long a status message stays
    static constexpr int ExternalCheckMs = 1000; // how often to look for other programs' edits
    void createActions();
    void createFileActions();
    void createEditActions();
    void createMenus();
    void createDocks();
    QDockWidget *
    addDock(QWidget *widget, const QString &title, const QString &name, Qt::DockWidgetArea area);
    void readSettings();
    void writeSettings() const;
    void applyPreferences();
    void showOpenDialog();
    void showOpenServerDialog();
    void lookForExternalChanges();
    void showNewDialog();
    void showImportDialog();
    void showExportNotationDialog();
    void showExportRobotDialog();
    // Asks before exporting a model with errors; true to export.
    bool confirmExportDespiteErrors();
    void showInGraph(const ElementRef &element);
    void showSaveAsSemaDialog();
    void showSettings();
    void showAbout();
    void showError(const QString &title, const QString &text, const QString &detail);
    void addRecentFile(const QString &path);
    void updateRecentFilesMenu();
    void updateTitle();
    void updateActions();
    void setDocument(std::unique_ptr<Document> document);
    void showElement(const ElementRef &element);
    void onDocumentChanged(const ChangeSet &changes, bool forward);
    void onExternalChange();
    void scheduleRefresh();
    void refreshViews();
    void followInNavigator();
    void onSuperclassDropped(Id child, Id oldParent, Id parent, bool move);
    // Revert Change in the Change History dock: an old change undone as a new edit.
    void revertChange(qint64 entry);
    void createElement(ElementKind kind);
    // A predicate, rule, script or task: its template in the text pane.
    void writeNewElement(ElementKind kind, int ruleType = 0);
    void setEnglishNotation(bool english);
    static QString droppedModelFile(const QMimeData *mime);
    // The core's wait notice and password prompt, given to the windows' models.
    static void installDatabaseHooks();

    std::unique_ptr<Document> m_document;
    Navigator *m_navigator;
    QDockWidget *m_navigatorDock = nullptr;
    QWidget *m_centralArea;
    QFrame *m_banner;
    QLabel *m_bannerText;
    QPushButton *m_bannerButton;
    QStackedWidget *m_central;
    SummaryView *m_summary;
    ElementEditor *m_editor;
    ProblemsWidget *m_problems;
    TasksWidget *m_tasks;
    ClassGraphWidget *m_graph;
    TableInspector *m_tables;
    QUndoGroup *m_undoGroup;
    QUndoView *m_undoView;
    ChangeHistoryWidget *m_changeHistory;
    FieldUndo *m_fieldUndo;
    QList<QDockWidget *> m_docks;
    QLabel *m_readOnlyLabel;
    QLabel *m_problemCounts;
    QLabel *m_taskCounts;
    PlanDebugger *m_planDebugger;

    QAction *m_newAction = nullptr;
    QAction *m_openAction = nullptr;
    QAction *m_openServerAction = nullptr;
    QAction *m_closeAction = nullptr;
    QAction *m_reloadAction = nullptr;
    QAction *m_importAction = nullptr;
    QAction *m_exportNotationAction = nullptr;
    QAction *m_exportRobotAction = nullptr;
    QAction *m_saveAsSemaAction = nullptr;
    QAction *m_quitAction = nullptr;
    QAction *m_undoAction = nullptr;
    QAction *m_redoAction = nullptr;
    QAction *m_renameAction = nullptr;
    QAction *m_deleteAction = nullptr;
    QAction *m_findAction = nullptr;
    QAction *m_backAction = nullptr;
    QAction *m_forwardAction = nullptr;
    QAction *m_newTermAction = nullptr;
    QAction *m_newGroupAction = nullptr;
    QList<QAction *> m_newInTextActions;
    QAction *m_recheckAction = nullptr;
    QAction *m_planDebuggerAction = nullptr;
    QAction *m_settingsAction = nullptr;
    QAction *m_englishNotationAction = nullptr;
    QAction *m_clearRecentAction = nullptr;
    QAction *m_aboutAction = nullptr;
    QAction *m_aboutQtAction = nullptr;
    QMenu *m_recentMenu = nullptr;
    ElementRef m_pendingElement;
    bool m_showingElement = false;
    bool m_refreshPending = false;
    QTimer *m_externalCheck = nullptr;
    bool m_recheckWhenDone = false; // another program wrote while the full check ran
    Document::Parts m_changedParts; // since the last refresh
    QList<ElementRef> m_history;
    qsizetype m_historyPos = -1;
    bool m_walkingHistory = false;
};

} // namespace sema::ui
