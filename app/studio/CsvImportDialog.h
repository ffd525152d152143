#pragma once

#include "grid/GridRequest.h"

#include <QDialog>
#include <QStringList>

#include <vector>

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QStandardItemModel;
class QTableView;

namespace patrol::studio {

// Imports crimes from a CSV: pickers for the x/y (or lon/lat) columns, chosen automatically from
// common names, the CRS (with a searchable list of EPSG codes), the type and date fields, a
// preview of the first rows and a count of the rows whose coordinates do not parse (and why).
class CsvImportDialog : public QDialog
{
    Q_OBJECT
public:
    static constexpr int previewRows = 20;

    explicit CsvImportDialog(const QString &path, QWidget *parent = nullptr);

    // False when the file cannot be read or has no header; errorText() tells why.
    bool isReadable() const { return m_error.isEmpty(); }
    QString errorText() const { return m_error; }
    QStringList columns() const { return m_header; }
    long long rowCount() const { return static_cast<long long>(m_rows.size()); }

    QComboBox *xBox() const { return m_x; }
    QComboBox *yBox() const { return m_y; }
    QComboBox *typeBox() const { return m_type; }
    QComboBox *dateBox() const { return m_date; }
    QLineEdit *crsEdit() const { return m_crs; }
    QTableView *preview() const { return m_preview; }
    QStandardItemModel *previewModel() const { return m_model; }
    QLabel *problemLabel() const { return m_problems; }

    // Rows (1-based, after the header, as the grid builder counts them) whose x or y is empty or not
    // a number, with the current column choice.
    long long badRowCount() const { return m_badRows; }
    long long firstBadRow() const { return m_firstBadRow; }
    QString firstBadReason() const { return m_firstBadReason; }

    // What the dialog describes; the CRS as "EPSG:n" when a listed entry or a code was given.
    CrimeSource crimeSource() const;

private:
    void readFile(const QString &path);
    void autoSelect();
    void validate();
    static QStringList splitLine(const QString &line, QChar delimiter);

    QString m_path;
    QString m_error;
    QChar m_delimiter = QLatin1Char(',');
    QStringList m_header;
    std::vector<QStringList> m_rows;
    long long m_badRows = 0;
    long long m_firstBadRow = 0;
    QString m_firstBadReason;

    QComboBox *m_x = nullptr;
    QComboBox *m_y = nullptr;
    QComboBox *m_type = nullptr;
    QComboBox *m_date = nullptr;
    QLineEdit *m_crs = nullptr;
    QTableView *m_preview = nullptr;
    QStandardItemModel *m_model = nullptr;
    QLabel *m_problems = nullptr;
    QPushButton *m_ok = nullptr;
};

} // namespace patrol::studio
