// Importing zones from a polygon layer: the catalog (fields, areas, parts), the dialog (naming
// attribute, which rows can be imported) and the undoable import in the main window.
// Fixture: a GeoJSON in EPSG:32631 (x = 500000 + u, y = 5000000 + v), fields name and code:
//   North  1  square u 0..1000, v 0..1000            -> 1.00 km², 1 part
//   South  2  square u 0..500,  v -500..0            -> 0.25 km², 1 part
//   South  3  two squares of 100 m                   -> 0.02 km², 2 parts
//   (none) 4  square u 2000..2200, v 0..200          -> 0.04 km², 1 part
// plus one point feature (not a zone).

#include "TestStudioFixtures.h"
#include "grid/ZoneCatalog.h"
#include "studio/ZoneImportDialog.h"
#include "studio/ZoneListModel.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QLabel>
#include <QPushButton>
#include <QStandardPaths>
#include <QTest>
#include <QTreeWidget>
#include <QUndoStack>

using namespace patrol;
using namespace patrol::studio;

class TestStudioZoneImport : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void catalogReadsFieldsAreasAndParts();
    void catalogErrors_data();
    void catalogErrors();
    void dialogOffersOnlyAddressableZones_data();
    void dialogOffersOnlyAddressableZones();
    void importIsOneUndoStep();

private:
    static QString square(double u0, double v0, double side)
    {
        const auto p = [](double u, double v) { return QStringLiteral("[%1, %2]").arg(500000 + u, 0, 'f', 1).arg(5000000 + v, 0, 'f', 1); };
        return QStringLiteral("[%1, %2, %3, %4, %1]").arg(p(u0, v0), p(u0 + side, v0), p(u0 + side, v0 + side), p(u0, v0 + side));
    }
    QTemporaryDir m_dir;
    QString m_path;
};

void TestStudioZoneImport::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    m_path = m_dir.filePath(QStringLiteral("beats.geojson"));
    QFile f(m_path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    const auto feature = [](const QString &name, const QString &code, const QString &geometry) {
        const QString nameJson = name.isEmpty() ? QStringLiteral("null") : QStringLiteral("\"%1\"").arg(name);
        return QStringLiteral(R"({"type": "Feature", "properties": {"name": %1, "code": "%2"}, "geometry": %3})").arg(nameJson, code, geometry);
    };
    const QStringList features{
        feature(QStringLiteral("North"), QStringLiteral("1"), QStringLiteral(R"({"type": "Polygon", "coordinates": [%1]})").arg(square(0, 0, 1000))),
        feature(QStringLiteral("South"), QStringLiteral("2"), QStringLiteral(R"({"type": "Polygon", "coordinates": [%1]})").arg(square(0, -500, 500))),
        feature(QStringLiteral("South"), QStringLiteral("3"),
                QStringLiteral(R"({"type": "MultiPolygon", "coordinates": [[%1], [%2]]})").arg(square(3000, 0, 100), square(3500, 0, 100))),
        feature(QString(), QStringLiteral("4"), QStringLiteral(R"({"type": "Polygon", "coordinates": [%1]})").arg(square(2000, 0, 200))),
        feature(QStringLiteral("Station"), QStringLiteral("5"), QStringLiteral(R"({"type": "Point", "coordinates": [500100.0, 5000100.0]})")),
    };
    f.write(QStringLiteral(R"({"type": "FeatureCollection", "crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::32631"}},
                              "features": [%1]})").arg(features.join(QStringLiteral(",\n"))).toUtf8());
}

void TestStudioZoneImport::catalogReadsFieldsAreasAndParts()
{
    const ZoneCatalog c = ZoneCatalog::read(m_path);
    QCOMPARE(c.fields, (QStringList{QStringLiteral("name"), QStringLiteral("code")}));
    QCOMPARE(c.features.size(), size_t(4));
    QCOMPARE(c.otherFeatures, 1);
    const std::vector<double> areas{1.0, 0.25, 0.02, 0.04};
    const std::vector<int> parts{1, 1, 2, 1};
    for (size_t i = 0; i < 4; ++i) {
        // The layer is already in the UTM zone the areas are measured in: only round-off differs.
        QVERIFY2(std::abs(c.features[i].areaKm2 - areas[i]) < 1e-6, qPrintable(QString::number(c.features[i].areaKm2, 'g', 12)));
        QCOMPARE(c.features[i].parts, parts[i]);
    }
    QCOMPARE(c.features[3].values, (QStringList{QString(), QStringLiteral("4")}));
    QVERIFY(!c.isUnique(0)); // South twice, and one missing
    QVERIFY(c.isUnique(1));
    QCOMPARE(c.suggestedNameField(), 1);
}

