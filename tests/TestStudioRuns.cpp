// The Runs dock: every run of the project with its config, seed, status, best W3 and
// duration, read back from the run folders; Reopen, Resume, Duplicate and Delete; runs kept in the
// project file. Real tiny VDPPO runs on the 40-node hotspot grid of TestLearnFixtures.h (N = 3,
// L = 1, random start, seed 7; 1,600 env steps per iteration), as TestStudioTraining. The expected
// values are parsed from the run folders' files here, independently of RunSummary.

#include "TestLearnFixtures.h"
#include "TestStudioFixtures.h"
#include "learn/RunFolder.h"
#include "learn/RunSummary.h"
#include "studio/RunListModel.h"
#include "studio/RunsDock.h"
#include "StudioProject.h"
#include "TrainingCurves.h"
#include "studio/RunController.h"
#include "studio/TrainingDock.h"
#include "studio/TrainingTask.h"

#include <QAbstractItemModelTester>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTabWidget>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>

using namespace patrol;
using namespace patrol::studio;

namespace {

constexpr int kIterations = 4;

QList<QJsonObject> jsonLines(const QString &path)
{
    QList<QJsonObject> lines;
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return lines;
    for (const QByteArray &line : f.readAll().split('\n'))
        if (!line.trimmed().isEmpty())
            lines << QJsonDocument::fromJson(line).object();
    return lines;
}

QByteArray fileBytes(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// Copies a run folder into `parent` (same folder name).
QString copyRun(const QString &run, const QString &parent)
{
    const QString copy = QDir(parent).filePath(QFileInfo(run).fileName());
    QDir().mkpath(copy);
    for (const QString &name : QDir(run).entryList(QDir::Files))
        QFile::copy(QDir(run).filePath(name), QDir(copy).filePath(name));
    return copy;
}

void writeFile(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(bytes);
}

QVariant value(const RunListModel &model, int row, int column)
{
    return model.data(model.index(row, column), RunListModel::ValueRole);
}

} // namespace

class TestStudioRuns : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void listShowsTheRun();
    void reopenAndDuplicate();
    void cancelThenResume();
    void closedMidRunIsInterrupted();
    void projectKeepsItsRuns();
    void deleteRemovesTheFolder();
    void unreadableRun_data();
    void unreadableRun();
    void screenshot();

private:
    static void configure(TrainingDock &dock, const QString &runs, int iterations)
    {
        dock.setShowDialogs(false);
        dock.runs()->setCells(std::make_shared<CellTable>(patrol::testing::hotspotGrid()), QStringLiteral("Hotspot block"));
        dock.runs()->setRunsFolder(runs);
        dock.agentsBox()->setValue(3);
        dock.losBox()->setValue(1);
        dock.startBox()->setCurrentIndex(dock.startBox()->findData(int(StartMode::Random)));
        dock.seedBox()->setValue(7);
        dock.setLearnOverride([iterations](LearnConfig &c) { c = patrol::testing::tinyLearnConfig(iterations); });
    }
    // Starts a run and returns once its first iteration record has arrived.
    static void startAndWaitForOneIteration(TrainingDock &dock)
    {
        QSignalSpy records(dock.curves(), &TrainingCurves::recordAdded);
        QVERIFY(dock.startTraining());
        while (dock.curves()->steps.isEmpty())
            QVERIFY(records.wait(60000));
    }
    // Resumes `row` and waits for the run to finish; checks it continued to the reference.
    void resumeToTheEnd(RunsDock &runs, TrainingDock &dock, int row);

    QTemporaryDir m_dir;
    QString m_reference; // an uninterrupted run of kIterations iterations
    QStringList m_shots; // copies of runs before their resume (canceled, interrupted), for the screenshot
};

void TestStudioRuns::initTestCase()
{
    QVERIFY(m_dir.isValid());
    RunController controller;
    TrainingDock dock(&controller);
    configure(dock, m_dir.filePath(QStringLiteral("reference")), kIterations);
    QSignalSpy finished(dock.task(), &TrainingTask::finished);
    QSignalSpy errors(dock.runs(), &RunController::errorReported);
    QVERIFY(dock.startTraining());
    QVERIFY2(finished.wait(120000), qPrintable(errors.isEmpty() ? QString() : errors.last().at(0).toString()));
    m_reference = dock.runs()->currentRunDir();
    QVERIFY(!finished.at(0).at(0).value<TrainResult>().canceled);
}

