// The studio's document without its window: opening, zone edits with undo, errors, runs and the
// worker-thread grid export, observed through the session's signals alone.

#include "DataPaths.h"
#include "MesaSample.h"
#include "TestLearnFixtures.h"
#include "TestStudioFixtures.h"
#include "TestPaths.h"

#include "env/PatrolGraph.h"
#include "grid/GridBuilder.h"
#include "studio/RunController.h"
#include "studio/StudioSession.h"
#include "studio/TrainingTask.h"
#include "studio/ZoneEditor.h"
#include "studio/ZoneListModel.h"

#include <QFile>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

using namespace patrol;
using namespace patrol::studio;
using namespace patrol::studio::testing;

class TestStudioSession : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void opensTheMesaSampleAndBuildsItsGridOnce();
    void zoneEditsAreUndoable_data();
    void zoneEditsAreUndoable();
    void failedOpenKeepsTheProject();
    void runsChangedWhenARunIsAdded();
    void trainingFollowsTheProject();
    void exportsTheGridOnAWorker_data();
    void exportsTheGridOnAWorker();

private:
    // A session on the fake builder with the small project of the fixtures opened and built.
    std::unique_ptr<StudioSession> openedFakeSession(const QTemporaryDir &dir);
    BuildLog m_log;
};

void TestStudioSession::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true); // the recent-projects list in a test location
}

std::unique_ptr<StudioSession> TestStudioSession::openedFakeSession(const QTemporaryDir &dir)
{
    auto session = std::make_unique<StudioSession>(fakeBuilder(&m_log, QThread::currentThread()));
    QSignalSpy built(session.get(), &StudioSession::gridChanged);
    if (!session->openProject(writeProject(dir)) || !built.wait(5000))
        return nullptr;
    return session;
}

void TestStudioSession::opensTheMesaSampleAndBuildsItsGridOnce()
{
    const QString path = DataPaths::sampleProjectPath();
    QVERIFY2(QFileInfo::exists(path), qPrintable(path));
    const StudioProject sample = StudioProject::load(path);
    GridRequest request = test::mesaSampleRequest();
    request.parameters = sample.scenario;
    const GridBuildResult direct = GridBuilder::build(request);
    QVERIFY(direct.statistics.zoneNodes > 0);

    StudioSession session;
    QStringList order;
    connect(&session, &StudioSession::projectChanged, this, [&] { order << QStringLiteral("project"); });
    connect(&session, &StudioSession::gridChanged, this, [&] { order << QStringLiteral("grid"); });
    QSignalSpy grids(&session, &StudioSession::gridChanged);
    QVERIFY(session.openProject(path));
    QVERIFY(grids.wait(60000));
    QVERIFY(!grids.wait(300)); // no second build
    QCOMPARE(order, (QStringList{QStringLiteral("project"), QStringLiteral("grid")}));
    const auto result = grids.first().first().value<std::shared_ptr<const GridBuildResult>>();
    QVERIFY(result);
    QCOMPARE(result, session.result());
    QCOMPARE(result->statistics.zoneNodes, direct.statistics.zoneNodes);
    QCOMPARE(result->cells.zoneNodeCount(), direct.cells.zoneNodeCount());
    QCOMPARE(result->cells.size(), direct.cells.size());
    // The one graph of this grid, shared by the docks.
    QVERIFY(session.graph());
    QCOMPARE(session.graph()->nodeCount(), direct.cells.size());
    QCOMPARE(session.graph()->zoneNodeCount(), direct.cells.zoneNodeCount());
    QCOMPARE(session.cells().get(), &result->cells);
    QCOMPARE(session.project().name, sample.name);
    QCOMPARE(session.projectPath(), QFileInfo(path).absoluteFilePath());
    QVERIFY(!session.isModified()); // building the grid is no edit
    QCOMPARE(session.recentProjects().value(0), QFileInfo(path).absoluteFilePath());
}

