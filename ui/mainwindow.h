#pragma once

#include "elementref.h"
#include "util/result.h"

#include <QMainWindow>

#include <memory>

class QAction;
class QDockWidget;
class QLabel;
class QMenu;
class QMimeData;
class QStackedWidget;

namespace sema::ui {

class DetailsView;
class Document;
class Navigator;
class SummaryView;

// The editor's main window. For this milestone it shows one model read-only:
// the navigator dock on the left, the summary or the selected element in the
// middle. Window geometry, dock layout and recent files persist in QSettings.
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

    Document *document() const { return m_document.get(); }
    Navigator *navigator() const { return m_navigator; }
    SummaryView *summaryView() const { return m_summary; }
    DetailsView *detailsView() const { return m_details; }
    QStringList recentFiles() const;

    static constexpr int MaxRecentFiles = 8;
    // Files the window accepts when dropped on it.
    static bool isModelFileName(const QString &path);

protected:
    void closeEvent(QCloseEvent *event) override;
    void dragEnterEvent(QDragEnterEvent *event) override;
    void dropEvent(QDropEvent *event) override;

private:
    void createActions();
    void createMenus();
    void readSettings();
    void writeSettings() const;
    void showOpenDialog();
    void showAbout();
    void addRecentFile(const QString &path);
    void updateRecentFilesMenu();
    void updateTitle();
    void showElement(const ElementRef &element);
    void setEnglishNotation(bool english);
    static QString droppedModelFile(const QMimeData *mime);

    std::unique_ptr<Document> m_document;
    Navigator *m_navigator;
    QDockWidget *m_navigatorDock;
    QStackedWidget *m_central;
    SummaryView *m_summary;
    DetailsView *m_details;
    QLabel *m_readOnlyLabel;

    QAction *m_openAction = nullptr;
    QAction *m_closeAction = nullptr;
    QAction *m_reloadAction = nullptr;
    QAction *m_quitAction = nullptr;
    QAction *m_englishNotationAction = nullptr;
    QAction *m_clearRecentAction = nullptr;
    QAction *m_aboutAction = nullptr;
    QAction *m_aboutQtAction = nullptr;
    QMenu *m_recentMenu = nullptr;
    ElementRef m_pendingElement;
    bool m_showingElement = false;
};

} // namespace sema::ui
