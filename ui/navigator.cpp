#include "navigator.h"

#include "document.h"
#include "icons.h"
#include "navigatorpage.h"
#include "termtreemodel.h"

#include <QLineEdit>
#include <QLocale>
#include <QMap>
#include <QSet>
#include <QStandardItemModel>
#include <QToolBox>
#include <QTreeView>
#include <QVBoxLayout>

#include <algorithm>

namespace sema::ui {

namespace {

// Matches whose paths the term filter loads into the tree; more matches than
// this and the user is asked to narrow the filter.
constexpr int MaxFilterPaths = 1000;

QStandardItem *elementItem(
    ElementKind kind, Id id, const QString &name, const QIcon &icon, const QString &display = {})
{
    auto *item = new QStandardItem(icon, display.isEmpty() ? name : display);
    item->setData(int(kind), ElementKindRole);
    item->setData(id, ElementIdRole);
    item->setData(name, ElementNameRole);
    item->setEditable(false);
    return item;
}

QStandardItem *headingItem(const QString &text, const QIcon &icon = {})
{
    auto *item = new QStandardItem(icon, text);
    item->setData(int(ElementKind::None), ElementKindRole);
    item->setEditable(false);
    item->setSelectable(false);
    QFont f = item->font();
    f.setBold(true);
    item->setFont(f);
    return item;
}

template<class T> void sortByName(QList<T> &list)
{
    const QCollator collator = Document::nameCollator();
    std::stable_sort(list.begin(), list.end(),
                     [&](const T &a, const T &b) { return collator.compare(a.name, b.name) < 0; });
}

QString predicateTypeTitle(int typeId, const QString &stored)
{
    switch (static_cast<PredicateType>(typeId)) {
    case PredicateType::Property:
        return Navigator::tr("Property");
    case PredicateType::Classification:
        return Navigator::tr("Classification");
    case PredicateType::State:
        return Navigator::tr("State");
    case PredicateType::Position:
        return Navigator::tr("Position");
    case PredicateType::PartOf:
        return Navigator::tr("Part of");
    }
    return stored.isEmpty() ? Navigator::tr("Type %1").arg(typeId) : stored;
}

QString ruleTypeTitle(int typeId)
{
    switch (static_cast<RuleType>(typeId)) {
    case RuleType::Logic:
        return Navigator::tr("Logic");
    case RuleType::Action:
        return Navigator::tr("Action");
    case RuleType::Event:
        return Navigator::tr("Event");
    }
    return Navigator::tr("Type %1").arg(typeId);
}

QString withCount(const QString &text, qint64 count)
{
    return QStringLiteral("%1 (%2)").arg(text, QLocale().toString(count));
}

QString tooltip(const QString &title, const QString &desc)
{
    QString tip = QStringLiteral("<b>%1</b>").arg(title.toHtmlEscaped());
    if (!desc.isEmpty())
        tip += QStringLiteral("<br>") + desc.toHtmlEscaped();
    return tip;
}

} // namespace

Navigator::Navigator(QWidget *parent)
    : QWidget(parent)
    , m_toolBox(new QToolBox(this))
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_toolBox);

    const QString placeholders[PageCount] = {tr("Filter terms"),   tr("Filter predicates"),
                                             tr("Filter groups"),  tr("Filter rules"),
                                             tr("Filter scripts"), tr("Filter tasks")};
    const QIcon icons[PageCount] = {Icons::typeTerm(), Icons::predicate(), Icons::group(),
                                    Icons::rules(),    Icons::script(),    Icons::task()};
    for (int p = 0; p < PageCount; ++p) {
        m_pages[p] = new NavigatorPage(placeholders[p], m_toolBox);
        m_pages[p]->setObjectName(QStringLiteral("navigatorPage%1").arg(p));
        m_toolBox->addItem(m_pages[p], icons[p], QString());
        connect(m_pages[p], &NavigatorPage::elementActivated, this, [this, p](const ElementRef &e) {
            if (currentPage() == p)
                Q_EMIT elementSelected(e);
        });
    }
    // Drag a term onto another to make it a subclass; Shift moves it instead.
    QTreeView *termView = m_pages[Terms]->view();
    termView->setDragDropMode(QAbstractItemView::DragDrop);
    termView->setDefaultDropAction(Qt::CopyAction);
    termView->setDropIndicatorShown(true);
    m_pages[Terms]->setPrepareFilter(
        [this](const QString &text) { return prepareTermFilter(text); });
    connect(m_toolBox, &QToolBox::currentChanged, this, [this](int p) {
        if (p < 0 || p >= PageCount)
            return;
        build(Page(p));
        Q_EMIT elementSelected(m_pages[p]->currentElement());
    });
    m_toolBox->setEnabled(false);
    updateTitles();
}

Navigator::~Navigator() = default;

