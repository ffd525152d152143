#include "studio/MainWindow.h"
#include "studio/StudioSession.h"
#include "studio/ZoneEditor.h"
#include "studio/ZoneListModel.h"
#include "studio/StudioMain.h"
#include "StudioProject.h"
#include "TrainingCurves.h"
#include "studio/RunController.h"
#include "studio/TrainingDock.h"
#include "studio/TrainingTask.h"
#include "synth/SyntheticCity.h"
#include "TestPaths.h"
#include "TestTiming.h"

#include <QElapsedTimer>
#include <QFileInfo>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <QApplication>
#include <QThread>

#include <algorithm>
#include <atomic>
#include <ctime>

namespace {

double threadCpuMs()
{
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

// Measures, on the GUI thread, the CPU time spent delivering each top-level event: a handler that
// blocks the GUI shows up here whatever the machine's load (wall-clock gaps of the probe timer also
// count the time the thread waited for a core).
class ProbeApplication : public QApplication
{
public:
    using QApplication::QApplication;
    bool measuring = false;
    double longestMs = 0.0;
    bool notify(QObject *receiver, QEvent *event) override
    {
        if (!measuring || QThread::currentThread() != thread() || m_depth > 0)
            return QApplication::notify(receiver, event);
        ++m_depth;
        const double start = threadCpuMs();
        const bool result = QApplication::notify(receiver, event);
        longestMs = std::max(longestMs, threadCpuMs() - start);
        --m_depth;
        return result;
    }

private:
    int m_depth = 0;
};

} // namespace

using namespace patrol;
using namespace patrol::studio;

// The GUI-latency probe: while the real GridBuilder builds a grid on its worker thread (several
// times in a row), no event handled on the GUI thread (progress, results, repaints of the map and
// the docks) may take more than 50 ms of the thread's CPU time. Two cities: the Mesa sample
// (311 nodes) and the large synthetic city of the benchmarks (SyntheticCityConfig::large(): a
// 59,049-cell box, M = 30,219), whose map layers are rendered in the background. A 5 ms timer also
// reports the longest wall-clock wait it saw (informative: on a loaded 2-core machine it includes
// waiting for a core). Every build must finish and show the grid.
class TestStudioLatency : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void guiStaysResponsiveDuringGridBuilds_data();
    void guiStaysResponsiveDuringGridBuilds();
    void guiStaysResponsiveDuringTraining();

private:
    QTemporaryDir m_dir;
};

void TestStudioLatency::guiStaysResponsiveDuringGridBuilds_data()
{
    QTest::addColumn<QString>("city");
    QTest::addColumn<int>("builds");
    QTest::addColumn<int>("nodes");
    QTest::newRow("Mesa sample") << "mesa" << 5 << 311;                       // expected.md
    QTest::newRow("large synthetic city") << "large" << 3 << 30219;           // SyntheticCityConfig.h
}

