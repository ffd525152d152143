// Sweeps in the studio: Plan Sweep from the Training panel's settings with a list of seeds, the
// Runs dock's Sweeps tab grouping a sweep's runs under it, and the sweep's window (Run Here,
// Cancel, Merge, the table over the seeds, the curves with their bands). Real tiny runs on the
// 40-node hotspot grid of TestLearnFixtures.h (N = 3, L = 1, random start; 1,600 env steps per
// iteration). What the widgets show is checked against the core's own readers and the run
// folders' files, read here.

#include "TestLearnFixtures.h"
#include "TestStudioFixtures.h"
#include "studio/QCustomPlotSupport.h"
#include "StudioProject.h"
#include "learn/RunFolder.h"
#include "learn/RunSummary.h"
#include "learn/TrainerArguments.h"
#include "studio/RunController.h"
#include "studio/RunsDock.h"
#include "studio/SweepListModel.h"
#include "studio/SweepPlanDialog.h"
#include "studio/SweepWindow.h"
#include "studio/TrainingDock.h"
#include "sweep/SweepCurves.h"
#include "sweep/SweepFolder.h"
#include "sweep/SweepMerge.h"

#include <QAbstractItemModelTester>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTreeView>

using namespace patrol;
using namespace patrol::studio;

namespace {

QVariant value(const SweepListModel &model, const QModelIndex &index, int column)
{
    return model.data(index.siblingAtColumn(column), SweepListModel::ValueRole);
}

} // namespace

class TestStudioSweep : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void seedsParse_data();
    void seedsParse();
    void planFromTheTrainingPanel();
    void planRefusesAFolderOfOtherFiles();
    void runHereThenMerge();
    void cancelledRunResumes();
    void unreadableSweep();
    void projectKeepsItsSweeps();
    void screenshot();

private:
    void configure(TrainingDock &dock, int iterations);
    // Waits until Run Here has ended `count` times in all (its window reloads every 2 s meanwhile).
    static bool waitForRunEnd(QSignalSpy &ended, int count, int timeoutMs);

    QTemporaryDir m_dir;
    RunController m_controller;
    std::unique_ptr<TrainingDock> m_training;
    std::unique_ptr<RunsDock> m_runs;
    QString m_sweep; // planned by planFromTheTrainingPanel, run and merged by runHereThenMerge
};

void TestStudioSweep::configure(TrainingDock &dock, int iterations)
{
    dock.setShowDialogs(false);
    dock.runs()->setCells(std::make_shared<CellTable>(patrol::testing::hotspotGrid()), QStringLiteral("Hotspot block"));
    dock.runs()->setRunsFolder(m_dir.path());
    dock.agentsBox()->setValue(3);
    dock.losBox()->setValue(1);
    dock.startBox()->setCurrentIndex(dock.startBox()->findData(int(StartMode::Random)));
    dock.setLearnOverride([iterations](LearnConfig &c) { c = patrol::testing::tinyLearnConfig(iterations); });
}

bool TestStudioSweep::waitForRunEnd(QSignalSpy &ended, int count, int timeoutMs)
{
    while (ended.size() < count)
        if (!ended.wait(timeoutMs))
            return false;
    return true;
}

void TestStudioSweep::initTestCase()
{
    QVERIFY(m_dir.isValid());
    m_training = std::make_unique<TrainingDock>(&m_controller);
    m_runs = std::make_unique<RunsDock>(&m_controller);
    m_runs->setShowDialogs(false);
    configure(*m_training, 2);
    new QAbstractItemModelTester(m_runs->sweepModel(), QAbstractItemModelTester::FailureReportingMode::QtTest, m_runs.get());
}

