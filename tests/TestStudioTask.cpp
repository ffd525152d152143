// StudioTask<T>: work on a worker thread, the result on the GUI thread, errors as failed(), a
// cancel as canceled(), a superseded job's result dropped, and cancel-and-wait on destruction;
// Feedback::child for staged progress.
#include "Feedback.h"
#include "PatrolError.h"
#include "studio/StudioTask.h"

#include <QCoreApplication>
#include <QSignalSpy>
#include <QTest>
#include <QThread>

#include <atomic>
#include <chrono>
#include <memory>
#include <stdexcept>
#include <thread>

using patrol::Feedback;
using patrol::PatrolError;
using patrol::studio::StudioTask;
using patrol::studio::StudioTaskBase;

class TestStudioTask : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void resultOnTheGuiThread();
    void errorsBecomeFailed_data();
    void errorsBecomeFailed();
    void cancelReportsCanceled();
    void cancelYieldsResult();
    void supersededResultIsDropped();
    void destructorCancelsAndWaits();
    void childFeedback_data();
    void childFeedback();
    void childFollowsItsParent();
};

namespace {

// Blocks a job until the test lets it go or the job is canceled; returns whether it was let go.
bool holdUntil(const std::atomic<bool> &release, const Feedback *feedback)
{
    while (!release.load() && !feedback->isCanceled())
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    return release.load();
}

} // namespace

void TestStudioTask::resultOnTheGuiThread()
{
    StudioTask<int> task;
    QSignalSpy started(&task, &StudioTaskBase::started);
    QSignalSpy progress(&task, &StudioTaskBase::progressChanged);
    std::atomic<QThread *> worker{nullptr};
    QThread *doneThread = nullptr;
    int result = 0;
    bool done = false;
    task.startJob([&worker](Feedback *feedback) {
        worker = QThread::currentThread();
        feedback->setProgress(100.0);
        return 6 * 7;
    }, [&](int value) {
        doneThread = QThread::currentThread();
        result = value;
        done = true;
    });
    QCOMPARE(started.count(), 1);
    QVERIFY(task.isRunning());
    QTRY_VERIFY(done);
    QCOMPARE(result, 42);
    QVERIFY(!task.isRunning());
    QCOMPARE(doneThread, QCoreApplication::instance()->thread());
    QVERIFY(worker.load() != QCoreApplication::instance()->thread());
    QCOMPARE(progress.count(), 1);
    QCOMPARE(progress.first().first().toDouble(), 100.0);
}

void TestStudioTask::errorsBecomeFailed_data()
{
    QTest::addColumn<int>("kind");
    QTest::addColumn<QString>("message");
    QTest::newRow("PatrolError") << 0 << "cells.jsonl line 3: field \"est\": expected a number";
    QTest::newRow("std::exception") << 1 << "std::bad_alloc";
    QTest::newRow("anything else") << 2 << "unknown error";
}

void TestStudioTask::errorsBecomeFailed()
{
    QFETCH(int, kind);
    QFETCH(QString, message);
    StudioTask<int> task;
    QSignalSpy failed(&task, &StudioTaskBase::failed);
    bool done = false;
    task.startJob([kind, message](Feedback *) -> int {
        if (kind == 0)
            throw PatrolError(message);
        if (kind == 1)
            throw std::runtime_error(message.toStdString());
        throw 17;
    }, [&done](int) { done = true; });
    QVERIFY(failed.wait(5000));
    QCOMPARE(failed.first().first().toString(), message);
    QVERIFY(!done);
    QVERIFY(!task.isRunning());
}

void TestStudioTask::cancelReportsCanceled()
{
    StudioTask<int> task;
    QSignalSpy canceled(&task, &StudioTaskBase::canceled);
    std::atomic<bool> release{false};
    bool done = false;
    task.startJob([&release](Feedback *feedback) { return holdUntil(release, feedback) ? 1 : 0; }, [&done](int) { done = true; });
    QVERIFY(task.feedback());
    task.cancel();
    QVERIFY(canceled.wait(5000));
    QVERIFY(!done);
    QVERIFY(!task.isRunning());
    QVERIFY(!task.feedback());
}

