#include "CsvImportDialog.h"

#include "grid/CrsCatalog.h"

#include <QColor>
#include <QComboBox>
#include <QCompleter>
#include <QDialogButtonBox>
#include <QFile>
#include <QFileInfo>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QStandardItemModel>
#include <QStringListModel>
#include <QTableView>
#include <QTextStream>
#include <QVBoxLayout>

#include <cmath>

namespace patrol::studio {

namespace {

const QStringList kX{QStringLiteral("x"), QStringLiteral("lon"), QStringLiteral("longitude"), QStringLiteral("lng"), QStringLiteral("long"),
                     QStringLiteral("easting"), QStringLiteral("x_coord"), QStringLiteral("xcoord")};
const QStringList kY{QStringLiteral("y"), QStringLiteral("lat"), QStringLiteral("latitude"), QStringLiteral("northing"),
                     QStringLiteral("y_coord"), QStringLiteral("ycoord")};
const QStringList kType{QStringLiteral("type"), QStringLiteral("crime_type"), QStringLiteral("primary_type"), QStringLiteral("category"),
                        QStringLiteral("offense"), QStringLiteral("offence"), QStringLiteral("typology"), QStringLiteral("tipologia"),
                        QStringLiteral("tipo")};
const QStringList kDate{QStringLiteral("datetime"), QStringLiteral("date_time"), QStringLiteral("date"), QStringLiteral("timestamp"),
                        QStringLiteral("occurred"), QStringLiteral("time"), QStringLiteral("fecha")};

int findColumn(const QStringList &header, const QStringList &names)
{
    for (const QString &n : names)
        for (int i = 0; i < header.size(); ++i)
            if (header[i].trimmed().compare(n, Qt::CaseInsensitive) == 0)
                return i;
    return -1;
}

} // namespace

CsvImportDialog::CsvImportDialog(const QString &path, QWidget *parent)
    : QDialog(parent), m_path(QFileInfo(path).absoluteFilePath())
{
    setObjectName(QStringLiteral("CsvImportDialog"));
    setWindowTitle(tr("Import Crimes from CSV — %1").arg(QFileInfo(path).fileName()));
    readFile(path);

    auto *layout = new QVBoxLayout(this);
    auto *form = new QFormLayout;
    const auto box = [this](const char *name, bool optional) {
        auto *b = new QComboBox(this);
        b->setObjectName(QLatin1String(name));
        if (optional)
            b->addItem(tr("(none)"), QString());
        for (const QString &c : m_header)
            b->addItem(c, c);
        return b;
    };
    m_x = box("xColumn", false);
    m_y = box("yColumn", false);
    m_type = box("typeField", true);
    m_date = box("dateField", true);
    m_crs = new QLineEdit(this);
    m_crs->setObjectName(QStringLiteral("crsEdit"));
    m_crs->setPlaceholderText(tr("Type a code or a name, e.g. 4326 or UTM zone 12N"));
    QStringList labels;
    for (const CrsEntry &e : CrsCatalog::common())
        labels << e.label();
    auto *completer = new QCompleter(labels, m_crs);
    completer->setCaseSensitivity(Qt::CaseInsensitive);
    completer->setFilterMode(Qt::MatchContains);
    completer->setMaxVisibleItems(12);
    m_crs->setCompleter(completer);
    form->addRow(tr("&X / longitude column:"), m_x);
    form->addRow(tr("&Y / latitude column:"), m_y);
    form->addRow(tr("Coordinate &reference system:"), m_crs);
    form->addRow(tr("Crime &type field:"), m_type);
    form->addRow(tr("&Date field:"), m_date);
    layout->addLayout(form);

    m_model = new QStandardItemModel(this);
    m_model->setHorizontalHeaderLabels(m_header);
    for (size_t r = 0; r < m_rows.size() && r < static_cast<size_t>(previewRows); ++r) {
        QList<QStandardItem *> items;
        for (const QString &v : m_rows[r]) {
            auto *item = new QStandardItem(v);
            item->setEditable(false);
            items << item;
        }
        m_model->appendRow(items);
    }
    m_preview = new QTableView(this);
    m_preview->setObjectName(QStringLiteral("preview"));
    m_preview->setModel(m_model);
    m_preview->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    layout->addWidget(new QLabel(tr("Preview (first %1 of %2 rows):").arg(std::min<long long>(previewRows, rowCount())).arg(rowCount()), this));
    layout->addWidget(m_preview, 1);
    m_problems = new QLabel(this);
    m_problems->setObjectName(QStringLiteral("problemLabel"));
    m_problems->setWordWrap(true);
    layout->addWidget(m_problems);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    m_ok = buttons->button(QDialogButtonBox::Ok);
    m_ok->setText(tr("&Import"));
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);

    autoSelect();
    validate();
    for (QComboBox *b : {m_x, m_y})
        connect(b, &QComboBox::currentIndexChanged, this, &CsvImportDialog::validate);
    connect(m_crs, &QLineEdit::textChanged, this, &CsvImportDialog::validate);
    resize(760, 520);
}