void Navigator::setDocument(Document *document)
{
    for (int p = 0; p < PageCount; ++p) {
        m_pages[p]->setModel(nullptr);
        delete m_models[p];
        m_models[p] = nullptr;
        m_counts[p] = 0;
    }
    m_termModel = nullptr;
    m_document = document;
    if (m_document) {
        const Stats s = m_document->model().elementCounts();
        m_counts = {s.terms,   s.predicates, s.groups, s.rules[0] + s.rules[1] + s.rules[2],
                    s.scripts, s.tasks};
        build(Terms);
        build(currentPage());
    }
    m_toolBox->setEnabled(m_document != nullptr);
    updateTitles();
}

void Navigator::updateTitles()
{
    const QString titles[PageCount] = {tr("Terms"), tr("Predicates"), tr("Groups"),
                                       tr("Rules"), tr("Scripts"),    tr("Tasks")};
    for (int p = 0; p < PageCount; ++p)
        m_toolBox->setItemText(p, m_document ? withCount(titles[p], m_counts[p]) : titles[p]);
}

Navigator::Page Navigator::currentPage() const
{
    const int p = m_toolBox->currentIndex();
    return p >= 0 && p < PageCount ? Page(p) : Terms;
}

void Navigator::setCurrentPage(Page page)
{
    m_toolBox->setCurrentIndex(page);
}

ElementRef Navigator::currentElement() const
{
    return m_pages[currentPage()]->currentElement();
}

QAbstractItemModel *Navigator::model(Page page)
{
    build(page);
    return m_models[page];
}

void Navigator::build(Page page)
{
    if (!m_document || m_models[page])
        return;
    m_models[page] = create(page);
    m_pages[page]->setModel(m_models[page]);
}

QAbstractItemModel *Navigator::create(Page page)
{
    switch (page) {
    case Terms:
        m_termModel = new TermTreeModel(*m_document, this);
        connect(m_termModel, &TermTreeModel::superclassDropped, this,
                &Navigator::superclassDropped);
        return m_termModel;
    case Predicates:
        return buildPredicates();
    case Groups:
        return buildGroups();
    case Rules:
        return buildRules();
    case Scripts:
        return buildScripts();
    case Tasks:
        return buildTasks();
    case PageCount:
        break;
    }
    return nullptr;
}

void Navigator::refresh(Document::Parts changed)
{
    if (!m_document)
        return;
    using Part = Document::Part;
    const Document::Parts shows[PageCount] = {
        Part::TermNames | Part::Classification,
        Part::Predicates | Part::TermNames, // the slots' names in the tooltips
        Part::Groups | Part::Memberships,   // the counts
        Part::Rules,
        Part::Scripts,
        Part::Tasks,
    };
    const Stats s = m_document->model().elementCounts();
    m_counts = {s.terms,   s.predicates, s.groups, s.rules[0] + s.rules[1] + s.rules[2],
                s.scripts, s.tasks};
    updateTitles();
    for (int p = 0; p < PageCount; ++p) {
        if (!m_models[p] || !(changed & shows[p]))
            continue;
        NavigatorPage *page = m_pages[p];
        const NavigatorPage::ViewState state = page->saveState();
        const ElementRef current = page->currentElement();
        const QString filter = page->filterEdit()->text();
        QAbstractItemModel *old = m_models[p];
        m_models[p] = create(Page(p));
        page->setModel(m_models[p]);
        delete old;
        if (!filter.isEmpty()) {
            const QSignalBlocker quiet(page->filterEdit());
            page->filterEdit()->setText(filter);
            page->applyFilter();
        }
        // An element the edit moved (a term under another superclass) is followed to its
        // new row; one that went away leaves its nearest parent current. One the filter
        // now hides (renamed to a name it does not match) stays in the editor with no row
        // current: falling back to a parent would hand the user's next keys to another
        // element.
        if (page->restoreState(state, false) ||
            (p == currentPage() && !current.isNull() && selectElement(current)))
            continue;
        if (!filter.isEmpty() && !current.isNull() &&
            m_document->presence(current) == Document::Presence::Live)
            page->clearSelection(true);
        else
            page->restoreState(state, true);
    }
}

Navigator::Page Navigator::pageOf(ElementKind kind)
{
    switch (kind) {
    case ElementKind::Predicate:
        return Predicates;
    case ElementKind::Group:
        return Groups;
    case ElementKind::Rule:
        return Rules;
    case ElementKind::Script:
        return Scripts;
    case ElementKind::Task:
        return Tasks;
    case ElementKind::Term:
    case ElementKind::None:
        break;
    }
    return Terms;
}

