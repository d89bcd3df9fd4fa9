#include "factlist.h"

#include "document.h"
#include "factpicker.h"
#include "formutil.h"

#include <QCheckBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QToolButton>
#include <QVBoxLayout>

namespace sema::ui {

FactList::FactList(QWidget *parent)
    : QWidget(parent)
    , m_rowsLayout(new QVBoxLayout)
    , m_empty(form::caption(this, tr("No facts.")))
    , m_picker(new FactPicker(this))
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(4);
    m_rowsLayout->setContentsMargins(0, 0, 0, 0);
    m_rowsLayout->setSpacing(0);
    layout->addLayout(m_rowsLayout);
    layout->addWidget(m_empty);
    layout->addWidget(m_picker);
    m_picker->setAddText(tr("Add Fact"));
    connect(m_picker, &FactPicker::factChosen, this, &FactList::factChosen);
}

FactList::~FactList() = default;

void FactList::setDocument(const Document *document)
{
    m_document = document;
    m_picker->setDocument(document);
}

FactList::Row FactList::makeRow()
{
    Row r;
    r.widget = new QWidget(this);
    auto *h = new QHBoxLayout(r.widget);
    h->setContentsMargins(2, 1, 0, 1);
    h->setSpacing(6);
    r.text = new QLabel(r.widget);
    r.text->setFont(form::monoFont());
    r.text->setTextInteractionFlags(Qt::TextSelectableByMouse);
    // A long fact wraps after its commas instead of widening the form.
    r.text->setWordWrap(true);
    r.control = new QCheckBox(tr("control"), r.widget);
    r.control->setToolTip(
        tr("A control fact (* in the notation): also watched during the next step"));
    r.remove = form::toolButton(r.widget, QStringLiteral("✕"), tr("Remove this fact"));
    h->addWidget(r.text, 1);
    h->addWidget(r.control);
    h->addWidget(r.remove);
    // The row's place, not a fact ID, identifies it: the same fact could not
    // be listed twice anyway, and the form edits by position.
    QWidget *w = r.widget;
    connect(r.control, &QCheckBox::toggled, this, [this, w](bool on) {
        for (int i = 0; i < m_rows.size(); ++i)
            if (m_rows[i].widget == w)
                Q_EMIT controlToggled(i, on);
    });
    connect(r.remove, &QToolButton::clicked, this, [this, w] {
        for (int i = 0; i < m_rows.size(); ++i)
            if (m_rows[i].widget == w)
                Q_EMIT removeRequested(i);
    });
    m_rowsLayout->addWidget(r.widget);
    return r;
}

void FactList::setFacts(const QList<ScriptFact> &facts)
{
    m_facts = facts;
    while (m_rows.size() > facts.size()) {
        // Later: the row's own button may be what asked for this.
        QWidget *gone = m_rows.takeLast().widget;
        gone->hide();
        gone->deleteLater();
    }
    while (m_rows.size() < facts.size())
        m_rows << makeRow();
    for (qsizetype i = 0; i < facts.size(); ++i) {
        const Row &r = m_rows[i];
        const QString text = m_document ? m_document->factText(facts[i].propId) : QString();
        r.text->setText(text);
        r.text->setToolTip(text);
        const QSignalBlocker blocker(r.control);
        r.control->setChecked(facts[i].control);
        r.control->setVisible(m_controlShown);
        r.control->setEnabled(m_editable);
        r.remove->setEnabled(m_editable);
    }
    m_empty->setVisible(facts.isEmpty());
}

void FactList::setControlShown(bool shown)
{
    m_controlShown = shown;
    for (const Row &r : std::as_const(m_rows))
        r.control->setVisible(shown);
}

void FactList::setEditable(bool editable)
{
    m_editable = editable;
    m_picker->setVisible(editable);
    for (const Row &r : std::as_const(m_rows)) {
        r.control->setEnabled(editable);
        r.remove->setEnabled(editable);
    }
}

void FactList::setEmptyText(const QString &text)
{
    m_empty->setText(text);
}

bool FactList::focusRow(int row)
{
    if (row < 0 || row >= m_rows.size())
        return false;
    const Row &r = m_rows[row];
    QWidget *target = m_controlShown ? static_cast<QWidget *>(r.control) : r.remove;
    target->setFocus();
    form::ensureVisible(r.widget);
    return true;
}

bool FactList::focusProp(Id prop)
{
    for (int i = 0; i < m_facts.size(); ++i)
        if (m_facts[i].propId == prop)
            return focusRow(i);
    return false;
}

} // namespace sema::ui
