// Teaching mode: the guided walkthrough driven through its dock, on the Mesa sample and
// on the classroom synthetic city: data, zone, grid, greedy (stepped by hand), a short training,
// the trained replay and the comparison. Every step is checked against what the core computes on
// its own for the same input. With PATROL_SCREENSHOT_DIR set it saves docs/teaching-*.png there.

#include "MapView.h"
#include "env/EvaluationRunner.h"
#include "env/GreedyPolicy.h"
#include "env/PatrolGraph.h"
#include "eval/EpisodeReplay.h"
#include "learn/TrainedPolicy.h"
#include "grid/GridBuilder.h"
#include "studio/BoundTableModel.h"
#include "studio/ComparisonTableModel.h"
#include "studio/EvaluationDock.h"
#include "studio/MainWindow.h"
#include "studio/StudioSession.h"
#include "studio/ZoneEditor.h"
#include "studio/ZoneListModel.h"
#include "studio/ReplayDock.h"
#include "StudioProject.h"
#include "studio/TeachingDock.h"
#include "studio/TeachingLesson.h"
#include "studio/TrainingDock.h"
#include "studio/TrainingTask.h"
#include "studio/ZoneListModel.h"
#include "synth/SyntheticCity.h"

#include "studio/QCustomPlotSupport.h"

#include <QComboBox>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBrowser>

using namespace patrol;
using namespace patrol::studio;

class TestStudioTeaching : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void wholeLesson_data();
    void wholeLesson();
    void stepsNeedTheirPredecessors();

private:
    static void shoot(QWidget *window, const QString &name)
    {
        const QString dir = qEnvironmentVariable("PATROL_SCREENSHOT_DIR");
        if (!dir.isEmpty())
            QVERIFY(window->grab().save(dir + QLatin1Char('/') + name));
    }
    static StudioOptions options()
    {
        StudioOptions o;
        o.showDialogs = false;
        o.restoreWindowState = false;
        o.teaching = true;
        return o;
    }
};

void TestStudioTeaching::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
}

void TestStudioTeaching::wholeLesson_data()
{
    QTest::addColumn<int>("source");
    QTest::addColumn<QString>("tag");
    QTest::newRow("mesa") << int(TeachingLesson::Source::MesaSample) << QStringLiteral("mesa");
    QTest::newRow("synthetic") << int(TeachingLesson::Source::SyntheticCity) << QStringLiteral("synthetic");
}