void TestStudioRuns::listShowsTheRun()
{
    RunController controller;
    TrainingDock dock(&controller);
    RunsDock runs(&controller);
    QAbstractItemModelTester tester(runs.model(), QAbstractItemModelTester::FailureReportingMode::QtTest);
    runs.setRuns({m_reference});
    const RunListModel &m = *runs.model();
    QCOMPARE(m.rowCount(), 1);
    QCOMPARE(m.columnCount(), int(RunListModel::ColumnCount));
    // Expected values from the folder's files, parsed here.
    const QJsonObject config = QJsonDocument::fromJson(fileBytes(m_reference + QStringLiteral("/config.json"))).object();
    double bestW3 = -1.0, envSteps = 0.0;
    for (const QJsonObject &r : jsonLines(m_reference + QStringLiteral("/metrics.jsonl"))) {
        if (r.value(QStringLiteral("type")).toString() == QLatin1String("evaluation"))
            bestW3 = std::max(bestW3, r.value(QStringLiteral("w3")).toDouble());
        if (r.value(QStringLiteral("type")).toString() == QLatin1String("iteration"))
            envSteps = r.value(QStringLiteral("env_steps")).toDouble();
    }
    const QList<QJsonObject> timing = jsonLines(m_reference + QStringLiteral("/timing.jsonl"));
    QCOMPARE(timing.size(), kIterations);
    QVERIFY(bestW3 >= 0.0);
    QCOMPARE(value(m, 0, RunListModel::Name).toString(), QFileInfo(m_reference).fileName());
    // The zone the studio trained it on, as config.json records it.
    QCOMPARE(config.value(QStringLiteral("zone")).toString(), QStringLiteral("Hotspot block"));
    QCOMPARE(value(m, 0, RunListModel::Zone).toString(), QStringLiteral("Hotspot block"));
    QCOMPARE(value(m, 0, RunListModel::Algorithm).toString(), QStringLiteral("VDPPO"));
    QCOMPARE(config.value(QStringLiteral("learn")).toObject().value(QStringLiteral("algorithm")).toString(), QStringLiteral("vdppo"));
    QCOMPARE(value(m, 0, RunListModel::Preset).toString(), config.value(QStringLiteral("preset")).toString());
    QCOMPARE(value(m, 0, RunListModel::Agents).toInt(), 3);
    QCOMPARE(value(m, 0, RunListModel::LineOfSight).toInt(), 1);
    QCOMPARE(value(m, 0, RunListModel::Start).toString(), QStringLiteral("random"));
    QCOMPARE(value(m, 0, RunListModel::Seed).toString(), QStringLiteral("7"));
    QCOMPARE(value(m, 0, RunListModel::Status).toString(), QStringLiteral("finished"));
    QCOMPARE(m.data(m.index(0, RunListModel::Status)).toString(), RunListModel::statusText(RunStatus::Finished));
    QCOMPARE(value(m, 0, RunListModel::EnvSteps).toLongLong(), static_cast<long long>(envSteps));
    QCOMPARE(envSteps, double(kIterations * 1600));
    QCOMPARE(value(m, 0, RunListModel::BestW3).toDouble(), bestW3);
    QCOMPARE(m.data(m.index(0, RunListModel::BestW3)).toString(), QString::number(bestW3, 'f', 3));
    // A run of `patrol train` records no zone: the column names its cells file; a zone that is
    // not a name makes the folder unreadable, saying so.
    for (const QJsonValue &zone : {QJsonValue(QJsonValue::Undefined), QJsonValue(5)}) {
        const QString copy = copyRun(m_reference, m_dir.filePath(zone.isUndefined() ? QStringLiteral("no-zone") : QStringLiteral("bad-zone")));
        QJsonObject edited = config;
        if (zone.isUndefined())
            edited.remove(QStringLiteral("zone"));
        else
            edited.insert(QStringLiteral("zone"), zone);
        QFile f(copy + QStringLiteral("/config.json"));
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        QVERIFY(f.write(QJsonDocument(edited).toJson()) > 0);
        f.close();
        RunListModel other;
        other.setRuns({copy});
        if (zone.isUndefined()) {
            QVERIFY(other.summary(0));
            QVERIFY(value(other, 0, RunListModel::Zone).isNull());
            const QString cells = config.value(QStringLiteral("cells")).toObject().value(QStringLiteral("path")).toString();
            QVERIFY(cells.endsWith(QStringLiteral("/cells.jsonl")));
            QCOMPARE(other.data(other.index(0, RunListModel::Zone)).toString(), QStringLiteral("cells.jsonl"));
        } else {
            QVERIFY(!other.summary(0));
            QVERIFY2(other.error(0).contains(QStringLiteral("field \"zone\": expected the zone's name")), qPrintable(other.error(0)));
        }
    }
    // One training session: the duration is its last wall time.
    QCOMPARE(value(m, 0, RunListModel::Duration).toDouble(), timing.last().value(QStringLiteral("wall_s")).toDouble());
    QVERIFY(value(m, 0, RunListModel::Duration).toDouble() > 0.0);
    // A finished run cannot be resumed, but can be reopened and duplicated.
    runs.selectRow(0);
    QVERIFY(runs.reopenButton()->isEnabled());
    QVERIFY(!runs.resumeButton()->isEnabled());
    QVERIFY(runs.duplicateButton()->isEnabled());
    QVERIFY(runs.deleteButton()->isEnabled());
    QSignalSpy errors(dock.runs(), &RunController::errorReported);
    QVERIFY(!runs.resume(0));
    QCOMPARE(errors.size(), 1);
}

