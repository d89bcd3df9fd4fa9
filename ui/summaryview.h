#pragma once

#include <QWidget>

class QGridLayout;
class QLabel;
class QPushButton;

namespace sema::ui {

class Document;

// What the central area shows when nothing is selected: the model's file,
// its schema and how much it holds (Model::stats()); with no model open, how
// to open one.
class SummaryView final : public QWidget
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(SummaryView)

public:
    explicit SummaryView(QWidget *parent = nullptr);
    ~SummaryView() override;

    void setDocument(const Document *document);
    // Reads the counts again after an edit; while hidden, only once shown
    // (counting a million Props rows takes a while).
    void refresh();
    // The counts as shown, label and value, for tests and for copying.
    QStringList rows() const;

Q_SIGNALS:
    void openRequested();

protected:
    void showEvent(QShowEvent *event) override;

private:
    void fill(); // from m_document
    void addRow(const QString &label, const QString &value, const QString &detail = {});
    void clearRows();

    QLabel *m_icon;
    QLabel *m_title;
    QLabel *m_path;
    QLabel *m_schema;
    QWidget *m_counts;
    QGridLayout *m_grid;
    QLabel *m_hint;
    QPushButton *m_open;
    QStringList m_rows;
    const Document *m_document = nullptr;
    bool m_stale = false;
};

} // namespace sema::ui
