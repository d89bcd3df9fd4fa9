#include "elementeditor.h"

#include "document.h"
#include "elementtext.h"
#include "groupform.h"
#include "icons.h"
#include "notationpane.h"
#include "predicateform.h"
#include "ruleform.h"
#include "scriptform.h"
#include "taskform.h"
#include "termform.h"

#include <QApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QPointer>
#include <QScrollArea>
#include <QSplitter>
#include <QStackedWidget>
#include <QVBoxLayout>

namespace sema::ui {

namespace {

QIcon iconOf(const Document &doc, const ElementRef &e)
{
    switch (e.kind) {
    case ElementKind::Term:
        return !doc.hasSubclasses(e.id) ? Icons::constantTerm() : Icons::typeTerm();
    case ElementKind::Predicate:
        return Icons::predicate();
    case ElementKind::Group:
        return Icons::group();
    case ElementKind::Rule:
        if (std::optional<Rule> r = doc.model().rule(e.id))
            return Icons::rule(r->typeId);
        return Icons::rules();
    case ElementKind::Script:
        return Icons::script();
    case ElementKind::Task:
        return Icons::task();
    case ElementKind::None:
        break;
    }
    return {};
}

// The forms, one shown at a time. A stacked widget is as tall for a width as the
// tallest of its pages, hidden ones too: only the page shown counts, or a form
// with wrapped text makes every other one scroll.
class FormStack final : public QStackedWidget
{
public:
    using QStackedWidget::QStackedWidget;
    int heightForWidth(int width) const override
    {
        const QWidget *page = currentWidget();
        return page ? page->heightForWidth(width) : -1;
    }
};

} // namespace

ElementEditor::ElementEditor(QWidget *parent)
    : QWidget(parent)
    , m_icon(new QLabel(this))
    , m_title(new QLabel(this))
    , m_subtitle(new QLabel(this))
    , m_splitter(new QSplitter(Qt::Vertical, this))
    , m_formScroll(new QScrollArea(m_splitter))
    , m_forms(new FormStack(m_formScroll))
    , m_termForm(new TermForm(m_forms))
    , m_groupForm(new GroupForm(m_forms))
    , m_ruleForm(new RuleForm(m_forms))
    , m_predicateForm(new PredicateForm(m_forms))
    , m_scriptForm(new ScriptForm(m_forms))
    , m_taskForm(new TaskForm(m_forms))
    , m_notation(new NotationPane(m_splitter))
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(12, 10, 12, 12);
    layout->setSpacing(8);

    auto *header = new QHBoxLayout;
    header->setSpacing(10);
    m_icon->setFixedSize(32, 32);
    header->addWidget(m_icon, 0, Qt::AlignTop);
    auto *titles = new QVBoxLayout;
    titles->setSpacing(2);
    QFont titleFont = m_title->font();
    titleFont.setPointSizeF(titleFont.pointSizeF() * 1.35);
    titleFont.setBold(true);
    m_title->setFont(titleFont);
    m_title->setObjectName(QStringLiteral("elementTitle"));
    m_title->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_subtitle->setForegroundRole(QPalette::PlaceholderText);
    m_subtitle->setTextInteractionFlags(Qt::TextSelectableByMouse);
    titles->addWidget(m_title);
    titles->addWidget(m_subtitle);
    header->addLayout(titles, 1);
    layout->addLayout(header);

    for (ElementForm *form : forms())
        m_forms->addWidget(form);
    // The form scrolls when the window is small, instead of making the window's minimum tall.
    m_formScroll->setWidget(m_forms);
    m_formScroll->setWidgetResizable(true);
    m_formScroll->setFrameShape(QFrame::NoFrame);

    m_splitter->setChildrenCollapsible(false);
    m_splitter->setStretchFactor(0, 3);
    m_splitter->setStretchFactor(1, 2);
    layout->addWidget(m_splitter, 1);

    for (ElementForm *form : forms())
        connect(form, &ElementForm::openElement, this, &ElementEditor::openElement);
    connect(m_notation, &NotationPane::elementApplied, this, [this](const ElementRef &e) {
        if (!(e == m_element))
            Q_EMIT openElement(e);
    });
    // A field that takes the focus (the row + opened, a new parameter's type, a field a
    // problem names) may lie below what the pane shows: typing would go where the user
    // cannot see. Once the form is laid out again, it is scrolled into view.
    connect(qApp, &QApplication::focusChanged, this, [this](QWidget *, QWidget *now) {
        if (!now || !m_formScroll->widget() || !m_formScroll->widget()->isAncestorOf(now))
            return;
        QMetaObject::invokeMethod(
            this, [this, field = QPointer<QWidget>(now)] { revealFocus(field); },
            Qt::QueuedConnection);
    });
}

ElementEditor::~ElementEditor() = default;

void ElementEditor::setDocument(Document *document)
{
    m_document = document;
    m_element = {};
    for (ElementForm *form : forms())
        form->setDocument(document);
    m_notation->setDocument(document);
    refresh();
}

