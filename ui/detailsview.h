#pragma once

#include "elementref.h"

#include <QWidget>

class QLabel;
class QPlainTextEdit;
class QSortFilterProxyModel;
class QSplitter;
class QTableView;

namespace sema::ui {

class Document;
class GroupPropsModel;

// One element in detail: a title, a line about it, and its text in the
// paper's notation in a read-only monospace editor; a group also shows its
// props with their validity in a table.
class DetailsView final : public QWidget
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(DetailsView)

public:
    explicit DetailsView(QWidget *parent = nullptr);
    ~DetailsView() override;

    void setDocument(const Document *document);
    void showElement(const ElementRef &element);
    // Shows the current element again (after the notation language changed).
    void refresh();
    const ElementRef &element() const { return m_element; }

    QPlainTextEdit *textEdit() const { return m_text; }
    QTableView *propsTable() const { return m_table; }
    GroupPropsModel *propsModel() const { return m_props; }

private:
    const Document *m_document = nullptr;
    ElementRef m_element;
    QLabel *m_icon;
    QLabel *m_title;
    QLabel *m_subtitle;
    QSplitter *m_splitter;
    QPlainTextEdit *m_text;
    QTableView *m_table;
    GroupPropsModel *m_props;
    QSortFilterProxyModel *m_sortedProps;
};

} // namespace sema::ui