QStringList CsvImportDialog::splitLine(const QString &line, QChar delimiter)
{
    QStringList out;
    QString field;
    bool quoted = false;
    for (int i = 0; i < line.size(); ++i) {
        const QChar c = line[i];
        if (quoted) {
            if (c == QLatin1Char('"')) {
                if (i + 1 < line.size() && line[i + 1] == QLatin1Char('"')) {
                    field += c;
                    ++i;
                } else {
                    quoted = false;
                }
            } else {
                field += c;
            }
        } else if (c == QLatin1Char('"')) {
            quoted = true;
        } else if (c == delimiter) {
            out << field;
            field.clear();
        } else {
            field += c;
        }
    }
    out << field;
    return out;
}

void CsvImportDialog::readFile(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) {
        m_error = tr("crimes file %1: cannot be read (%2)").arg(path, file.errorString());
        return;
    }
    QTextStream in(&file);
    QString headerLine = in.readLine();
    if (headerLine.startsWith(QChar(0xFEFF)))
        headerLine.remove(0, 1);
    if (headerLine.trimmed().isEmpty()) {
        m_error = tr("crimes file %1: it has no header row").arg(path);
        return;
    }
    // The delimiter the header uses most: comma, semicolon or tab.
    int best = -1;
    for (const QChar d : {QLatin1Char(','), QLatin1Char(';'), QLatin1Char('\t')}) {
        const int n = headerLine.count(d);
        if (n > best) {
            best = n;
            m_delimiter = d;
        }
    }
    m_header = splitLine(headerLine, m_delimiter);
    while (!in.atEnd()) {
        const QString line = in.readLine();
        if (line.trimmed().isEmpty())
            continue;
        QStringList fields = splitLine(line, m_delimiter);
        while (fields.size() < m_header.size())
            fields << QString();
        m_rows.push_back(std::move(fields));
    }
}

void CsvImportDialog::autoSelect()
{
    const auto select = [this](QComboBox *b, const QStringList &names, int offset) {
        const int i = findColumn(m_header, names);
        if (i >= 0)
            b->setCurrentIndex(i + offset);
    };
    select(m_x, kX, 0);
    select(m_y, kY, 0);
    if (m_y->currentIndex() == m_x->currentIndex() && m_header.size() > 1)
        m_y->setCurrentIndex(m_x->currentIndex() == 0 ? 1 : 0);
    select(m_type, kType, 1);
    select(m_date, kDate, 1);
    // Longitude/latitude columns are WGS 84 unless told otherwise.
    const QString x = m_x->currentText().toLower();
    if (x.startsWith(QLatin1String("lon")) || x == QLatin1String("lng"))
        m_crs->setText(CrsEntry{4326, QStringLiteral("WGS 84")}.label());
}

void CsvImportDialog::validate()
{
    m_badRows = 0;
    m_firstBadRow = 0;
    m_firstBadReason.clear();
    const int xi = m_x->currentIndex();
    const int yi = m_y->currentIndex();
    // Preview cells of bad coordinates are tinted.
    for (int r = 0; r < m_model->rowCount(); ++r)
        for (int c = 0; c < m_model->columnCount(); ++c)
            if (QStandardItem *item = m_model->item(r, c))
                item->setData(QVariant(), Qt::BackgroundRole);
    if (xi >= 0 && yi >= 0) {
        for (size_t r = 0; r < m_rows.size(); ++r) {
            QString reason;
            for (const auto &[index, axis] : {std::pair{xi, tr("x")}, std::pair{yi, tr("y")}}) {
                const QString value = m_rows[r][index].trimmed();
                bool ok = false;
                const double v = value.toDouble(&ok);
                if (value.isEmpty())
                    reason = tr("the %1 coordinate (column “%2”) is empty").arg(axis, m_header[index]);
                else if (!ok || !std::isfinite(v))
                    reason = tr("the %1 coordinate (column “%2”) is “%3”, not a number").arg(axis, m_header[index], value);
                if (!reason.isEmpty()) {
                    if (QStandardItem *item = r < static_cast<size_t>(m_model->rowCount()) ? m_model->item(static_cast<int>(r), index) : nullptr)
                        item->setBackground(QColor(255, 205, 205));
                    break;
                }
            }
            if (reason.isEmpty())
                continue;
            if (m_badRows++ == 0) {
                m_firstBadRow = static_cast<long long>(r) + 1;
                m_firstBadReason = reason;
            }
        }
    }
    QString text;
    if (m_badRows == 0)
        text = tr("All %1 rows have numeric coordinates.").arg(rowCount());
    else
        text = tr("%1 of %2 rows fail to parse; the first is row %3: %4.").arg(m_badRows).arg(rowCount()).arg(m_firstBadRow).arg(m_firstBadReason);
    if (m_crs->text().trimmed().isEmpty())
        text += QLatin1Char(' ') + tr("Choose the coordinate reference system.");
    m_problems->setText(text);
    if (m_ok)
        m_ok->setEnabled(xi >= 0 && yi >= 0 && xi != yi && !m_crs->text().trimmed().isEmpty());
}

CrimeSource CsvImportDialog::crimeSource() const
{
    CrimeSource s;
    s.path = m_path;
    s.xColumn = m_x->currentText();
    s.yColumn = m_y->currentText();
    const int code = CrsCatalog::epsgOf(m_crs->text());
    s.crs = code > 0 ? QStringLiteral("EPSG:%1").arg(code) : m_crs->text().trimmed();
    s.typeField = m_type->currentData().toString();
    s.dateField = m_date->currentData().toString();
    return s;
}

} // namespace patrol::studio