void TestStudioTeaching::wholeLesson()
{
    QFETCH(int, source);
    QFETCH(QString, tag);
    if (source == int(TeachingLesson::Source::MesaSample))
        QVERIFY2(TeachingLesson::mesaAvailable(), "the Mesa sample data (scripts/setup.sh fetches it)");
    QTemporaryDir dir;
    MainWindow window(options());
    window.resize(1500, 900);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    TeachingDock *dock = window.teachingDock();
    QVERIFY(dock->isVisible());
    TeachingLesson *lesson = dock->lesson();
    lesson->setWorkFolder(dir.path());
    dock->sourceBox()->setCurrentIndex(dock->sourceBox()->findData(source));
    QCOMPARE(int(lesson->source()), source);
    QCOMPARE(dock->stepList()->count(), 8);
    QSignalSpy shown(&window, &MainWindow::gridShown);
    QSignalSpy done(lesson, &TeachingLesson::stepDone);
    QSignalSpy failures(lesson, &TeachingLesson::failed);
    auto waitDone = [&](int step, int ms) {
        for (int i = 0; i < 100 && !lesson->steps()[step].done; ++i)
            if (!done.wait(ms))
                break;
        return lesson->steps()[step].done;
    };

    // 1. Data: streets and crimes without a zone.
    QCOMPARE(lesson->current(), 0);
    QVERIFY(dock->explanation()->toPlainText().contains(QStringLiteral("streets")));
    QVERIFY(!dock->stepButton()->isVisible());
    QTest::mouseClick(dock->performButton(), Qt::LeftButton);
    QVERIFY2(waitDone(0, 20000), qPrintable(lesson->lastError()));
    QVERIFY(window.session()->project().zones.empty());
    QVERIFY(window.session()->projectPath().isEmpty()); // the sample itself is never overwritten
    QVERIFY(window.session()->result()->crimes.size() > 0);
    QCOMPARE(window.session()->result()->cells.size(), 0);

    // 2. Zone, 3. grid: the cells equal a GridBuilder run on the same request.
    QTest::mouseClick(dock->nextButton(), Qt::LeftButton);
    QCOMPARE(lesson->current(), 1);
    QTest::mouseClick(dock->performButton(), Qt::LeftButton);
    QVERIFY(lesson->steps()[1].done);
    QCOMPARE(window.session()->zoneModel()->rowCount(), 1);
    QTest::mouseClick(dock->nextButton(), Qt::LeftButton);
    QTest::mouseClick(dock->performButton(), Qt::LeftButton);
    QVERIFY2(waitDone(2, 30000), qPrintable(lesson->lastError()));
    while (window.session()->buildTask()->isRunning())
        QVERIFY(shown.wait(30000));
    const GridBuildResult direct = GridBuilder::build(window.session()->project().gridRequest());
    QCOMPARE(window.session()->result()->cells.size(), direct.cells.size());
    QCOMPARE(window.session()->result()->statistics.zoneNodes, direct.statistics.zoneNodes);
    QCOMPARE(window.session()->result()->statistics.crimesKept, direct.statistics.crimesKept);
    shoot(&window, QStringLiteral("teaching-%1-grid.png").arg(tag));

    // 4. Greedy: the shown episode is the greedy's best-start run (EvaluationRunner, L = 6), and
    // the Step buttons move it one step (10 minutes) at a time, the reward terms following.
    QTest::mouseClick(dock->nextButton(), Qt::LeftButton);
    QCOMPARE(lesson->current(), 3);
    QVERIFY(dock->stepButton()->isVisible());
    QTest::mouseClick(dock->performButton(), Qt::LeftButton);
    QVERIFY2(waitDone(3, 30000), qPrintable(lesson->lastError()));
    ReplayDock *replayDock = window.replayDock();
    QVERIFY(replayDock->isVisible());
    const auto greedyReplay = replayDock->replay();
    QVERIFY(greedyReplay);
    const PatrolGraph graph(window.session()->result()->cells);
    {
        EvaluationRequest request;
        request.scenario.agents = 5;
        request.scenario.lineOfSight = GreedyPolicy::kGreedyLineOfSight;
        request.scenario.start = StartMode::Best;
        request.episodes = 1;
        request.routes = RouteKind::StartAndPostStep;
        GreedyPolicy greedy;
        const EvaluationResult direct = EvaluationRunner::run(graph, request, greedy);
        for (int i = 0; i < 5; ++i)
            QCOMPARE(greedyReplay->route(i), direct.runs[0].routes[size_t(i)]);
    }
    QCOMPARE(replayDock->selectedPatrol(), 0);
    QCOMPARE(replayDock->step(), 0);
    for (int k = 0; k < 3; ++k)
        QTest::mouseClick(dock->stepButton(), Qt::LeftButton);
    QCOMPARE(replayDock->step(), 3);
    QCOMPARE(replayDock->rewardLabel(5)->text(), ReplayDock::formatReward(greedyReplay->frame(3).patrols[0].reward.total));
    QTest::mouseClick(dock->stepBackButton(), Qt::LeftButton);
    QCOMPARE(replayDock->step(), 2);
    QCOMPARE(replayDock->rewardLabel(0)->text(), ReplayDock::formatReward(greedyReplay->frame(2).patrols[0].reward.ratio));
    shoot(&window, QStringLiteral("teaching-%1-greedy.png").arg(tag));

    // 5. A short training: 8 iterations of 40 episodes here; for the README's screenshots the
    // lesson's own (300,000 env steps of the lean preset), so that they show what a class sees.
    const bool screenshots = !qEnvironmentVariableIsEmpty("PATROL_SCREENSHOT_DIR");
    if (!screenshots) {
        window.trainingDock()->setLearnOverride([](LearnConfig &c) {
            c.episodesPerIteration = 40;
            c.evaluationEvery = 4;
            c.evaluationEpisodes = 20;
        });
        lesson->setTrainingBudget(8 * 40 * 50);
    }
    const long long budget = lesson->trainingBudget();
    QTest::mouseClick(dock->nextButton(), Qt::LeftButton);
    QSignalSpy trained(window.trainingDock()->task(), &TrainingTask::finished);
    QSignalSpy records(window.trainingDock()->task(), &TrainingTask::recordReceived);
    QTest::mouseClick(dock->performButton(), Qt::LeftButton);
    if (screenshots) {
        while (records.size() < 15 && trained.isEmpty())
            QVERIFY(records.wait(60000));
        QTest::qWait(1200); // two redraws of the curves
        shoot(&window, QStringLiteral("teaching-%1-training.png").arg(tag));
    }
    QVERIFY2(!trained.isEmpty() || trained.wait(180000), qPrintable(lesson->lastError()));
    QVERIFY(waitDone(4, 5000));
    QVERIFY(!lesson->runDir().isEmpty());
    QCOMPARE(trained.last().at(0).value<TrainResult>().envSteps, budget);
    {
        // The lesson's run is the lean preset without its long-run exploration; the panel keeps
        // the preset as it is for the next run.
        QFile config(lesson->runDir() + QStringLiteral("/config.json"));
        QVERIFY(config.open(QIODevice::ReadOnly));
        const QJsonObject learn = QJsonDocument::fromJson(config.readAll()).object().value(QStringLiteral("learn")).toObject();
        QCOMPARE(learn.value(QStringLiteral("preset")).toString(), QStringLiteral("lean"));
        QCOMPARE(learn.value(QStringLiteral("first_step_entropy_coeff")).toDouble(), -1.0);
        QCOMPARE(learn.value(QStringLiteral("exploring_starts")).toDouble(), 0.0);
        QCOMPARE(window.trainingDock()->settings().learn.firstStepEntropyCoeff, LearnConfig::lean().firstStepEntropyCoeff);
        QCOMPARE(window.trainingDock()->settings().learn.exploringStarts, LearnConfig::lean().exploringStarts);
    }

    // 6. The trained replay: the policy's episode as TrainedPolicy + EvaluationRunner give it.
    QTest::mouseClick(dock->nextButton(), Qt::LeftButton);
    QTest::mouseClick(dock->performButton(), Qt::LeftButton);
    QVERIFY2(waitDone(5, 30000), qPrintable(lesson->lastError()));
    const auto trainedReplay = replayDock->replay();
    QVERIFY(trainedReplay && trainedReplay != greedyReplay);
    {
        EvaluationRequest request;
        request.scenario = trainedReplay->scenario();
        request.episodes = 1;
        request.batch = 1;
        request.routes = RouteKind::PostStep;
        auto policy = TrainedPolicy::load(lesson->runDir(), QString(), request.scenario, graph.observationSize(request.scenario), false);
        const EvaluationResult direct = EvaluationRunner::run(graph, request, *policy);
        QCOMPARE(trainedReplay->run().routes, direct.runs[0].routes);
        QCOMPARE(trainedReplay->run().starts, direct.runs[0].starts);
    }
    QTest::mouseClick(dock->stepButton(), Qt::LeftButton);
    QCOMPARE(replayDock->step(), 1);
    shoot(&window, QStringLiteral("teaching-%1-replay.png").arg(tag));

    // 7. Comparison: the trained policy and the greedy side by side in the paper's table.
    QTest::mouseClick(dock->nextButton(), Qt::LeftButton);
    QTest::mouseClick(dock->performButton(), Qt::LeftButton);
    QVERIFY2(waitDone(6, 120000), qPrintable(lesson->lastError()));
    QStringList methods;
    for (const ComparisonRow &row : window.evaluationDock()->model()->table().rows())
        methods << row.method;
    QVERIFY2(methods.contains(QStringLiteral("Greedy")) && methods.contains(QStringLiteral("VDPPO")), qPrintable(methods.join(u',')));
    window.evaluationDock()->plot()->replot(); // the dock queues its replot; the grab would miss it
    shoot(&window, QStringLiteral("teaching-%1-comparison.png").arg(tag));

    // 8. The best possible: the plan and its upper bound from the same best start, each policy as a
    // share of it (the greedy's with its starts, the trained one's post-step).
    QTest::mouseClick(dock->nextButton(), Qt::LeftButton);
    QVERIFY(!dock->nextButton()->isEnabled()); // the last step
    QTest::mouseClick(dock->performButton(), Qt::LeftButton);
    QVERIFY2(waitDone(7, 300000), qPrintable(lesson->lastError()));
    {
        // The last step is done: nothing to press Next for (Next is disabled).
        const QString message = window.findChild<QLabel *>(QStringLiteral("teachingMessage"))->text();
        QVERIFY2(!message.contains(QStringLiteral("Next")), qPrintable(message));
        QVERIFY2(message.contains(QStringLiteral("last step")), qPrintable(message));
    }
    {
        // Per convention: Planner, Upper bound, then the share of the policy counted so.
        const auto &bounds = window.evaluationDock()->boundModel()->rows();
        QCOMPARE(bounds.size(), size_t{6});
        QCOMPARE(bounds[2].method, QStringLiteral("Greedy"));
        QCOMPARE(bounds[2].convention, QStringLiteral("with-starts"));
        QCOMPARE(bounds[5].method, QStringLiteral("VDPPO"));
        QCOMPARE(bounds[5].convention, QStringLiteral("post-step"));
        for (const BoundRow &row : bounds)
            for (size_t k = 0; k < row.w.size(); ++k)
                if (row.w[k]) // no policy beats the bound; the plan reaches at most the bound
                    QVERIFY2(*row.w[k] <= 1.0 + 1e-12, qPrintable(row.method));
    }
    for (const TeachingStep &s : lesson->steps())
        QVERIFY2(s.done, qPrintable(s.title));
    QVERIFY2(failures.isEmpty(), qPrintable(failures.isEmpty() ? QString() : failures.last().at(0).toString()));
}

void TestStudioTeaching::stepsNeedTheirPredecessors()
{
    QTemporaryDir dir;
    MainWindow window(options());
    TeachingLesson *lesson = window.teachingDock()->lesson();
    lesson->setWorkFolder(dir.path());
    QSignalSpy failures(lesson, &TeachingLesson::failed);
    // Each step done out of order says which step comes first, and changes nothing.
    const QStringList expected{QString(), QStringLiteral("step 1"), QStringLiteral("step 2"), QStringLiteral("step 3"),
                               QStringLiteral("step 3"), QStringLiteral("step 5"), QStringLiteral("step 5"), QStringLiteral("step 3")};
    for (int step = 1; step < 8; ++step) {
        lesson->setCurrent(step);
        QVERIFY(!lesson->performCurrent());
        QVERIFY2(lesson->lastError().contains(expected[step]), qPrintable(lesson->lastError()));
    }
    QCOMPARE(failures.size(), 7);
    QVERIFY(window.session()->project() == StudioProject());
    QCOMPARE(window.trainingDock()->task()->isRunning(), false);
}

QTEST_MAIN(TestStudioTeaching)
#include "TestStudioTeaching.moc"