void TestStudioRuns::reopenAndDuplicate()
{
    RunController controller;
    TrainingDock dock(&controller);
    dock.setShowDialogs(false);
    RunsDock runs(&controller);
    runs.setRuns({m_reference});
    dock.agentsBox()->setValue(6);
    dock.seedBox()->setValue(99);
    QVERIFY(runs.reopen(0));
    QCOMPARE(dock.runs()->viewedRun(), QFileInfo(m_reference).absoluteFilePath());
    TrainingCurves expected;
    QVERIFY(expected.load(m_reference) > 0);
    QCOMPARE(dock.curves()->steps, expected.steps);
    QCOMPARE(dock.curves()->rewardMean, expected.rewardMean);
    QCOMPARE(dock.curves()->w3, expected.w3);
    QCOMPARE(dock.curves()->baselineW[0], expected.baselineW[0]);
    QCOMPARE(dock.agentsBox()->value(), 3);
    QCOMPARE(dock.losBox()->value(), 1);
    QCOMPARE(dock.seedBox()->value(), 7);
    QCOMPARE(dock.startBox()->currentData().toInt(), int(StartMode::Random));
    // Duplicate: the settings go to the panel; Start then makes a new run of its own.
    dock.agentsBox()->setValue(6);
    QVERIFY(runs.duplicate(0));
    QCOMPARE(dock.agentsBox()->value(), 3);
    QCOMPARE(dock.seedBox()->value(), 7);
    QCOMPARE(dock.algorithmBox()->currentData().toInt(), int(LearnAlgorithm::Vdppo));
    QCOMPARE(runs.model()->rowCount(), 1);
}