bool Navigator::selectElement(const ElementRef &element, bool quietly)
{
    if (!m_document || element.isNull())
        return false;
    const Page page = pageOf(element.kind);
    setCurrentPage(page);
    build(page);
    if (page == Terms && m_termModel) {
        QSet<Id> path = m_document->termsAbove({element.id});
        path.insert(element.id);
        m_termModel->fetchWhere(path);
    }
    return m_pages[page]->selectElement(element, quietly);
}

void Navigator::focusFilter()
{
    QLineEdit *filter = m_pages[currentPage()]->filterEdit();
    filter->setFocus(Qt::ShortcutFocusReason);
    filter->selectAll();
}

NavigatorPage::FilterPlan Navigator::prepareTermFilter(const QString &text)
{
    if (!m_document || !m_termModel || text.isEmpty())
        return {};
    QList<Id> matches = m_document->termsMatching(text);
    if (matches.isEmpty())
        return {tr("No term matches “%1”.").arg(text), QSet<Id>{}};
    QString note = tr("%n term(s) match.", nullptr, int(matches.size()));
    if (matches.size() > MaxFilterPaths) {
        note = tr("%n terms match; the tree shows %1 of them. Type more to narrow it.", nullptr,
                  int(matches.size()))
                   .arg(MaxFilterPaths);
        matches.resize(MaxFilterPaths);
    }
    QSet<Id> shown = m_document->termsAbove(matches);
    for (Id m : std::as_const(matches))
        shown.insert(m);
    m_termModel->fetchWhere(shown);
    return {note, std::move(shown)};
}

QAbstractItemModel *Navigator::buildPredicates()
{
    auto *m = new QStandardItemModel(this);
    const QHash<int, QString> types = m_document->model().predicateTypes();
    QMap<int, QList<Predicate>> byType;
    for (const Predicate &p : m_document->model().predicates())
        byType[p.typeId] << p;
    for (auto it = byType.begin(); it != byType.end(); ++it) {
        sortByName(*it);
        QStandardItem *heading =
            headingItem(withCount(predicateTypeTitle(it.key(), types.value(it.key())), it->size()));
        for (const Predicate &p : std::as_const(*it)) {
            QStringList slots;
            for (Id s : p.slots)
                slots << m_document->termName(s);
            QStandardItem *item =
                elementItem(ElementKind::Predicate, p.id, p.name, Icons::predicate());
            item->setToolTip(tooltip(p.name + QLatin1Char('(') + slots.join(QStringLiteral(", ")) +
                                         QLatin1Char(')'),
                                     p.desc));
            heading->appendRow(item);
        }
        m->appendRow(heading);
    }
    return m;
}

QAbstractItemModel *Navigator::buildGroups()
{
    auto *m = new QStandardItemModel(this);
    const QHash<Id, int> &sizes = m_document->groupSizes();
    for (const Group &g : m_document->model().groups()) {
        const QString label = g.name.isEmpty() ? QString::number(g.id) : g.name;
        QStandardItem *item = elementItem(ElementKind::Group, g.id, label, Icons::group(),
                                          withCount(label, sizes.value(g.id)));
        item->setToolTip(tooltip(label, g.desc));
        m->appendRow(item);
    }
    return m;
}

QAbstractItemModel *Navigator::buildRules()
{
    auto *m = new QStandardItemModel(this);
    QMap<int, QList<Rule>> byType;
    for (const Rule &r : m_document->model().rules())
        byType[r.typeId] << r;
    for (auto it = byType.begin(); it != byType.end(); ++it) {
        sortByName(*it);
        QStandardItem *heading =
            headingItem(withCount(ruleTypeTitle(it.key()), it->size()), Icons::rule(it.key()));
        for (const Rule &r : std::as_const(*it)) {
            QStandardItem *item =
                elementItem(ElementKind::Rule, r.id, r.name, Icons::rule(r.typeId));
            item->setToolTip(tooltip(r.name, r.desc));
            heading->appendRow(item);
        }
        m->appendRow(heading);
    }
    return m;
}

QAbstractItemModel *Navigator::buildScripts()
{
    auto *m = new QStandardItemModel(this);
    QList<Script> scripts = m_document->model().scripts();
    sortByName(scripts);
    for (const Script &s : std::as_const(scripts)) {
        QStandardItem *item = elementItem(ElementKind::Script, s.id, s.name, Icons::script());
        item->setToolTip(tooltip(s.name, s.desc));
        m->appendRow(item);
    }
    return m;
}

QAbstractItemModel *Navigator::buildTasks()
{
    auto *m = new QStandardItemModel(this);
    QList<Task> tasks = m_document->model().tasks();
    sortByName(tasks);
    for (const Task &t : std::as_const(tasks)) {
        QStandardItem *item = elementItem(ElementKind::Task, t.id, t.name, Icons::task());
        item->setToolTip(tooltip(t.name, t.desc));
        m->appendRow(item);
    }
    return m;
}

} // namespace sema::ui