void TestStudioSweep::seedsParse_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<QList<qint64>>("seeds");
    QTest::addColumn<QString>("error");
    QTest::newRow("commas") << QStringLiteral("101, 102,105") << QList<qint64>{101, 102, 105} << QString();
    QTest::newRow("spaces and a range") << QStringLiteral(" 7 9-11 ") << QList<qint64>{7, 9, 10, 11} << QString();
    QTest::newRow("zero and the largest") << QStringLiteral("0 2147483647") << QList<qint64>{0, 2147483647} << QString();
    QTest::newRow("empty") << QStringLiteral(" , ") << QList<qint64>{} << QStringLiteral("Seeds: give at least one seed");
    QTest::newRow("a word") << QStringLiteral("101, abc") << QList<qint64>{} << QStringLiteral("Seeds: \"abc\" is not a seed");
    QTest::newRow("negative") << QStringLiteral("-3") << QList<qint64>{} << QStringLiteral("Seeds: \"-3\" is not a seed");
    QTest::newRow("too large") << QStringLiteral("2147483648") << QList<qint64>{} << QStringLiteral("Seeds: 2147483648 is past the largest seed");
    QTest::newRow("backwards") << QStringLiteral("9-7") << QList<qint64>{} << QStringLiteral("Seeds: the range 9-7 runs backwards");
    QTest::newRow("twice") << QStringLiteral("5, 3-6") << QList<qint64>{} << QStringLiteral("Seeds: 5 is listed twice");
    QTest::newRow("too many") << QStringLiteral("1-1001") << QList<qint64>{} << QStringLiteral("Seeds: more than 1000 seeds");
}

void TestStudioSweep::seedsParse()
{
    QFETCH(QString, text);
    QFETCH(QList<qint64>, seeds);
    QFETCH(QString, error);
    QString why;
    const auto parsed = SweepPlanDialog::parseSeeds(text, &why);
    if (error.isEmpty()) {
        QVERIFY2(parsed.has_value(), qPrintable(why));
        QCOMPARE(*parsed, seeds);
    } else {
        QVERIFY(!parsed);
        QVERIFY2(why.startsWith(error), qPrintable(why));
    }
    // The dialog refuses the same text on Plan, with the same words.
    SweepPlanDialog dialog(QStringLiteral("tiny"), m_dir.filePath(QStringLiteral("unused")));
    dialog.seedsEdit()->setText(text);
    dialog.accept();
    QCOMPARE(dialog.result() == QDialog::Accepted, error.isEmpty());
    QCOMPARE(dialog.errorLabel()->text().startsWith(error), true);
}

void TestStudioSweep::planFromTheTrainingPanel()
{
    m_sweep = m_dir.filePath(QStringLiteral("seeds-sweep"));
    QSignalSpy planned(&m_controller, &RunController::sweepPlanned);
    QSignalSpy added(m_runs.get(), &RunsDock::sweepAdded);
    QVERIFY(m_training->planSweep({7, 8}, m_sweep, 10, 99));
    QCOMPARE(planned.size(), 1);
    QCOMPARE(added.size(), 1);
    QCOMPARE(added.at(0).at(0).toString(), QFileInfo(m_sweep).absoluteFilePath());

    // Each entry trains the panel's settings with its seed (read back by patrol train's flag reader).
    const SweepFolder sweep(m_sweep);
    QCOMPARE(sweep.entries().size(), size_t(2));
    const TrainerSettings panel = m_training->settings();
    for (const SweepEntry &e : sweep.entries()) {
        QStringList args = e.trainArguments(sweep.spec().set);
        args << QStringLiteral("--cells") << sweep.spec().cellsPath;
        const TrainerSettings s = trainerSettingsFromArguments(args, false);
        QCOMPARE(s.seed, static_cast<unsigned long long>(7 + e.index));
        QCOMPARE(s.learn.toJson(), panel.learn.toJson());
        QCOMPARE(s.scenario.agents, 3);
        QCOMPARE(s.scenario.lineOfSight, 1);
        QCOMPARE(startModeName(s.scenario.start), QStringLiteral("random"));
    }
    QCOMPARE(sweep.spec().cellsPath, QDir(m_sweep).absoluteFilePath(QStringLiteral("cells.jsonl")));
    QCOMPARE(CellTable::readJsonl(sweep.spec().cellsPath).size(), patrol::testing::hotspotGrid().size());
    QCOMPARE(sweep.spec().evaluateEpisodes, 10);
    QCOMPARE(sweep.spec().evaluateSeed, uint64_t(99));

    // The Sweeps tab: the sweep with its two runs under it, both missing; its window is open.
    const SweepListModel &m = *m_runs->sweepModel();
    QCOMPARE(m_runs->pages()->currentIndex(), 1);
    m_runs->pages()->setCurrentIndex(0);
    QCOMPARE(m.rowCount(), 1);
    const QModelIndex top = m.index(0, 0);
    QVERIFY(m.isSweep(top));
    QCOMPARE(value(m, top, SweepListModel::Name).toString(), QStringLiteral("seeds-sweep"));
    QCOMPARE(value(m, top, SweepListModel::Status).toString(), QStringLiteral("2 missing"));
    QCOMPARE(m.rowCount(top), 2);
    QVERIFY(m_runs->sweepView()->isExpanded(top));
    for (int r = 0; r < 2; ++r) {
        const QModelIndex run = m.index(r, 0, top);
        QCOMPARE(m.runDir(run), sweep.runDir(r));
        QCOMPARE(value(m, run, SweepListModel::Seed).toDouble(), 7.0 + r);
        QCOMPARE(value(m, run, SweepListModel::Status).toString(), QStringLiteral("missing"));
        QCOMPARE(m.parent(run), top);
    }
    SweepWindow *window = m_runs->sweepWindow(m_sweep);
    QVERIFY(window);
    QVERIFY(window->isVisible());
    QCOMPARE(window->statusLabel()->text(), QStringLiteral("2 run(s), 0 done, 2 missing"));
    QVERIFY(window->tableNote()->text().startsWith(QStringLiteral("No run is done yet")));
    QVERIFY(window->runButton()->isEnabled());
    QVERIFY(!window->cancelButton()->isEnabled());

    // Planning the same again changes nothing, lists it once and shows the Sweeps tab again.
    QVERIFY(m_training->planSweep({7, 8}, m_sweep, 10, 99));
    QCOMPARE(m.rowCount(), 1);
    QCOMPARE(m_runs->pages()->currentIndex(), 1);
    QCOMPARE(added.size(), 1);
}