void TestStudioRuns::resumeToTheEnd(RunsDock &runs, TrainingDock &dock, int row)
{
    QSignalSpy finished(dock.task(), &TrainingTask::finished);
    QSignalSpy errors(dock.runs(), &RunController::errorReported);
    const QString dir = runs.model()->runDir(row);
    QVERIFY(runs.resume(row));
    QCOMPARE(value(*runs.model(), row, RunListModel::Status).toString(), QStringLiteral("running"));
    QVERIFY(!runs.resumeButton()->isEnabled());
    QVERIFY2(finished.wait(120000), qPrintable(errors.isEmpty() ? QString() : errors.last().at(0).toString()));
    QVERIFY(!finished.at(0).at(0).value<TrainResult>().canceled);
    QCOMPARE(runs.model()->rowCount(), 1); // resumed in place, not a new run
    QCOMPARE(value(*runs.model(), row, RunListModel::Status).toString(), QStringLiteral("finished"));
    // The trainer continues deterministically: the metrics equal the uninterrupted run's.
    const QList<QJsonObject> resumed = jsonLines(dir + QStringLiteral("/metrics.jsonl"));
    const QList<QJsonObject> reference = jsonLines(m_reference + QStringLiteral("/metrics.jsonl"));
    QCOMPARE(resumed.size(), reference.size());
    for (int k = 0; k < reference.size(); ++k)
        QCOMPARE(resumed[k], reference[k]);
    // ... and the dock's curves continued from the records before the interruption.
    TrainingCurves expected;
    expected.load(m_reference);
    QCOMPARE(dock.curves()->steps, expected.steps);
    QCOMPARE(dock.curves()->rewardMean, expected.rewardMean);
    QCOMPARE(dock.curves()->policyLoss, expected.policyLoss);
    QCOMPARE(dock.curves()->evalSteps, expected.evalSteps);
    QCOMPARE(dock.curves()->w3, expected.w3);
    QCOMPARE(dock.curves()->baselineW[0], expected.baselineW[0]);
    // Two training sessions: the duration adds the first's wall time up to the checkpoint.
    const RunStatusMarker marker = *RunFolder(dir).readStatus();
    QCOMPARE(marker.segments.size(), 2);
    QCOMPARE(marker.segments[0], 0);
    QVERIFY(marker.segments[1] >= 0 && marker.segments[1] < kIterations);
    double expectedDuration = 0.0;
    const QList<QJsonObject> timing = jsonLines(dir + QStringLiteral("/timing.jsonl"));
    QCOMPARE(timing.size(), kIterations);
    for (const QJsonObject &t : timing)
        if (t.value(QStringLiteral("iteration")).toInt() == marker.segments[1] || t.value(QStringLiteral("iteration")).toInt() == kIterations)
            expectedDuration += t.value(QStringLiteral("wall_s")).toDouble();
    QCOMPARE(value(*runs.model(), row, RunListModel::Duration).toDouble(), expectedDuration);
}

void TestStudioRuns::cancelThenResume()
{
    RunController controller;
    TrainingDock dock(&controller);
    configure(dock, m_dir.filePath(QStringLiteral("resumed")), kIterations);
    RunsDock runs(&controller);
    runs.setShowDialogs(false);
    QSignalSpy finished(dock.task(), &TrainingTask::finished);
    startAndWaitForOneIteration(dock);
    // The new run is listed, running; it cannot be deleted while it trains.
    QCOMPARE(runs.model()->rowCount(), 1);
    QCOMPARE(value(*runs.model(), 0, RunListModel::Status).toString(), QStringLiteral("running"));
    QCOMPARE(runs.selectedRow(), 0);
    QVERIFY(!runs.deleteButton()->isEnabled());
    QSignalSpy refused(&runs, &RunsDock::errorReported);
    QVERIFY(!runs.deleteRun(0));
    QCOMPARE(refused.size(), 1);
    QVERIFY(QFileInfo::exists(dock.runs()->currentRunDir()));
    dock.cancelButton()->click();
    QVERIFY(finished.wait(5000));
    QVERIFY(finished.at(0).at(0).value<TrainResult>().canceled);
    QCOMPARE(value(*runs.model(), 0, RunListModel::Status).toString(), QStringLiteral("canceled"));
    QVERIFY(value(*runs.model(), 0, RunListModel::EnvSteps).toLongLong() < kIterations * 1600);
    QVERIFY(runs.resumeButton()->isEnabled());
    m_shots << copyRun(dock.runs()->currentRunDir(), m_dir.filePath(QStringLiteral("canceled")));
    resumeToTheEnd(runs, dock, 0);
    m_shots << dock.runs()->currentRunDir();
}

void TestStudioRuns::closedMidRunIsInterrupted()
{
    QTemporaryDir dir;
    QString runDir;
    {
        // The studio closes while it trains: the task is destroyed mid-run.
        RunController controller;
        TrainingDock dock(&controller);
        configure(dock, dir.path(), kIterations);
        startAndWaitForOneIteration(dock);
        runDir = dock.runs()->currentRunDir();
    }
    const RunSummary summary = RunSummary::read(runDir);
    QCOMPARE(summary.status, RunStatus::Interrupted);
    QVERIFY(summary.isResumable());
    QCOMPARE(RunFolder(runDir).readStatus()->status, RunStatus::Interrupted);
    // A new studio lists it as interrupted and resumes it.
    RunController controller;
    TrainingDock dock(&controller);
    dock.setShowDialogs(false);
    RunsDock runs(&controller);
    runs.setRuns({runDir});
    QCOMPARE(value(*runs.model(), 0, RunListModel::Status).toString(), QStringLiteral("interrupted"));
    runs.selectRow(0);
    QVERIFY(runs.resumeButton()->isEnabled());
    m_shots << copyRun(runDir, m_dir.filePath(QStringLiteral("interrupted")));
    resumeToTheEnd(runs, dock, 0);
}