void TestStudioSession::zoneEditsAreUndoable_data()
{
    QTest::addColumn<QString>("edit");
    QTest::addColumn<int>("zonesAfter");
    QTest::addColumn<QString>("undoText");
    QTest::newRow("import one") << QStringLiteral("import") << 2 << QStringLiteral("Add zone “zone”");
    QTest::newRow("import three") << QStringLiteral("importMany") << 4 << QStringLiteral("Import 3 zone(s)");
    QTest::newRow("rename") << QStringLiteral("rename") << 1 << QStringLiteral("Rename zone to “Centre”");
    QTest::newRow("delete") << QStringLiteral("delete") << 0 << QString();
}

void TestStudioSession::zoneEditsAreUndoable()
{
    QFETCH(QString, edit);
    QFETCH(int, zonesAfter);
    QFETCH(QString, undoText);
    QTemporaryDir dir;
    const auto session = openedFakeSession(dir);
    QVERIFY(session);
    QCOMPARE(session->zoneModel()->rowCount(), 1);
    QVERIFY(!session->isModified());
    const std::vector<ProjectZone> before = session->project().zones;

    QSignalSpy zonesChanged(session.get(), &StudioSession::zonesChanged);
    QSignalSpy modified(session.get(), &StudioSession::modifiedChanged);
    const QString zoneFile = TestPaths::resources(u"/samples/mesa/zone.geojson");
    ZoneEditor *editor = session->zoneEditor();
    if (edit == QLatin1String("import"))
        editor->importZone(zoneFile);
    else if (edit == QLatin1String("importMany"))
        editor->importZones(zoneFile, QStringLiteral("name"), {QStringLiteral("a"), QStringLiteral("b"), QStringLiteral("c")});
    else if (edit == QLatin1String("rename"))
        editor->renameZone(0, QStringLiteral("Centre"));
    else
        editor->deleteZone(0);

    QVERIFY(zonesChanged.size() >= 1);
    QCOMPARE(session->zoneModel()->rowCount(), zonesAfter);
    QCOMPARE(static_cast<int>(session->project().zones.size()), zonesAfter);
    QVERIFY(session->isModified());
    QCOMPARE(modified.size(), 1);
    QCOMPARE(modified.first().first().toBool(), true);
    if (!undoText.isEmpty())
        QCOMPARE(session->undoStack()->undoText(), undoText);
    if (zonesAfter > 1)
        QCOMPARE(session->project().selectedZone, 1); // an added zone is selected

    session->undoStack()->undo();
    QCOMPARE(session->zoneModel()->rowCount(), 1);
    QVERIFY(session->project().zones == before);
    QVERIFY(!session->isModified()); // back to the saved zones
    QCOMPARE(modified.size(), 2);
    QCOMPARE(modified.last().first().toBool(), false);
    session->undoStack()->redo();
    QCOMPARE(session->zoneModel()->rowCount(), zonesAfter);
    QVERIFY(session->isModified());
}

void TestStudioSession::failedOpenKeepsTheProject()
{
    QTemporaryDir dir;
    const auto session = openedFakeSession(dir);
    QVERIFY(session);
    const StudioProject before = session->project();
    const QString pathBefore = session->projectPath();
    QSignalSpy errors(session.get(), &StudioSession::errorReported);
    QSignalSpy changed(session.get(), &StudioSession::projectChanged);
    const QString missing = dir.filePath(QStringLiteral("nowhere.patrolproj"));
    QVERIFY(!session->openProject(missing));
    QCOMPARE(errors.size(), 1);
    QVERIFY2(errors.first().first().toString().contains(QStringLiteral("nowhere.patrolproj")), qPrintable(errors.first().first().toString()));
    QCOMPARE(changed.size(), 0);
    QVERIFY(session->project() == before);
    QCOMPARE(session->projectPath(), pathBefore);
    QVERIFY(session->result()); // the grid stays too
}