void TestStudioSweep::planRefusesAFolderOfOtherFiles()
{
    const QString folder = m_dir.filePath(QStringLiteral("not-empty"));
    QVERIFY(QDir().mkpath(folder));
    QFile other(QDir(folder).filePath(QStringLiteral("notes.txt")));
    QVERIFY(other.open(QIODevice::WriteOnly));
    QCOMPARE(other.write("mine"), qint64(4));
    other.close();
    QSignalSpy errors(&m_controller, &RunController::errorReported);
    QVERIFY(!m_training->planSweep({1}, folder));
    QCOMPARE(errors.size(), 1);
    QVERIFY2(errors.at(0).at(0).toString().contains(QStringLiteral("holds other files and no sweep.json")), qPrintable(errors.at(0).at(0).toString()));
    QVERIFY(!QFile::exists(QDir(folder).filePath(QStringLiteral("sweep.json"))));
    QCOMPARE(QDir(folder).entryList(QDir::Files), QStringList{QStringLiteral("notes.txt")});

    // Without a grid nothing is planned.
    RunController bare;
    QSignalSpy bareErrors(&bare, &RunController::errorReported);
    QVERIFY(!bare.planSweep(m_training->settings(), {1}, m_dir.filePath(QStringLiteral("no-grid")), 10, 1));
    QCOMPARE(bareErrors.at(0).at(0).toString(), QStringLiteral("Plan Sweep: build a grid first"));
    QVERIFY(!QFileInfo::exists(m_dir.filePath(QStringLiteral("no-grid"))));
}