void TestStudioZoneImport::catalogErrors_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("layer");
    QTest::addColumn<QString>("message");
    QTest::newRow("missing file") << "missing.geojson" << "" << "does not exist";
    QTest::newRow("no such layer") << "beats.geojson" << "districts" << "no layer \"districts\"";
    QTest::newRow("only points") << "points.geojson" << "" << "has no polygon features";
}

void TestStudioZoneImport::catalogErrors()
{
    QFETCH(QString, file);
    QFETCH(QString, layer);
    QFETCH(QString, message);
    QFile points(m_dir.filePath(QStringLiteral("points.geojson")));
    QVERIFY(points.open(QIODevice::WriteOnly));
    points.write(R"({"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {}, "geometry": {"type": "Point", "coordinates": [3, 45]}}]})");
    points.close();
    const QString path = m_dir.filePath(file);
    try {
        ZoneCatalog::read(path, layer);
        QFAIL("expected a PatrolError");
    } catch (const PatrolError &e) {
        QVERIFY2(e.message().contains(path) && e.message().contains(message), qPrintable(e.message()));
    }
}

void TestStudioZoneImport::dialogOffersOnlyAddressableZones_data()
{
    QTest::addColumn<QString>("field");
    QTest::addColumn<QStringList>("checked");
    QTest::addColumn<int>("disabled");
    // By code every value is unique; only the two-part zone 3 is refused.
    QTest::newRow("code") << "code" << QStringList{QStringLiteral("1"), QStringLiteral("2"), QStringLiteral("4")} << 1;
    // By name the two Souths cannot be told apart and the fourth has no name.
    QTest::newRow("name") << "name" << QStringList{QStringLiteral("North")} << 3;
}

void TestStudioZoneImport::dialogOffersOnlyAddressableZones()
{
    QFETCH(QString, field);
    QFETCH(QStringList, checked);
    QFETCH(int, disabled);
    ZoneImportDialog dialog(ZoneCatalog::read(m_path));
    QCOMPARE(dialog.nameField(), QStringLiteral("code")); // the suggestion
    dialog.fieldBox()->setCurrentText(field);
    QCOMPARE(dialog.nameField(), field);
    QCOMPARE(dialog.featureList()->topLevelItemCount(), 4);
    int off = 0;
    for (int row = 0; row < 4; ++row)
        off += (dialog.featureList()->topLevelItem(row)->flags() & Qt::ItemIsEnabled) ? 0 : 1;
    QCOMPARE(off, disabled);
    QCOMPARE(dialog.selectedValues(), checked);
    auto *ok = dialog.findChild<QDialogButtonBox *>()->button(QDialogButtonBox::Ok);
    QVERIFY(ok->isEnabled());
    dialog.setAllChecked(false);
    QVERIFY(dialog.selectedValues().isEmpty());
    QVERIFY(!ok->isEnabled());
    dialog.setAllChecked(true);
    QCOMPARE(dialog.selectedValues(), checked); // refused rows stay out
    QVERIFY(dialog.noteLabel()->isVisibleTo(&dialog));
}

void TestStudioZoneImport::importIsOneUndoStep()
{
    testing::BuildLog log;
    std::unique_ptr<MainWindow> window(testing::newTestWindow(testing::fakeBuilder(&log, QThread::currentThread())));
    QVERIFY(QTest::qWaitForWindowExposed(window.get()));
    window->session()->zoneEditor()->importZones(m_path, QStringLiteral("code"), {QStringLiteral("1"), QStringLiteral("2"), QStringLiteral("4")});
    ZoneListModel *zones = window->session()->zoneModel();
    QCOMPARE(zones->rowCount(), 3);
    QCOMPARE(window->session()->project().zones.size(), size_t(3));
    const ProjectZone &second = window->session()->project().zones[1];
    QCOMPARE(second.name, QStringLiteral("2"));
    QCOMPARE(second.source.attribute, QStringLiteral("code"));
    QCOMPARE(second.source.value, QStringLiteral("2"));
    QCOMPARE(second.source.path, QFileInfo(m_path).absoluteFilePath());
    QCOMPARE(window->session()->project().selectedZone, 0);
    QCOMPARE(window->session()->undoStack()->count(), 1);
    window->session()->undoStack()->undo();
    QCOMPARE(zones->rowCount(), 0);
    window->session()->undoStack()->redo();
    QCOMPARE(zones->rowCount(), 3);
    QCOMPARE(window->session()->project().zones[2].source.value, QStringLiteral("4"));
}

QTEST_MAIN(TestStudioZoneImport)
#include "TestStudioZoneImport.moc"
