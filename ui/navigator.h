#pragma once

#include "document.h"
#include "elementref.h"
#include "navigatorpage.h"

#include <QWidget>

#include <array>

class QAbstractItemModel;
class QToolBox;

namespace sema::ui {

class Document;
class TermTreeModel;

// The model's elements by kind, one filterable list each: the terms as the
// classification tree, predicates by type, groups, rules by type, scripts and
// tasks. Only the term tree is read when a model opens; every other list is
// read the first time it is shown.
class Navigator final : public QWidget
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(Navigator)

public:
    enum Page { Terms, Predicates, Groups, Rules, Scripts, Tasks, PageCount };

    explicit Navigator(QWidget *parent = nullptr);
    ~Navigator() override;

    // The navigator does not own the document; nullptr empties it.
    void setDocument(Document *document);

    NavigatorPage *page(Page page) const { return m_pages[page]; }
    // The page's source model, read now if it was not yet.
    QAbstractItemModel *model(Page page);
    TermTreeModel *termModel() const { return m_termModel; }
    Page currentPage() const;
    void setCurrentPage(Page page);
    ElementRef currentElement() const;
    static Page pageOf(ElementKind kind);

    // Reads the lists again after the model changed, keeping what is open,
    // the current row and the filter: those the changed parts show.
    void refresh(Document::Parts changed = Document::Part::Everything);
    // Shows the element: its page, its row (reading the term tree down to it);
    // quietly: without telling the editor, which shows it already.
    bool selectElement(const ElementRef &element, bool quietly = false);
    // Ctrl+F: the current page's filter.
    void focusFilter();

Q_SIGNALS:
    void elementSelected(const sema::ui::ElementRef &element);
    // A term dropped on another: add child → parent as a superclass, or (move)
    // also remove child → oldParent. The window makes the edit.
    void superclassDropped(sema::Id child, sema::Id oldParent, sema::Id parent, bool move);

private:
    void build(Page page);
    QAbstractItemModel *create(Page page);
    void updateTitles();
    NavigatorPage::FilterPlan prepareTermFilter(const QString &text);
    // In the model and not deleted, whether or not a filter shows it.
    QAbstractItemModel *buildPredicates();
    QAbstractItemModel *buildGroups();
    QAbstractItemModel *buildRules();
    QAbstractItemModel *buildScripts();
    QAbstractItemModel *buildTasks();

    QToolBox *m_toolBox;
    std::array<NavigatorPage *, PageCount> m_pages{};
    std::array<QAbstractItemModel *, PageCount> m_models{};
    std::array<qint64, PageCount> m_counts{};
    TermTreeModel *m_termModel = nullptr;
    Document *m_document = nullptr;
};

} // namespace sema::ui
