#include "factpicker.h"

#include "document.h"
#include "formutil.h"
#include "model/model.h"
#include "namechooser.h"
#include "termpicker.h"

#include <QApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include <algorithm>

namespace sema::ui {

FactPicker::FactPicker(QWidget *parent)
    : QWidget(parent)
    , m_predicate(new NameChooser(this))
    , m_slotBox(new QWidget(this))
    , m_slotRow(new QHBoxLayout(m_slotBox))
    , m_firstRow(new QHBoxLayout)
    , m_secondRow(new QHBoxLayout)
    , m_add(new QPushButton(tr("Add"), this))
    , m_problem(form::caption(this))
{
    m_predicate->setObjectName(QStringLiteral("factPredicate"));
    m_predicate->setPlaceholderText(tr("Predicate: type its name"));
    m_predicate->setToolTip(tr("The fact's predicate; its slots appear next to it"));
    m_add->setObjectName(QStringLiteral("factAdd"));
    m_problem->setObjectName(QStringLiteral("factProblem"));
    m_problem->setStyleSheet(QStringLiteral("QLabel { color: #8a1c1c; }"));
    m_problem->hide();
    m_slotBox->hide(); // until a predicate is chosen

    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(4);
    m_firstRow->setSpacing(4);
    m_firstRow->addWidget(m_predicate, 1);
    m_slotRow->setContentsMargins(0, 0, 0, 0);
    m_slotRow->setSpacing(4);
    m_firstRow->addWidget(m_slotBox, 2);
    m_firstRow->addWidget(m_add);
    m_secondRow->setSpacing(4);
    layout->addLayout(m_firstRow);
    layout->addLayout(m_secondRow);
    layout->addWidget(m_problem);

    connect(m_predicate, &QComboBox::editTextChanged, this, [this] {
        m_problem->hide();
        updateSlots();
    });
    connect(m_predicate, &NameChooser::keyChosen, this, [this](const QVariant &key) {
        updateSlots();
        if (!key.isValid())
            showProblem(problem());
        else if (!m_slots.isEmpty())
            m_slots.first()->setFocus();
        else
            submit();
    });
    connect(m_add, &QPushButton::clicked, this, &FactPicker::submit);
}

FactPicker::~FactPicker() = default;

void FactPicker::setAddText(const QString &text)
{
    m_add->setText(text);
}

void FactPicker::setDocument(const Document *document,
                             const std::function<bool(const Predicate &)> &accept)
{
    m_document = document;
    QList<NameChooser::Item> items;
    if (document) {
        const Model &model = document->model();
        const QHash<int, QString> types = model.predicateTypes();
        for (const Predicate &p : model.predicates()) {
            if (accept && !accept(p))
                continue;
            QStringList slots;
            for (Id s : p.slots)
                slots << document->termName(s);
            QString tip = QStringLiteral("%1 %2(%3)")
                              .arg(types.value(p.typeId), p.name, slots.join(QStringLiteral(", ")));
            if (!p.desc.isEmpty())
                tip += QLatin1Char('\n') + p.desc;
            items.append({p.name, p.id, {}, tip});
        }
        const QCollator collator = Document::nameCollator();
        std::sort(items.begin(), items.end(), [&](const auto &a, const auto &b) {
            return collator.compare(a.name, b.name) < 0;
        });
    }
    m_predicate->setItems(items);
    updateSlots();
    // What fits a slot may have changed with the model.
    for (qsizetype i = 0; i < m_slots.size() && i < m_shownSlots.size(); ++i)
        m_slots[i]->setCandidates(document, m_shownSlots[i]);
}

std::optional<Id> FactPicker::predicate() const
{
    const QVariant key = m_predicate->key();
    if (!key.isValid())
        return std::nullopt;
    return key.toLongLong();
}

void FactPicker::updateSlots()
{
    const std::optional<Id> p = predicate();
    std::optional<Predicate> pred =
        p && m_document ? m_document->model().predicate(*p) : std::nullopt;
    if (!pred) {
        // Typing a name passes through names of nothing: keep the last slots, greyed.
        for (TermPicker *t : std::as_const(m_slots))
            t->setEnabled(false);
        return;
    }
    if (pred->id == m_shown && pred->slots == m_shownSlots) {
        for (TermPicker *t : std::as_const(m_slots))
            t->setEnabled(true);
        return;
    }
    QStringList texts;
    for (TermPicker *t : std::as_const(m_slots))
        texts << t->text();
    dropSlots();
    m_shown = pred->id;
    m_shownSlots = pred->slots;

    auto punct = [this](const QString &text) {
        auto *l = new QLabel(text, m_slotBox);
        l->setFont(form::monoFont());
        m_punctuation << l;
        m_slotRow->addWidget(l);
    };
    punct(QStringLiteral("("));
    for (qsizetype i = 0; i < pred->slots.size(); ++i) {
        if (i > 0)
            punct(QStringLiteral(","));
        auto *t = new TermPicker(m_slotBox);
        t->setObjectName(QStringLiteral("factSlot%1").arg(i + 1));
        const QString type = m_document->termName(pred->slots[i]);
        t->setCandidates(m_document, pred->slots[i]);
        t->setPlaceholderText(type);
        t->setToolTip(tr("Slot %1: %2 or a term below it").arg(i + 1).arg(type));
        t->setMinimumWidth(70);
        if (i < texts.size())
            t->setText(texts[i]);
        m_slots << t;
        m_slotRow->addWidget(t, 1);
        connect(t, &QLineEdit::textEdited, m_problem, &QWidget::hide);
        connect(t, &QLineEdit::returnPressed, this, [this, t] {
            const qsizetype at = m_slots.indexOf(t);
            if (at >= 0 && at + 1 < m_slots.size() && t->term()) {
                m_slots[at + 1]->setFocus();
                m_slots[at + 1]->selectAll();
            } else {
                submit();
            }
        });
    }
    punct(QStringLiteral(")"));
    m_slotBox->show();
    // Two slots fit beside the predicate; more get a line of their own, so names stay readable.
    const bool below = pred->slots.size() > 2;
    if (below != (m_secondRow->indexOf(m_slotBox) >= 0)) {
        QHBoxLayout *from = below ? m_firstRow : m_secondRow,
                    *to = below ? m_secondRow : m_firstRow;
        from->removeWidget(m_slotBox);
        from->removeWidget(m_add);
        to->addWidget(m_slotBox, 2);
        to->addWidget(m_add);
    }
    // Tab goes chooser → slots → Add, as they read.
    QWidget *previous = m_predicate;
    for (TermPicker *t : std::as_const(m_slots)) {
        setTabOrder(previous, t);
        previous = t;
    }
    setTabOrder(previous, m_add);
}

std::optional<std::pair<Id, QList<Id>>> FactPicker::fact() const
{
    const std::optional<Id> p = predicate();
    if (!p || *p != m_shown || m_slots.isEmpty())
        return std::nullopt;
    QList<Id> terms;
    for (TermPicker *t : m_slots) {
        const std::optional<Id> term = t->term();
        if (!term)
            return std::nullopt;
        terms << *term;
    }
    return std::pair{*p, terms};
}

QString FactPicker::problem() const
{
    const QString name = m_predicate->text().trimmed();
    if (name.isEmpty())
        return tr("Choose the fact's predicate.");
    const std::optional<Id> p = predicate();
    if (!p)
        return tr("There is no predicate “%1”.").arg(name);
    if (m_slots.isEmpty())
        return tr("%1 has no slots: no fact can state it.").arg(name);
    for (qsizetype i = 0; i < m_slots.size(); ++i)
        if (!m_slots[i]->term())
            return tr("Slot %1 (%2): %3")
                .arg(i + 1)
                .arg(m_slots[i]->placeholderText(), m_slots[i]->problem());
    return {};
}

void FactPicker::setFact(Id predicateId, const QList<Id> &terms)
{
    m_predicate->setKey(predicateId);
    updateSlots();
    for (qsizetype i = 0; i < m_slots.size(); ++i) {
        if (i < terms.size())
            m_slots[i]->setTerm(terms[i]);
        else
            m_slots[i]->clear();
    }
    m_problem->hide();
}

void FactPicker::dropSlots()
{
    // Later: a slot's own Enter may be what got here.
    auto drop = [](QWidget *w) {
        w->hide();
        w->deleteLater();
    };
    std::for_each(m_slots.begin(), m_slots.end(), drop);
    std::for_each(m_punctuation.begin(), m_punctuation.end(), drop);
    m_slots.clear();
    m_punctuation.clear();
    m_shown = 0;
    m_shownSlots.clear();
}

void FactPicker::clear()
{
    // A slot that had the focus is about to go.
    if (QWidget *f = QApplication::focusWidget(); f && isAncestorOf(f))
        m_predicate->setFocus();
    m_predicate->setText({});
    dropSlots();
    m_slotBox->hide();
    m_problem->hide();
}

void FactPicker::nextFact()
{
    for (TermPicker *t : std::as_const(m_slots))
        t->clear();
    m_problem->hide();
    if (m_slots.isEmpty()) {
        clear();
        return;
    }
    if (QWidget *f = QApplication::focusWidget(); f && isAncestorOf(f))
        m_slots.first()->setFocus();
}

void FactPicker::showProblem(const QString &problem)
{
    m_problem->setText(problem);
    m_problem->setVisible(!problem.isEmpty());
    // Under the fields, it may be below what the editor shows: once laid out, bring it in.
    if (!problem.isEmpty())
        QMetaObject::invokeMethod(
            m_problem, [this] { form::ensureVisible(m_problem); }, Qt::QueuedConnection);
}

void FactPicker::submit()
{
    if (const auto f = fact()) {
        m_problem->hide();
        Q_EMIT factChosen(f->first, f->second);
        return;
    }
    showProblem(problem());
    // Take the user to what needs fixing.
    if (!predicate()) {
        m_predicate->setFocus();
        return;
    }
    for (TermPicker *t : std::as_const(m_slots))
        if (!t->term()) {
            t->setFocus();
            t->selectAll();
            return;
        }
}

Result<Id> FactPicker::propFor(Model &model, Id predicateId, const QList<Id> &terms)
{
    if (std::optional<Id> existing = model.findProp(predicateId, terms))
        return *existing;
    Result<Edit> created = model.createProp(predicateId, terms);
    if (!created)
        return Error{created.error()};
    return created->id;
}

} // namespace sema::ui