void TestStudioSweep::runHereThenMerge()
{
    SweepWindow *window = m_runs->sweepWindow(m_sweep);
    QVERIFY(window);
    QSignalSpy errors(window, &SweepWindow::errorReported);
    QSignalSpy ended(window, &SweepWindow::runEnded);
    window->runHere();
    QVERIFY(window->cancelButton()->isEnabled());
    QVERIFY(!window->mergeButton()->isEnabled());
    QVERIFY2(waitForRunEnd(ended, 1, 240000), qPrintable(errors.isEmpty() ? QString() : errors.last().at(0).toString()));
    QVERIFY(errors.isEmpty());
    const SweepFolder sweep(m_sweep);
    for (int r = 0; r < 2; ++r)
        QCOMPARE(toString(sweep.status(r).state), QStringLiteral("done"));
    QCOMPARE(window->statusLabel()->text(), QStringLiteral("2 run(s), 2 done"));
    QVERIFY(window->tableNote()->text().startsWith(QStringLiteral("Not merged yet")));

    // The tree: both done, each with its run's env steps and best W3.
    const SweepListModel &m = *m_runs->sweepModel();
    const QModelIndex top = m.index(0, 0);
    QCOMPARE(value(m, top, SweepListModel::Status).toString(), QStringLiteral("2 done"));
    for (int r = 0; r < 2; ++r) {
        const QModelIndex run = m.index(r, 0, top);
        const RunSummary summary = RunSummary::read(sweep.runDir(r));
        QCOMPARE(value(m, run, SweepListModel::Status).toString(), QStringLiteral("done"));
        QCOMPARE(value(m, run, SweepListModel::EnvSteps).toLongLong(), summary.envSteps);
        QCOMPARE(summary.envSteps, 2 * 1600LL);
        QVERIFY(summary.bestW3.has_value());
        QCOMPARE(value(m, run, SweepListModel::BestW3).toDouble(), *summary.bestW3);
    }

    // Curves: per configuration the max, min and mean graphs, the mean over the seeds' records.
    const std::vector<SweepCurveGroup> curves = SweepCurves::read(sweep);
    QCOMPARE(curves.size(), size_t(1));
    QCustomPlot *plot = window->plot();
    QCOMPARE(plot->graphCount(), 3);
    const SweepCurveSeries &reward = curves[0].reward;
    QCOMPARE(reward.steps, (QVector<double>{1600, 3200}));
    const auto graphValues = [](QCPGraph *g) {
        QVector<double> v;
        for (auto it = g->data()->constBegin(); it != g->data()->constEnd(); ++it)
            v << it->value;
        return v;
    };
    QCOMPARE(graphValues(plot->graph(0)), reward.max);
    QCOMPARE(graphValues(plot->graph(1)), reward.min);
    QCOMPARE(graphValues(plot->graph(2)), reward.mean);
    QCOMPARE(plot->graph(0)->channelFillGraph(), plot->graph(1));
    QCOMPARE(plot->legend->itemCount(), 1);
    // The mean at each point, from the two runs' metrics.jsonl, read here.
    QMap<double, QList<double>> byStep;
    for (int r = 0; r < 2; ++r)
        RunFolder(sweep.runDir(r)).forEachMetrics([&](const QJsonObject &o, int) {
            if (o.value(QStringLiteral("type")).toString() == QLatin1String("iteration"))
                byStep[o.value(QStringLiteral("env_steps")).toDouble()] << o.value(QStringLiteral("reward_mean")).toDouble();
        });
    for (qsizetype k = 0; k < reward.steps.size(); ++k) {
        const QList<double> v = byStep.value(reward.steps[k]);
        QCOMPARE(v.size(), 2);
        QVERIFY(qFuzzyCompare(reward.mean[k], (v[0] + v[1]) / 2));
        QCOMPARE(reward.max[k], std::max(v[0], v[1]));
    }
    window->metricBox()->setCurrentIndex(window->metricBox()->findData(int(SweepWindow::CoverageW3)));
    QCOMPARE(plot->graphCount(), 4); // band, mean and the greedy's dashed line
    QCOMPARE(graphValues(plot->graph(2)), curves[0].w3.mean);
    QCOMPARE(plot->graph(3)->pen().style(), Qt::DashLine);
    QCOMPARE(graphValues(plot->graph(3)), (QVector<double>{curves[0].greedyW3, curves[0].greedyW3}));

    // Merge: the table is the core's merge of the same folder, cell for cell.
    QSignalSpy merged(window, &SweepWindow::merged);
    window->merge();
    QVERIFY(merged.wait(120000));
    QVERIFY(errors.isEmpty());
    const SweepMerge expected = SweepMerge::evaluate(SweepFolder(m_sweep));
    QTableWidget *table = window->table();
    QCOMPARE(table->rowCount(), 1);
    const QStringList header = expected.tableHeader();
    QCOMPARE(table->columnCount(), header.size());
    const QStringList cells = expected.tableCells(expected.rows()[0]);
    for (int c = 0; c < table->columnCount(); ++c) {
        QCOMPARE(table->horizontalHeaderItem(c)->text(), header[c]);
        QCOMPARE(table->item(0, c)->text(), cells[c]);
    }
    QCOMPARE(header.mid(0, 4), (QStringList{QStringLiteral("LoS"), QStringLiteral("Init"), QStringLiteral("N"), QStringLiteral("Seeds")}));
    QCOMPARE(table->item(0, 3)->text(), QStringLiteral("2"));
    QCOMPARE(window->tableNote()->text(),
             QStringLiteral("Mean ± sd [min, max] over the seeds; each seed's best checkpoint on 10 fresh episode(s) of seed 99."));
    for (const char *file : {"merged.csv", "merged.md", "merged.tex", "merged.json"})
        QVERIFY2(QFile::exists(QDir(m_sweep).filePath(QLatin1String(file))), file);
    QCOMPARE(QDir(m_sweep).entryList({QStringLiteral("*.part"), QStringLiteral("*.tmp")}, QDir::Files | QDir::Hidden), QStringList());
}