void TestStudioRuns::projectKeepsItsRuns()
{
    QTemporaryDir dir;
    const QString path = patrol::studio::testing::writeProject(dir);
    {
        StudioProject project = StudioProject::load(path);
        project.runs = {m_reference};
        project.save(path);
    }
    patrol::studio::testing::BuildLog log;
    for (int round = 0; round < 2; ++round) {
        // Open, check, close (twice: what a reopened project shows survives a close).
        std::unique_ptr<MainWindow> window(patrol::studio::testing::newTestWindow(patrol::studio::testing::fakeBuilder(&log, QThread::currentThread())));
        QVERIFY(QTest::qWaitForWindowExposed(window.get()));
        QVERIFY(window->session()->openProject(path));
        const RunListModel &m = *window->runsDock()->model();
        QCOMPARE(m.rowCount(), 1);
        QCOMPARE(QFileInfo(m.runDir(0)).absoluteFilePath(), QFileInfo(m_reference).absoluteFilePath());
        QCOMPARE(value(m, 0, RunListModel::Status).toString(), QStringLiteral("finished"));
        QCOMPARE(value(m, 0, RunListModel::Seed).toString(), QStringLiteral("7"));
        QVERIFY(window->session()->saveProject(path));
        window->close();
    }
}

void TestStudioRuns::deleteRemovesTheFolder()
{
    // A copy of the reference run, deleted through the dock.
    QTemporaryDir dir;
    const QString copy = dir.filePath(QStringLiteral("run-copy"));
    QVERIFY(QDir().mkpath(copy));
    for (const QString &name : QDir(m_reference).entryList(QDir::Files))
        QVERIFY(QFile::copy(QDir(m_reference).filePath(name), QDir(copy).filePath(name)));
    RunController controller;
    TrainingDock dock(&controller);
    RunsDock runs(&controller);
    runs.setShowDialogs(false);
    runs.setRuns({copy, m_reference});
    QCOMPARE(value(*runs.model(), 0, RunListModel::Status).toString(), QStringLiteral("finished"));
    QSignalSpy deleted(&runs, &RunsDock::runDeleted);
    QVERIFY(runs.deleteRun(0));
    QVERIFY(!QFileInfo::exists(copy));
    QCOMPARE(deleted.size(), 1);
    QCOMPARE(deleted.at(0).at(0).toString(), copy);
    QCOMPARE(runs.runs(), QStringList{m_reference});
    QVERIFY(QFileInfo::exists(m_reference + QStringLiteral("/checkpoint.pt")));
    // A folder that is not a run is left alone.
    const QString other = dir.filePath(QStringLiteral("not-a-run"));
    QVERIFY(QDir().mkpath(other));
    writeFile(other + QStringLiteral("/notes.txt"), "keep");
    runs.setRuns({other});
    QSignalSpy errors(&runs, &RunsDock::errorReported);
    QVERIFY(!runs.deleteRun(0));
    QCOMPARE(errors.size(), 1);
    QVERIFY(QFileInfo::exists(other + QStringLiteral("/notes.txt")));
}