void TestStudioTask::cancelYieldsResult()
{
    // A trainer stops at an iteration boundary and says so in its result: that result arrives.
    StudioTask<int> task;
    task.setCancelYieldsResult(true);
    QSignalSpy canceled(&task, &StudioTaskBase::canceled);
    std::atomic<bool> release{false};
    int result = -1;
    task.startJob([&release](Feedback *feedback) { return holdUntil(release, feedback) ? 1 : 2; }, [&result](int value) { result = value; });
    task.cancel();
    QTRY_COMPARE(result, 2);
    QCOMPARE(canceled.count(), 0);
}

void TestStudioTask::supersededResultIsDropped()
{
    StudioTask<int> task;
    QSignalSpy canceled(&task, &StudioTaskBase::canceled);
    std::atomic<bool> release{false};
    std::atomic<bool> firstSawCancel{false};
    QList<int> results;
    task.startJob([&](Feedback *feedback) {
        const bool released = holdUntil(release, feedback);
        firstSawCancel = !released;
        return 1;
    }, [&results](int value) { results << value; });
    task.startJob([](Feedback *) { return 2; }, [&results](int value) { results << value; });
    QTRY_COMPARE(results, QList<int>{2});
    QTRY_VERIFY(firstSawCancel.load()); // the first job was canceled when the second started
    QTest::qWait(50);                   // its late finish is dropped, not reported
    QCOMPARE(results, QList<int>{2});
    QCOMPARE(canceled.count(), 0);
}

void TestStudioTask::destructorCancelsAndWaits()
{
    auto task = std::make_unique<StudioTask<int>>();
    std::atomic<bool> release{false};
    std::atomic<bool> finished{false};
    bool done = false;
    task->startJob([&](Feedback *feedback) {
        holdUntil(release, feedback);
        std::this_thread::sleep_for(std::chrono::milliseconds(50)); // still working after the cancel
        finished = true;
        return 1;
    }, [&done](int) { done = true; });
    task.reset();
    QVERIFY(finished.load()); // the destructor waited for the job
    QCoreApplication::processEvents();
    QVERIFY(!done);
}

void TestStudioTask::childFeedback_data()
{
    QTest::addColumn<double>("from");
    QTest::addColumn<double>("to");
    QTest::addColumn<double>("childProgress");
    QTest::addColumn<double>("parentProgress");
    QTest::newRow("first of four stages, start") << 0.0 << 25.0 << 0.0 << 0.0;
    QTest::newRow("first of four stages, half") << 0.0 << 25.0 << 50.0 << 12.5;
    QTest::newRow("third of four stages, end") << 50.0 << 75.0 << 100.0 << 75.0;
    QTest::newRow("last third, a tenth") << 200.0 / 3.0 << 100.0 << 10.0 << 70.0;
}

void TestStudioTask::childFeedback()
{
    QFETCH(double, from);
    QFETCH(double, to);
    QFETCH(double, childProgress);
    QFETCH(double, parentProgress);
    Feedback parent;
    const auto child = parent.child(from, to);
    child->setProgress(childProgress);
    QCOMPARE(child->progress(), childProgress);
    QVERIFY(qAbs(parent.progress() - parentProgress) < 1e-9);
}

void TestStudioTask::childFollowsItsParent()
{
    Feedback parent;
    const auto child = parent.child(0.0, 50.0);
    QVERIFY(!child->isCanceled() && !child->isPaused());
    parent.pause();
    QVERIFY(child->isPaused());
    parent.resume();
    QVERIFY(!child->isPaused());
    // The child's own cancel stays with the child.
    const auto sibling = parent.child(50.0, 100.0);
    sibling->cancel();
    QVERIFY(sibling->isCanceled());
    QVERIFY(!parent.isCanceled() && !child->isCanceled());
    parent.cancel();
    QVERIFY(child->isCanceled());
    QVERIFY(!child->waitWhilePaused());
}

QTEST_GUILESS_MAIN(TestStudioTask)
#include "TestStudioTask.moc"