void TestStudioSweep::cancelledRunResumes()
{
    // Long enough (about 10 s here) that the cancel lands mid-run.
    constexpr int kIterationsLong = 200;
    TrainingDock longer(&m_controller);
    configure(longer, kIterationsLong);
    const QString dir = m_dir.filePath(QStringLiteral("cancel-sweep"));
    QVERIFY(longer.planSweep({11}, dir, 5, 3));
    SweepWindow *window = m_runs->sweepWindow(dir);
    QVERIFY(window);
    QSignalSpy ended(window, &SweepWindow::runEnded);
    QSignalSpy reloads(window, &SweepWindow::reloaded);
    window->runHere();
    // Cancel once the run has written its first checkpoint (the window reloads every 2 s).
    const RunFolder run(SweepFolder(dir).runDir(0));
    while (!QFile::exists(run.checkpointPath())) {
        QVERIFY(reloads.wait(60000));
        QVERIFY2(ended.isEmpty(), "the run ended before it could be canceled");
    }
    window->cancelRun();
    QVERIFY(waitForRunEnd(ended, 1, 120000));
    QCOMPARE(toString(SweepFolder(dir).status(0).state), QStringLiteral("partial"));
    QVERIFY(window->statusLabel()->text().contains(QStringLiteral("1 partial")));
    const long long stopped = RunSummary::read(run.path()).envSteps;
    QVERIFY(stopped > 0 && stopped < kIterationsLong * 1600LL);
    // Run Here again goes on from the checkpoint to the whole budget.
    window->runHere();
    QVERIFY(waitForRunEnd(ended, 2, 600000));
    QCOMPARE(toString(SweepFolder(dir).status(0).state), QStringLiteral("done"));
    const std::optional<RunStatusMarker> status = run.readStatus();
    QVERIFY(status.has_value());
    QCOMPARE(status->segments.size(), 2); // two sessions: the second resumed
    QCOMPARE(RunSummary::read(run.path()).envSteps, kIterationsLong * 1600LL);
}

void TestStudioSweep::unreadableSweep()
{
    QSignalSpy errors(m_runs.get(), &RunsDock::errorReported);
    const QString plain = m_dir.filePath(QStringLiteral("plain-folder"));
    QVERIFY(QDir().mkpath(plain));
    const int before = m_runs->sweepModel()->rowCount();
    QVERIFY(!m_runs->openSweep(plain));
    QCOMPARE(errors.size(), 1);
    QCOMPARE(errors.at(0).at(0).toString(), QStringLiteral("Open Sweep: %1: not a sweep folder (no sweep.json; create one with patrol sweep plan)").arg(plain));
    QCOMPARE(m_runs->sweepModel()->rowCount(), before);

    // A listed sweep whose cells file changed since the plan: a row that says why.
    const QString dir = m_dir.filePath(QStringLiteral("changed-sweep"));
    QVERIFY(m_training->planSweep({1}, dir, 5, 3));
    const int row = m_runs->sweepModel()->rowOf(dir);
    QVERIFY(row >= 0);
    QFile cells(QDir(dir).filePath(QStringLiteral("cells.jsonl")));
    QVERIFY(cells.open(QIODevice::Append));
    QCOMPARE(cells.write("\n"), qint64(1));
    cells.close();
    m_runs->refreshSweeps();
    const QModelIndex top = m_runs->sweepModel()->index(row, 0);
    QCOMPARE(value(*m_runs->sweepModel(), top, SweepListModel::Status).toString(), QStringLiteral("unreadable"));
    QCOMPARE(m_runs->sweepModel()->rowCount(top), 0);
    QVERIFY(m_runs->sweepModel()->data(top, Qt::ToolTipRole).toString().contains(QStringLiteral("changed since the plan; plan again")));
    m_runs->sweepView()->setCurrentIndex(top);
    QVERIFY(!m_runs->showSweepButton()->isEnabled());
    QVERIFY(m_runs->removeSweepButton()->isEnabled());
    QSignalSpy removed(m_runs.get(), &RunsDock::sweepRemoved);
    QVERIFY(m_runs->removeSweep(dir));
    QCOMPARE(removed.size(), 1);
    QCOMPARE(m_runs->sweepModel()->rowOf(dir), -1);
    QVERIFY(QFileInfo::exists(QDir(dir).filePath(QStringLiteral("sweep.json")))); // the folder stays
}