void TestStudioLatency::guiStaysResponsiveDuringGridBuilds()
{
    // The GUI thread's response times are a property of the release build: a sanitiser slows
    // every event several times over.
    if (patrol::testing::timeScale() > 1)
        QSKIP("GUI latency is measured in the release build, not under a sanitiser");
    QFETCH(QString, city);
    QFETCH(int, builds);
    QFETCH(int, nodes);
    QStandardPaths::setTestModeEnabled(true);
    QString projectPath = defaultProjectPath();
    if (city == QLatin1String("mesa")) {
        if (!QFileInfo::exists(TestPaths::sampleData(u"/mesa/streets.shp")))
            QSKIP("Mesa sample data not fetched (scripts/setup.sh)");
    } else {
        QVERIFY(m_dir.isValid());
        const SyntheticCityResult generated = SyntheticCity::generate(SyntheticCityConfig::large(), m_dir.filePath(QStringLiteral("large.gpkg")));
        const GridRequest request = generated.gridRequest();
        StudioProject project;
        project.name = QStringLiteral("Large synthetic city");
        project.streets = request.streets;
        project.crimes = request.crimes;
        project.zones = {ProjectZone{QStringLiteral("City"), request.zone}};
        projectPath = m_dir.filePath(QStringLiteral("large.patrolproj"));
        project.save(projectPath);
    }
    StudioOptions options;
    options.showDialogs = false;
    options.restoreWindowState = false;
    MainWindow window(options);
    window.resize(1200, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));

    QElapsedTimer clock;
    qint64 last = -1, worst = 0;
    int ticks = 0;
    QTimer probe;
    probe.setTimerType(Qt::PreciseTimer);
    probe.setInterval(5);
    connect(&probe, &QTimer::timeout, this, [&] {
        const qint64 now = clock.elapsed();
        if (last >= 0)
            worst = std::max(worst, now - last);
        last = now;
        ++ticks;
    });
    QSignalSpy shown(&window, &MainWindow::gridShown);
    QSignalSpy errors(&window, &MainWindow::errorReported);
    auto *app = static_cast<ProbeApplication *>(QCoreApplication::instance());
    app->longestMs = 0.0;
    app->measuring = true;
    clock.start();
    probe.start();
    QVERIFY(window.session()->openProject(projectPath));
    for (int build = 1; build <= builds; ++build) {
        if (build > 1)
            window.buildGrid();
        QVERIFY2(shown.wait(60000), qPrintable(errors.isEmpty() ? QString() : errors.last().at(0).toString()));
        QCOMPARE(shown.count(), build);
    }
    probe.stop();
    app->measuring = false;
    QCOMPARE(window.session()->result()->statistics.keptNodes, nodes);
    qInfo("%s probe: %d timer ticks, longest wall-clock wait %lld ms; longest event on the GUI thread %.1f ms CPU", qPrintable(city), ticks,
          worst, app->longestMs);
    QVERIFY(ticks > 0);
    QVERIFY2(app->longestMs < 50.0, qPrintable(QStringLiteral("an event blocked the GUI thread for %1 ms").arg(app->longestMs)));
}

// The same probe while the training panel trains VDPPO (lean networks, 40 episodes per iteration,
// 6 iterations) on the Mesa grid on its worker thread, with the curves redrawn on their timer.
void TestStudioLatency::guiStaysResponsiveDuringTraining()
{
    // The GUI thread's response times are a property of the release build: a sanitiser slows
    // every event several times over.
    if (patrol::testing::timeScale() > 1)
        QSKIP("GUI latency is measured in the release build, not under a sanitiser");
    QStandardPaths::setTestModeEnabled(true);
    if (!QFileInfo::exists(TestPaths::sampleData(u"/mesa/streets.shp")))
        QSKIP("Mesa sample data not fetched (scripts/setup.sh)");
    StudioOptions options;
    options.showDialogs = false;
    options.restoreWindowState = false;
    MainWindow window(options);
    window.resize(1200, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QSignalSpy shown(&window, &MainWindow::gridShown);
    QVERIFY(window.session()->openProject(defaultProjectPath()));
    QVERIFY(shown.wait(60000));
    TrainingDock *dock = window.trainingDock();
    dock->runs()->setRunsFolder(m_dir.filePath(QStringLiteral("runs")));
    dock->setLearnOverride([](LearnConfig &c) {
        c.episodesPerIteration = 40;
        c.totalEnvSteps = 6 * 40 * 50;
        c.evaluationEvery = 2;
        c.evaluationEpisodes = 20;
    });
    dock->show();
    dock->raise();
    QSignalSpy finished(dock->task(), &TrainingTask::finished);
    QSignalSpy errors(dock->runs(), &RunController::errorReported);
    auto *app = static_cast<ProbeApplication *>(QCoreApplication::instance());
    app->longestMs = 0.0;
    app->measuring = true;
    QVERIFY(dock->startTraining());
    QVERIFY2(finished.wait(120000), qPrintable(errors.isEmpty() ? QString() : errors.last().at(0).toString()));
    app->measuring = false;
    QCOMPARE(dock->curves()->steps.size(), 6);
    QVERIFY(dock->redraws() > 0);
    qInfo("training probe: longest event on the GUI thread %.1f ms CPU, %d redraws", app->longestMs, dock->redraws());
    QVERIFY2(app->longestMs < 50.0, qPrintable(QStringLiteral("an event blocked the GUI thread for %1 ms").arg(app->longestMs)));
}

int main(int argc, char **argv)
{
    ProbeApplication app(argc, argv);
    TestStudioLatency test;
    QTEST_SET_MAIN_SOURCE_PATH
    return QTest::qExec(&test, argc, argv);
}
#include "TestStudioLatency.moc"
