#include "formutil.h"

#include "termpicker.h"

#include <QFontDatabase>
#include <QLabel>
#include <QScrollArea>
#include <QToolButton>

namespace sema::ui::form {

QFont monoFont()
{
    QFont mono = QFontDatabase::systemFont(QFontDatabase::FixedFont);
    mono.setStyleHint(QFont::Monospace);
    mono.setFixedPitch(true);
    return mono;
}

QToolButton *toolButton(QWidget *parent, const QString &text, const QString &toolTip)
{
    auto *b = new QToolButton(parent);
    b->setText(text);
    b->setToolTip(toolTip);
    b->setAutoRaise(true);
    b->setFocusPolicy(Qt::TabFocus);
    return b;
}

QLabel *caption(QWidget *parent, const QString &text)
{
    auto *label = new QLabel(text, parent);
    label->setForegroundRole(QPalette::PlaceholderText);
    QFont f = label->font();
    f.setPointSizeF(f.pointSizeF() * 0.9);
    label->setFont(f);
    label->setWordWrap(true);
    return label;
}

void showMessage(QLabel *label, const QString &text, bool error)
{
    label->setText(text);
    QPalette palette = label->palette();
    if (error)
        palette.setColor(QPalette::WindowText, QColor(0xb0, 0x20, 0x20));
    label->setPalette(palette);
    label->setForegroundRole(error ? QPalette::WindowText : QPalette::PlaceholderText);
    label->show();
}

void ensureVisible(QWidget *widget)
{
    for (QWidget *p = widget ? widget->parentWidget() : nullptr; p; p = p->parentWidget())
        if (auto *area = qobject_cast<QScrollArea *>(p)) {
            area->ensureWidgetVisible(widget);
            return;
        }
}

void connectPicker(TermPicker *picker,
                   QWidget *context,
                   const std::function<std::optional<Id>()> &stored,
                   const std::function<void(Id)> &apply,
                   const std::function<void(const QString &)> &problem)
{
    auto commit = [=] {
        const std::optional<Id> t = picker->term();
        if (t && t != stored())
            apply(*t);
    };
    QObject::connect(picker, &TermPicker::termChosen, context, commit);
    QObject::connect(picker, &QLineEdit::returnPressed, context, [=] {
        if (!picker->term())
            problem(picker->problem());
    });
    QObject::connect(picker, &QLineEdit::editingFinished, context, [=] {
        // Enter keeps the focus: the user is still typing; leaving it gives up.
        if (picker->hasFocus())
            return;
        if (picker->term()) {
            commit();
        } else if (const std::optional<Id> t = stored()) {
            picker->setTerm(*t);
        }
    });
}

} // namespace sema::ui::form
