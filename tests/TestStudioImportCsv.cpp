// The CSV import dialog on the Mesa crimes written to CSV with GDAL (287 rows), with two rows
// deliberately broken: row 5's x is "abc" and row 9's y is empty.
#include "studio/CsvImportDialog.h"
#include "grid/CrsCatalog.h"
#include "TestPaths.h"

#include <QComboBox>
#include <QCompleter>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QStandardItemModel>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QDialogButtonBox>

#include <gdal_priv.h>
#include <ogrsf_frmts.h>

using namespace patrol;
using namespace patrol::studio;

class TestStudioImportCsv : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void picksColumnsByName();
    void previewShowsTheFirstRows();
    void reportsBadRows();
    void crsListIsSearchable();
    void crimeSourceFromTheChoices();
    void lonLatColumnsMeanWgs84();
    void unreadableFile();

private:
    QTemporaryDir m_dir;
    QString m_csv;
    QByteArray m_firstX; // row 1's x as written
    QByteArray m_firstY;
};

void TestStudioImportCsv::initTestCase()
{
    GDALAllRegister();
    m_csv = m_dir.filePath(QStringLiteral("crimes.csv"));
    GDALDatasetUniquePtr in(GDALDataset::Open(TestPaths::sampleData(u"/mesa/crimes.shp").toUtf8().constData(), GDAL_OF_VECTOR));
    QVERIFY(in);
    GDALDriver *driver = GetGDALDriverManager()->GetDriverByName("CSV");
    GDALDatasetUniquePtr out(driver->Create(m_csv.toUtf8().constData(), 0, 0, 0, GDT_Unknown, nullptr));
    QVERIFY(out);
    OGRLayer *table = out->CreateLayer("crimes", nullptr, wkbNone, nullptr);
    for (const char *name : {"id", "X", "Y", "offense", "date"}) {
        OGRFieldDefn field(name, OFTString);
        QCOMPARE(table->CreateField(&field), OGRERR_NONE);
    }
    int row = 0;
    for (auto &feature : *in->GetLayer(0)) {
        ++row;
        const OGRPoint *p = feature->GetGeometryRef()->toPoint();
        OGRFeature f(table->GetLayerDefn());
        const QByteArray x = QByteArray::number(p->getX(), 'g', 17);
        const QByteArray y = QByteArray::number(p->getY(), 'g', 17);
        if (row == 1) {
            m_firstX = x;
            m_firstY = y;
        }
        f.SetField(0, row);
        f.SetField(1, row == 5 ? "abc" : x.constData());
        f.SetField(2, row == 9 ? "" : y.constData());
        f.SetField(3, row % 2 ? "theft" : "burglary");
        f.SetField(4, "2020-01-02");
        QCOMPARE(table->CreateFeature(&f), OGRERR_NONE);
    }
    QCOMPARE(row, 287);
}

void TestStudioImportCsv::picksColumnsByName()
{
    CsvImportDialog dialog(m_csv);
    QVERIFY2(dialog.isReadable(), qPrintable(dialog.errorText()));
    QCOMPARE(dialog.columns(), (QStringList{"id", "X", "Y", "offense", "date"}));
    QCOMPARE(dialog.rowCount(), 287);
    QCOMPARE(dialog.xBox()->currentText(), QStringLiteral("X"));
    QCOMPARE(dialog.yBox()->currentText(), QStringLiteral("Y"));
    QCOMPARE(dialog.typeBox()->currentText(), QStringLiteral("offense"));
    QCOMPARE(dialog.dateBox()->currentText(), QStringLiteral("date"));
    // Projected feet are not guessed: the CRS is left to the analyst, and Import waits for it.
    QVERIFY(dialog.crsEdit()->text().isEmpty());
    auto *ok = dialog.findChild<QDialogButtonBox *>()->button(QDialogButtonBox::Ok);
    QVERIFY(!ok->isEnabled());
    QVERIFY(dialog.problemLabel()->text().contains(QLatin1String("reference system")));
    dialog.crsEdit()->setText(QStringLiteral("EPSG:2223"));
    QVERIFY(ok->isEnabled());
    // The same column for x and y cannot be imported.
    dialog.yBox()->setCurrentIndex(dialog.xBox()->currentIndex());
    QVERIFY(!ok->isEnabled());
}

void TestStudioImportCsv::previewShowsTheFirstRows()
{
    CsvImportDialog dialog(m_csv);
    QStandardItemModel *m = dialog.previewModel();
    QCOMPARE(dialog.preview()->model(), m);
    QCOMPARE(m->rowCount(), CsvImportDialog::previewRows);
    QCOMPARE(m->columnCount(), 5);
    QCOMPARE(m->headerData(1, Qt::Horizontal).toString(), QStringLiteral("X"));
    QCOMPARE(m->item(0, 0)->text(), QStringLiteral("1"));
    QCOMPARE(m->item(0, 1)->text().toUtf8(), m_firstX);
    QCOMPARE(m->item(0, 2)->text().toUtf8(), m_firstY);
    QCOMPARE(m->item(1, 3)->text(), QStringLiteral("burglary"));
    QCOMPARE(m->item(4, 1)->text(), QStringLiteral("abc"));
    // The bad coordinates are tinted (row 5's x, row 9's y), the good ones are not.
    QVERIFY(m->item(4, 1)->data(Qt::BackgroundRole).isValid());
    QVERIFY(m->item(8, 2)->data(Qt::BackgroundRole).isValid());
    QVERIFY(!m->item(0, 1)->data(Qt::BackgroundRole).isValid());
    QVERIFY(!m->item(4, 2)->data(Qt::BackgroundRole).isValid());
    // PATROL_SCREENSHOT_DIR set: a picture of the dialog for the docs (nothing is checked on it).
    if (const QString dir = qEnvironmentVariable("PATROL_SCREENSHOT_DIR"); !dir.isEmpty()) {
        dialog.crsEdit()->setText(QStringLiteral("EPSG:2223 — NAD83 / Arizona Central (ft)"));
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));
        QVERIFY(dialog.grab().save(dir + QStringLiteral("/csv-import.png")));
    }
}

