#include "rangespinbox.h"

#include <QRegularExpression>

namespace sema::ui {

RangeSpinBox::RangeSpinBox(QWidget *parent)
    : QSpinBox(parent)
{
    setKeyboardTracking(false);
}

RangeSpinBox::~RangeSpinBox() = default;

bool RangeSpinBox::outOfRange(const QString &text, QString *number) const
{
    QString t = text;
    if (!prefix().isEmpty() && t.startsWith(prefix()))
        t.remove(0, prefix().size());
    if (!suffix().isEmpty() && t.endsWith(suffix()))
        t.chop(suffix().size());
    t = t.trimmed();
    static const QRegularExpression digits(QStringLiteral("^-?[0-9]+$"));
    const bool minus = t == QStringLiteral("-") && minimum() >= 0;
    if (!minus && !digits.match(t).hasMatch())
        return false;
    if (number)
        *number = t;
    if (minus)
        return true;
    bool ok = false;
    const qlonglong v = t.toLongLong(&ok); // too many digits for a number: out of range too
    return !ok || v < minimum() || v > maximum();
}

QValidator::State RangeSpinBox::validate(QString &text, int &pos) const
{
    // Let the key in: the number is refused, visibly, when the typing is done.
    if (outOfRange(text))
        return QValidator::Intermediate;
    return QSpinBox::validate(text, pos);
}

void RangeSpinBox::fixup(QString &input) const
{
    QString number;
    if (!outOfRange(input, &number)) {
        QSpinBox::fixup(input);
        return;
    }
    const bool special = !specialValueText().isEmpty() && value() == minimum();
    const QString kept = special ? specialValueText() : textFromValue(value());
    const int lowest = specialValueText().isEmpty() ? minimum() : minimum() + 1;
    input = special ? kept : prefix() + kept + suffix();
    // fixup() is const in QAbstractSpinBox, but refusing is what this box is for.
    Q_EMIT const_cast<RangeSpinBox *>(this)->refused(
        tr("%1 is out of range: type a number from %2 to %3. It stays %4.")
            .arg(number)
            .arg(lowest)
            .arg(maximum())
            .arg(kept));
}

} // namespace sema::ui
