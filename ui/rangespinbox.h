#pragma once

#include <QSpinBox>

namespace sema::ui {

// A spin box that refuses a typed number out of its range instead of changing
// it. QSpinBox drops the key that would leave the range, so 150 typed into a
// validity (0..100) silently becomes 15, and -5 becomes 5; this one takes every
// digit and, when the typing is done (Enter, the focus leaving), keeps the value
// it had and says why with refused(). A value is taken when the typing is done,
// not per key (no keyboard tracking), so the value it had is the one before it.
class RangeSpinBox final : public QSpinBox
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(RangeSpinBox)

public:
    explicit RangeSpinBox(QWidget *parent = nullptr);
    ~RangeSpinBox() override;

Q_SIGNALS:
    // A number out of the range was typed; the box went back to its value.
    void refused(const QString &message);

protected:
    QValidator::State validate(QString &text, int &pos) const override;
    void fixup(QString &input) const override;

private:
    // The number the text holds when it is one outside the range ("-" alone too).
    bool outOfRange(const QString &text, QString *number = nullptr) const;
};

} // namespace sema::ui