void TestStudioSession::runsChangedWhenARunIsAdded()
{
    QTemporaryDir dir;
    const auto session = openedFakeSession(dir);
    QVERIFY(session);
    QSignalSpy runs(session.get(), &StudioSession::runsChanged);
    const QString run = session->runsFolder() + QStringLiteral("/run-1");
    QCOMPARE(session->runsFolder(), dir.filePath(QStringLiteral("test-runs")));
    session->addRun(run);
    QCOMPARE(runs.size(), 1);
    QCOMPARE(runs.first().first().toStringList(), QStringList{run});
    QCOMPARE(session->project().runs, QStringList{run});
    QVERIFY(session->isModified()); // the project now refers to the run
    session->addRun(run); // a resumed run is not added twice
    QCOMPARE(runs.size(), 1);
    session->removeRun(run);
    QCOMPARE(runs.size(), 2);
    QVERIFY(runs.last().first().toStringList().isEmpty());
    QVERIFY(session->project().runs.isEmpty());
}

void TestStudioSession::trainingFollowsTheProject()
{
    QTemporaryDir dir;
    const auto session = openedFakeSession(dir);
    QVERIFY(session);
    RunController *training = session->training();
    // It trains on the grid's cells and puts its runs beside the project, which refers to them.
    QVERIFY(training->hasCells());
    QCOMPARE(training->runsFolder(), session->runsFolder());
    TrainerSettings settings;
    settings.learn = patrol::testing::tinyLearnConfig(1);
    settings.scenario.agents = 1;
    settings.scenario.lineOfSight = 1;
    QSignalSpy finished(training->task(), &TrainingTask::finished);
    QSignalSpy runs(session.get(), &StudioSession::runsChanged);
    QVERIFY(training->start(settings));
    QCOMPARE(runs.size(), 1);
    const QString runDir = training->currentRunDir();
    QCOMPARE(QFileInfo(runDir).absolutePath(), QFileInfo(session->runsFolder()).absoluteFilePath());
    QCOMPARE(session->project().runs, QStringList{runDir});
    QVERIFY(QFileInfo::exists(runDir + QStringLiteral("/cells.jsonl")));
    QVERIFY(finished.wait(60000));
    QVERIFY(!finished.first().first().value<TrainResult>().canceled);
    // Another project: nothing to train on until its grid is built.
    session->newProject();
    QVERIFY(!training->hasCells());
    QVERIFY(!training->start(settings));
}

void TestStudioSession::exportsTheGridOnAWorker_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<QByteArray>("expected"); // a line the file holds
    QTest::newRow("statistics csv") << QStringLiteral("grid.csv") << QByteArray("zone_nodes,2");
    QTest::newRow("statistics json") << QStringLiteral("grid.json") << QByteArray("\"zone_nodes\": 2");
    QTest::newRow("cell table") << QStringLiteral("grid.jsonl") << QByteArray("\"est\":100");
}

void TestStudioSession::exportsTheGridOnAWorker()
{
    QFETCH(QString, file);
    QFETCH(QByteArray, expected);
    QTemporaryDir dir;
    const auto session = openedFakeSession(dir);
    QVERIFY(session);
    QSignalSpy exported(session.get(), &StudioSession::gridExported);
    QSignalSpy errors(session.get(), &StudioSession::errorReported);
    const QString path = dir.filePath(file);
    QVERIFY(session->exportGrid(path));
    QVERIFY(exported.wait(5000));
    QCOMPARE(exported.first().first().toString(), path);
    QCOMPARE(errors.size(), 0);
    QFile written(path);
    QVERIFY(written.open(QIODevice::ReadOnly));
    const QByteArray content = written.readAll();
    QVERIFY2(content.contains(expected), content.left(400).constData());
    // An unknown format is refused at once, naming the file.
    QVERIFY(!session->exportGrid(dir.filePath(QStringLiteral("grid.txt"))));
    QCOMPARE(errors.size(), 1);
    QVERIFY(errors.first().first().toString().contains(QStringLiteral("grid.txt")));
}

QTEST_MAIN(TestStudioSession)
#include "TestStudioSession.moc"
