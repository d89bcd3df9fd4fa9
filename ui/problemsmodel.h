#pragma once

#include "check/checker.h"
#include "check/diagnostic.h"

#include <QAbstractTableModel>
#include <QList>

#include <optional>

namespace sema {
struct ChangeSet;
}

namespace sema::ui {

// The checker's diagnostics as a flat table, one row per diagnostic, kept in
// the checker's order (element, field, check). After an edit only the rows
// that appeared or went away are inserted or removed, so a view keeps its
// selection and scroll position. Texts are made when asked for (data()), with
// the names and the language of that moment.
class ProblemsModel final : public QAbstractTableModel
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(ProblemsModel)

public:
    enum Column { ProblemColumn, ElementColumn, FixColumn, ColumnCount };
    enum Role {
        SeverityRole = Qt::UserRole + 1, // int(check::Severity)
        KindRole,                        // int(check::Kind) of the element
        CheckIdRole,                     // "term.duplicate-name"
        SearchTextRole,                  // message, location, fix and check id, for a text filter
    };

    explicit ProblemsModel(QObject *parent = nullptr);
    ~ProblemsModel() override;

    void setChecker(check::Checker checker); // resets the model
    void clear();
    // Re-checks after an edit (forward) or its undo (backward) and applies what
    // changed row by row. Does nothing without a checker.
    void applyEdit(const ChangeSet &changes, bool forward);
    // Every row's texts changed (names after an edit, the language).
    void refreshTexts();

    const check::Checker *checker() const { return m_checker ? &*m_checker : nullptr; }
    int count(check::Severity severity) const { return m_counts[int(severity)]; }
    check::Diagnostic diagnostic(const QModelIndex &index) const;
    const check::Diagnostic &at(int row) const { return m_rows[row]; } // 0 <= row < rowCount()
    // The row showing a diagnostic, or -1.
    int rowOf(const check::Diagnostic &d) const;

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    QVariant
    headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

    // "Rule «Открыть-дверь», precondition 2", "Prop ЭТО(Шкаф, Мебель)", "Group #12":
    // the element as the rest of the editor names it (its kind and its name, the
    // ID only when it has no name), and the part of it, in the current language.
    // The checker's own location() ("Rules 3 «…»") is sema-cli's, not this.
    QString elementText(const check::Diagnostic &d) const;
    static QString elementText(const check::Checker &checker, const check::Diagnostic &d);
    // "Term", "Rule", …: the kind of an element, a word for people.
    static QString kindText(check::Kind kind);

private:
    static QString placeText(const check::Checker &checker, const check::ElementRef &e);
    static QString partText(const check::Checker &checker, const check::Diagnostic &d);
    static QString propText(const check::Checker &checker, Id prop);

    void removeDiagnostics(QList<check::Diagnostic> removed);
    void insertDiagnostics(QList<check::Diagnostic> added);
    void countAll();

    std::optional<check::Checker> m_checker;
    QList<check::Diagnostic> m_rows; // sorted, as Checker::diagnostics() returns them
    int m_counts[2] = {0, 0};        // by check::Severity
};

} // namespace sema::ui