void TestStudioImportCsv::reportsBadRows()
{
    CsvImportDialog dialog(m_csv);
    // Row 5: x "abc"; row 9: y empty.
    QCOMPARE(dialog.badRowCount(), 2);
    QCOMPARE(dialog.firstBadRow(), 5);
    QVERIFY2(dialog.firstBadReason().contains(QStringLiteral("“abc”")), qPrintable(dialog.firstBadReason()));
    QVERIFY(dialog.problemLabel()->text().contains(QLatin1String("2 of 287 rows")));
    QVERIFY(dialog.problemLabel()->text().contains(QLatin1String("row 5")));
    // With "id" as x, only row 9 (empty y) fails.
    dialog.xBox()->setCurrentIndex(0);
    QCOMPARE(dialog.badRowCount(), 1);
    QCOMPARE(dialog.firstBadRow(), 9);
    QVERIFY2(dialog.firstBadReason().contains(QLatin1String("empty")), qPrintable(dialog.firstBadReason()));
    // With the text column "offense" as y, every row fails.
    dialog.yBox()->setCurrentIndex(3);
    QCOMPARE(dialog.badRowCount(), 287);
    QCOMPARE(dialog.firstBadRow(), 1);
    QVERIFY(dialog.firstBadReason().contains(QStringLiteral("“theft”")));
}

void TestStudioImportCsv::crsListIsSearchable()
{
    CsvImportDialog dialog(m_csv);
    QCompleter *completer = dialog.crsEdit()->completer();
    QVERIFY(completer);
    // By name, anywhere in the label: "Arizona Central" finds NAD83 / Arizona Central (ft), EPSG:2223.
    completer->setCompletionPrefix(QStringLiteral("arizona central (ft)"));
    QVERIFY(completer->completionCount() >= 1);
    QStringList found;
    for (int i = 0; completer->setCurrentRow(i); ++i)
        found << completer->currentCompletion();
    QVERIFY2(found.contains(QStringLiteral("EPSG:2223 — NAD83 / Arizona Central (ft)")), qPrintable(found.join(QLatin1String("; "))));
    // By code: the UTM zone of Mesa.
    completer->setCompletionPrefix(QStringLiteral("32612"));
    QCOMPARE(completer->completionCount(), 1);
    QCOMPARE(completer->currentCompletion(), QStringLiteral("EPSG:32612 — WGS 84 / UTM zone 12N"));
    QCOMPARE(CrsCatalog::epsgOf(QStringLiteral("EPSG:32612 — WGS 84 / UTM zone 12N")), 32612);
    QCOMPARE(CrsCatalog::epsgOf(QStringLiteral("4326")), 4326);
    QCOMPARE(CrsCatalog::epsgOf(QStringLiteral("UTM zone")), 0);
}

void TestStudioImportCsv::crimeSourceFromTheChoices()
{
    CsvImportDialog dialog(m_csv);
    dialog.crsEdit()->setText(QStringLiteral("EPSG:2223 — NAD83 / Arizona Central (ft)"));
    dialog.dateBox()->setCurrentIndex(0); // (none)
    const CrimeSource s = dialog.crimeSource();
    QCOMPARE(s.path, m_csv);
    QCOMPARE(s.xColumn, QStringLiteral("X"));
    QCOMPARE(s.yColumn, QStringLiteral("Y"));
    QCOMPARE(s.crs, QStringLiteral("EPSG:2223"));
    QCOMPARE(s.typeField, QStringLiteral("offense"));
    QVERIFY(s.dateField.isEmpty());
    QVERIFY(s.layer.isEmpty());
}

void TestStudioImportCsv::lonLatColumnsMeanWgs84()
{
    const QString path = m_dir.filePath(QStringLiteral("lonlat.csv"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("name;lat;lon\n\"a; b\";33.4;-111.8\nc;33.5;\n");
    f.close();
    CsvImportDialog dialog(path);
    QCOMPARE(dialog.columns(), (QStringList{"name", "lat", "lon"}));
    QCOMPARE(dialog.previewModel()->item(0, 0)->text(), QStringLiteral("a; b")); // quoted delimiter
    QCOMPARE(dialog.xBox()->currentText(), QStringLiteral("lon"));
    QCOMPARE(dialog.yBox()->currentText(), QStringLiteral("lat"));
    QCOMPARE(dialog.crimeSource().crs, QStringLiteral("EPSG:4326"));
    QCOMPARE(dialog.badRowCount(), 1);
    QCOMPARE(dialog.firstBadRow(), 2);
}

void TestStudioImportCsv::unreadableFile()
{
    CsvImportDialog dialog(m_dir.filePath(QStringLiteral("missing.csv")));
    QVERIFY(!dialog.isReadable());
    QVERIFY(dialog.errorText().contains(QLatin1String("missing.csv")));
}

QTEST_MAIN(TestStudioImportCsv)
#include "TestStudioImportCsv.moc"