QList<ElementForm *> ElementEditor::forms() const
{
    return {m_termForm, m_groupForm, m_ruleForm, m_predicateForm, m_scriptForm, m_taskForm};
}

ElementForm *ElementEditor::currentForm() const
{
    switch (m_element.kind) {
    case ElementKind::Term:
        return m_termForm;
    case ElementKind::Group:
        return m_groupForm;
    case ElementKind::Rule:
        return m_ruleForm;
    case ElementKind::Predicate:
        return m_predicateForm;
    case ElementKind::Script:
        return m_scriptForm;
    case ElementKind::Task:
        return m_taskForm;
    default:
        return nullptr;
    }
}

void ElementEditor::showElement(const ElementRef &element)
{
    m_element = element;
    if (ElementForm *form = currentForm()) {
        form->showElement(element.id);
        // A stacked widget is as tall as its tallest page, hidden ones too: only the
        // page shown may ask for room, or a long plan makes every form scroll.
        for (int i = 0; i < m_forms->count(); ++i)
            m_forms->widget(i)->setSizePolicy(QSizePolicy::Preferred, m_forms->widget(i) == form
                                                                          ? QSizePolicy::Preferred
                                                                          : QSizePolicy::Ignored);
        m_forms->setCurrentWidget(form);
    }
    m_notation->showElement(element);
    layoutFor(element.kind, currentForm() != nullptr);
    refresh();
}

void ElementEditor::showNew(ElementKind kind, int ruleType)
{
    m_element = {};
    m_notation->showNew(kind, ruleType);
    m_icon->setPixmap(kind == ElementKind::Rule ? Icons::rule(ruleType).pixmap(32, 32) : QPixmap());
    m_title->setText(kind == ElementKind::Predicate ? tr("New predicate")
                     : kind == ElementKind::Rule    ? tr("New rule")
                     : kind == ElementKind::Script  ? tr("New script")
                                                    : tr("New task"));
    m_subtitle->setText(tr("Write it in the paper's notation; Ctrl+Enter creates it."));
    m_formScroll->hide();
}

void ElementEditor::layoutFor(ElementKind kind, bool hasForm)
{
    m_formScroll->setVisible(hasForm);
    if (!hasForm)
        return;
    splitFor(kind);
    // Shown the first time, the splitter and the form have their sizes once laid out.
    QMetaObject::invokeMethod(
        this,
        [this, kind] {
            QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
            if (m_element.kind == kind && currentForm() && m_formScroll->isVisible())
                splitFor(kind);
        },
        Qt::QueuedConnection);
}

void ElementEditor::splitFor(ElementKind kind)
{
    const int total = std::max(200, m_splitter->height() - m_splitter->handleWidth());
    // A term's text is a line or two; a rule's is the rule, as long as its form.
    int text = kind == ElementKind::Term   ? total / 4
               : kind == ElementKind::Rule ? total * 2 / 5
                                           : total / 3;
    // A rule's form as tall as it asks, down to a few lines of text: the selected
    // statement shows with its slots without scrolling (at 1280×800 too).
    int form = 0;
    if (ElementForm *f = currentForm(); f && kind == ElementKind::Rule) {
        // A layout in a page not shown (a tab's) keeps the hints it had when last shown:
        // asked again, the form's hint counts what its hidden pages hold now.
        for (QWidget *w : f->findChildren<QWidget *>())
            w->updateGeometry();
        form = f->sizeHint().height();
        if (f->hasHeightForWidth())
            form = std::max(form, f->heightForWidth(m_splitter->width()));
    }
    const int least = std::max(m_notation->minimumSizeHint().height(), total / 4);
    if (total - text < form)
        text = std::max(least, total - form);
    m_splitter->setSizes({total - text, text});
}

void ElementEditor::revealFocus(QWidget *field)
{
    if (!field || !field->hasFocus() || !field->isVisible())
        return;
    // A field just shown has its place once the layouts it is in have run.
    QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
    QWidget *viewport = m_formScroll->viewport();
    const QRect shown(field->mapTo(viewport, QPoint(0, 0)), field->size());
    // A list taller than the pane, clicked into, stays where the user sees it.
    if (viewport->rect().contains(shown) || shown.height() > viewport->height())
        return;
    m_formScroll->ensureWidgetVisible(field, 0, 12);
}

void ElementEditor::refresh()
{
    if (!m_document || m_element.isNull()) {
        m_title->clear();
        m_subtitle->clear();
        m_icon->clear();
        return;
    }
    const ElementText text(*m_document);
    m_icon->setPixmap(iconOf(*m_document, m_element).pixmap(32, 32));
    m_title->setText(text.title(m_element));
    m_subtitle->setText(text.subtitle(m_element));
    if (ElementForm *form = currentForm())
        form->refresh();
    m_notation->refresh();
}

void ElementEditor::focusField(const check::Field &field)
{
    if (ElementForm *form = currentForm(); form && form->focusField(field))
        return;
    m_notation->editor()->setFocus();
}

void ElementEditor::startRename()
{
    if (ElementForm *form = currentForm())
        form->startRename();
    else
        m_notation->editor()->setFocus();
}

} // namespace sema::ui