void TestStudioSweep::projectKeepsItsSweeps()
{
    QTemporaryDir dir;
    const QString path = patrol::studio::testing::writeProject(dir);
    {
        StudioProject project = StudioProject::load(path);
        project.sweeps = {m_sweep};
        project.save(path);
    }
    patrol::studio::testing::BuildLog log;
    for (int round = 0; round < 2; ++round) {
        std::unique_ptr<MainWindow> window(patrol::studio::testing::newTestWindow(patrol::studio::testing::fakeBuilder(&log, QThread::currentThread())));
        QVERIFY(QTest::qWaitForWindowExposed(window.get()));
        QVERIFY(window->session()->openProject(path));
        RunsDock *runs = window->runsDock();
        QCOMPARE(runs->sweeps(), QStringList{QFileInfo(m_sweep).absoluteFilePath()});
        const QModelIndex top = runs->sweepModel()->index(0, 0);
        QCOMPARE(value(*runs->sweepModel(), top, SweepListModel::Status).toString(), QStringLiteral("2 done"));
        QVERIFY(!window->session()->isModified());
        if (round == 0) {
            // Opening another sweep adds it to the project, which then has changes to save.
            const QString other = m_dir.filePath(QStringLiteral("cancel-sweep"));
            QVERIFY(runs->openSweep(other));
            QVERIFY(window->session()->isModified());
            QCOMPARE(window->session()->project().sweeps.size(), 2);
            QVERIFY(runs->removeSweep(other));
            QCOMPARE(window->session()->project().sweeps, QStringList{QFileInfo(m_sweep).absoluteFilePath()});
        }
        QVERIFY(window->session()->saveProject(path));
        window->close();
    }
}

void TestStudioSweep::screenshot()
{
    // docs/screenshot-sweep.png: PATROL_SCREENSHOTS=<folder> to write it.
    if (!qEnvironmentVariableIsSet("PATROL_SCREENSHOTS"))
        QSKIP("PATROL_SCREENSHOTS not set");
    const QString shots = qEnvironmentVariable("PATROL_SCREENSHOTS");
    const QString sweepDir = qEnvironmentVariable("PATROL_SCREENSHOT_SWEEP", m_sweep);
    SweepWindow *window = m_runs->showSweep(sweepDir);
    QVERIFY(window);
    window->resize(1100, 700);
    QVERIFY(QTest::qWaitForWindowExposed(window));
    window->tabs()->setCurrentIndex(1);
    window->metricBox()->setCurrentIndex(window->metricBox()->findData(int(SweepWindow::CoverageW3)));
    QTest::qWait(300);
    QVERIFY(window->grab().save(shots + QStringLiteral("/screenshot-sweep-curves.png")));
    window->tabs()->setCurrentIndex(0);
    QTest::qWait(300);
    QVERIFY(window->grab().save(shots + QStringLiteral("/screenshot-sweep-table.png")));
    RunsDock dock(&m_controller); // the one sweep, without this test's own
    dock.setShowDialogs(false);
    QVERIFY(dock.openSweep(sweepDir));
    dock.resize(620, 420);
    dock.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dock));
    QTest::qWait(300);
    QVERIFY(dock.grab().save(shots + QStringLiteral("/screenshot-sweep-runs.png")));
}

QTEST_MAIN(TestStudioSweep)
#include "TestStudioSweep.moc"