void TestStudioRuns::unreadableRun_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<QByteArray>("content");
    QTest::addColumn<QStringList>("named"); // what the message must name
    QTest::newRow("no config") << QString() << QByteArray() << QStringList{"config.json"};
    QTest::newRow("corrupt config") << "config.json" << QByteArray("{\"scenario\": ") << QStringList{"config.json", "JSON object"};
    QTest::newRow("config without scenario") << "config.json" << QByteArray("{\"learn\": {}, \"seed\": \"1\"}") << QStringList{"config.json", "\"scenario\""};
    QTest::newRow("numeric seed") << "config.json" << QByteArray("{\"scenario\": {}, \"learn\": {}, \"seed\": 7}") << QStringList{"config.json", "\"seed\""};
    QTest::newRow("bad scenario") << "config.json" << QByteArray("{\"scenario\": {\"init\": \"sideways\"}, \"learn\": {}, \"seed\": \"1\"}")
                                  << QStringList{"config.json", "\"init\""};
    QTest::newRow("metrics w3") << "metrics.jsonl" << QByteArray("{\"type\": \"baseline\", \"w3\": 0.5}\n{\"type\": \"evaluation\", \"w3\": \"high\", \"env_steps\": 1600}\n")
                                << QStringList{"metrics.jsonl line 2", "\"w3\""};
    QTest::newRow("iteration beyond int") << "metrics.jsonl" << QByteArray("{\"type\": \"iteration\", \"iteration\": 1e111, \"env_steps\": 1600}\n")
                                          << QStringList{"metrics.jsonl line 1", "\"iteration\"", "whole number"};
    QTest::newRow("env steps 2.5") << "metrics.jsonl" << QByteArray("{\"type\": \"iteration\", \"iteration\": 1, \"env_steps\": 2.5}\n")
                                   << QStringList{"metrics.jsonl line 1", "\"env_steps\"", "whole number"};
    QTest::newRow("metrics not json") << "metrics.jsonl" << QByteArray("{\"type\": \"iteration\"\n") << QStringList{"metrics.jsonl line 1", "JSON object"};
    QTest::newRow("timing wall") << "timing.jsonl" << QByteArray("{\"iteration\": 1}\n") << QStringList{"timing.jsonl line 1", "\"wall_s\""};
    QTest::newRow("status") << "status.json" << QByteArray("{\"status\": \"done\"}") << QStringList{"status.json", "\"status\""};
}

void TestStudioRuns::unreadableRun()
{
    QFETCH(QString, file);
    QFETCH(QByteArray, content);
    QFETCH(QStringList, named);
    QTemporaryDir dir;
    const QString run = dir.filePath(QStringLiteral("run"));
    QVERIFY(QDir().mkpath(run));
    if (file != QLatin1String("config.json") && !file.isEmpty())
        QVERIFY(QFile::copy(m_reference + QStringLiteral("/config.json"), run + QStringLiteral("/config.json")));
    if (!file.isEmpty())
        writeFile(QDir(run).filePath(file), content);
    QString message;
    try {
        RunSummary::read(run);
    } catch (const PatrolError &e) {
        message = e.message();
    }
    QVERIFY2(!message.isEmpty(), "no PatrolError");
    for (const QString &n : named)
        QVERIFY2(message.contains(n), qPrintable(message));
    // The dock keeps the row, says it is unreadable and why.
    RunController controller;
    TrainingDock dock(&controller);
    RunsDock runs(&controller);
    runs.setRuns({run});
    QCOMPARE(runs.model()->rowCount(), 1);
    QVERIFY(!runs.model()->summary(0).has_value());
    QCOMPARE(value(*runs.model(), 0, RunListModel::Status).toString(), QStringLiteral("unreadable"));
    QCOMPARE(runs.model()->data(runs.model()->index(0, RunListModel::Status), Qt::ToolTipRole).toString(), message);
    runs.selectRow(0);
    QVERIFY(!runs.reopenButton()->isEnabled());
    QVERIFY(!runs.resumeButton()->isEnabled());
}

void TestStudioRuns::screenshot()
{
    // docs/screenshot-runs.png: PATROL_SCREENSHOTS=<folder> to write it.
    if (!qEnvironmentVariableIsSet("PATROL_SCREENSHOTS"))
        QSKIP("PATROL_SCREENSHOTS not set");
    QTemporaryDir dir;
    const QString path = patrol::studio::testing::writeProject(dir);
    StudioProject project = StudioProject::load(path);
    project.runs = QStringList{m_reference} + m_shots;
    project.save(path);
    patrol::studio::testing::BuildLog log;
    std::unique_ptr<MainWindow> window(patrol::studio::testing::newTestWindow(patrol::studio::testing::fakeBuilder(&log, QThread::currentThread())));
    window->resize(1500, 900);
    QVERIFY(QTest::qWaitForWindowExposed(window.get()));
    QVERIFY(window->session()->openProject(path));
    window->addDockWidget(Qt::BottomDockWidgetArea, window->runsDock());
    window->runsDock()->show();
    window->runsDock()->selectRow(0);
    QVERIFY(window->runsDock()->reopen(0));
    window->trainingDock()->raise();
    window->trainingDock()->tabs()->setCurrentIndex(2);
    QTest::qWait(800);
    QVERIFY(window->grab().save(qEnvironmentVariable("PATROL_SCREENSHOTS") + QStringLiteral("/screenshot-runs.png")));
}

QTEST_MAIN(TestStudioRuns)
#include "TestStudioRuns.moc"
