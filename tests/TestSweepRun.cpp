// Runs of a sweep in process (core/sweep/SweepRunner, SweepMerge) on Mesa with tiny budgets: a done
// run is skipped, a canceled one resumes from its checkpoint to the metrics of an uninterrupted
// run, a re-planned configuration starts afresh, and the merge's mean, sd, min and max over seeds
// are those computed here by hand; merged.json reads back to the same table, and the sweep's curves
// are the seeds' own metrics averaged here.

#include "Feedback.h"
#include "PatrolError.h"
#include "TestPaths.h"
#include "learn/RunFolder.h"
#include "sweep/SweepCurves.h"
#include "sweep/SweepFolder.h"
#include "sweep/SweepMerge.h"
#include "sweep/SweepRunner.h"

#include <QCryptographicHash>
#include <QJsonArray>
#include <QMap>
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <tuple>

using namespace patrol;

class TestSweepRun : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void finishedRunIsSkipped();
    void canceledRunResumesToTheUninterruptedMetrics();
    void replannedConfigurationStartsAfresh();
    void mergeAggregatesOverSeeds();
    void mergeEvaluatesDoneRunsOnly();
    void mergedJsonReadsBack_data();
    void mergedJsonReadsBack();
    void curveSeriesAggregate();
    void curvesAverageTheSeedsMetrics();

private:
    SweepFolder plan(const QString &name, const QByteArray &fixedExtra = {});
    static QByteArray fileBytes(const QString &path);
    QTemporaryDir m_dir;
    QString m_spec;
};

void TestSweepRun::initTestCase()
{
    QVERIFY(m_dir.isValid());
    QVERIFY(QFile::copy(TestPaths::testData(u"/mesa-reference/cells.jsonl"), m_dir.filePath(QStringLiteral("mesa-cells.jsonl"))));
}

SweepFolder TestSweepRun::plan(const QString &name, const QByteArray &fixedExtra)
{
    // 2,500 env steps an iteration, four iterations.
    const QByteArray text = R"({"cells": "mesa-cells.jsonl", "cross": {"seed": [3, 4]},
        "fixed": {"algo": "ippo", "preset": "lean", "agents": 3, "los": 3, "init": "random", "env_steps": 10000, "episodes": 50,
                  "eval_every": 2)" + fixedExtra + R"(}, "evaluate": {"episodes": 10, "seed": 77}})";
    const QString spec = m_dir.filePath(name + QStringLiteral(".json"));
    QFile f(spec);
    if (!f.open(QIODevice::WriteOnly) || f.write(text) != text.size())
        throw PatrolError(QStringLiteral("cannot write ") + spec);
    f.close();
    return SweepFolder::plan(SweepSpec::read(spec), m_dir.filePath(name));
}

QByteArray TestSweepRun::fileBytes(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

void TestSweepRun::finishedRunIsSkipped()
{
    const SweepFolder sweep = plan(QStringLiteral("skip"));
    const SweepRunReport first = SweepRunner::runOne(sweep, 0, {});
    QCOMPARE(toString(first.outcome), toString(SweepRunOutcome::Finished));
    QCOMPARE(first.result.iterations, 4);
    const QJsonObject done = QJsonDocument::fromJson(fileBytes(sweep.doneMarkerPath(0))).object();
    QCOMPARE(done.value(QStringLiteral("config_hash")).toString(), sweep.entry(0).configHash);
    QCOMPARE(toString(sweep.status(0).state), toString(SweepRunState::Done));
    QCOMPARE(toString(sweep.status(1).state), toString(SweepRunState::Missing));
    const QByteArray metrics = fileBytes(RunFolder(sweep.runDir(0)).metricsPath());
    QVERIFY(!metrics.isEmpty());
    const SweepRunReport second = SweepRunner::runOne(sweep, 0, {});
    QCOMPARE(toString(second.outcome), toString(SweepRunOutcome::Skipped));
    QCOMPARE(fileBytes(RunFolder(sweep.runDir(0)).metricsPath()), metrics);
}

void TestSweepRun::canceledRunResumesToTheUninterruptedMetrics()
{
    const SweepFolder interrupted = plan(QStringLiteral("interrupted"));
    Feedback feedback;
    SweepRunner::Options options;
    options.feedback = &feedback;
    options.recordCallback = [&](const QJsonObject &r) {
        if (r.value(QStringLiteral("type")).toString() == QLatin1String("iteration") && r.value(QStringLiteral("iteration")).toInt() >= 1)
            feedback.cancel();
    };
    const SweepRunReport stopped = SweepRunner::runOne(interrupted, 1, options);
    QCOMPARE(toString(stopped.outcome), toString(SweepRunOutcome::Interrupted));
    QVERIFY(stopped.result.iterations >= 1 && stopped.result.iterations < 4);
    QVERIFY(!QFile::exists(interrupted.doneMarkerPath(1)));
    QCOMPARE(toString(interrupted.status(1).state), toString(SweepRunState::Partial));

    const SweepRunReport resumed = SweepRunner::runOne(interrupted, 1, {});
    QCOMPARE(toString(resumed.outcome), toString(SweepRunOutcome::Finished));
    QVERIFY(resumed.resumed);
    QCOMPARE(resumed.startIteration, stopped.result.iterations);
    QCOMPARE(toString(interrupted.status(1).state), toString(SweepRunState::Done));

    const SweepFolder straight = plan(QStringLiteral("straight"));
    QCOMPARE(toString(SweepRunner::runOne(straight, 1, {}).outcome), toString(SweepRunOutcome::Finished));
    const QByteArray expected = fileBytes(RunFolder(straight.runDir(1)).metricsPath());
    QVERIFY(expected.count('\n') >= 5); // baseline, four iterations, evaluations
    QCOMPARE(fileBytes(RunFolder(interrupted.runDir(1)).metricsPath()), expected);
}

void TestSweepRun::replannedConfigurationStartsAfresh()
{
    const QString name = QStringLiteral("replanned");
    const SweepFolder before = plan(name);
    QCOMPARE(toString(SweepRunner::runOne(before, 0, {}).outcome), toString(SweepRunOutcome::Finished));
    const SweepFolder after = plan(name, R"(, "nu": -30)");
    QCOMPARE(toString(after.status(0).state), toString(SweepRunState::Missing));
    const SweepRunReport again = SweepRunner::runOne(after, 0, {});
    QCOMPARE(toString(again.outcome), toString(SweepRunOutcome::Finished));
    QVERIFY(!again.resumed);
    const QJsonObject config = RunFolder(after.runDir(0)).readConfig();
    QCOMPARE(config.value(QStringLiteral("scenario")).toObject().value(QStringLiteral("nu")).toDouble(), -30.0);
    QVERIFY(after.isDone(0));
}

void TestSweepRun::mergeAggregatesOverSeeds()
{
    const auto run = [](int index, const char *algo, int seed, double w3, double w5, double entropy) {
        SweepRunRow r;
        r.index = index;
        r.parameters = QJsonObject{{QStringLiteral("algo"), QLatin1String(algo)}, {QStringLiteral("seed"), seed}, {QStringLiteral("nu"), -25}};
        r.row.method = QString::fromLatin1(algo).toUpper();
        r.row.losLabel = QStringLiteral("3");
        r.row.init = QStringLiteral("best");
        r.row.agents = 5;
        r.row.w = {w3, w5, std::nullopt, 0.25};
        r.row.entropy = entropy;
        return r;
    };
    // VDPPO seeds: W3 0.5 and 0.7 (mean 0.6, population sd 0.1), W5 0.4 and 0.4, entropy 1.2 and 1.5.
    const SweepMerge merge = SweepMerge::fromRuns({run(0, "vdppo", 1, 0.5, 0.4, 1.2), run(1, "vdppo", 2, 0.7, 0.4, 1.5),
                                                  run(2, "ippo", 1, 0.9, 0.8, 2.0)},
                                                 {});
    QCOMPARE(merge.rows().size(), size_t(2));
    const SweepAggregateRow &v = merge.rows()[0];
    QCOMPARE(v.runs, (QList<int>{0, 1}));
    QCOMPARE(v.seeds, (QList<double>{1, 2}));
    QVERIFY(qFuzzyCompare(v.columns[0]->mean, 0.6));
    QVERIFY(qFuzzyCompare(v.columns[0]->sd, 0.1));
    QCOMPARE(v.columns[0]->min, 0.5);
    QCOMPARE(v.columns[0]->max, 0.7);
    QCOMPARE(v.columns[1]->sd, 0.0);
    QVERIFY(!v.columns[2]); // n/a in every seed
    QVERIFY(qFuzzyCompare(v.columns[4]->mean, 1.35));
    QVERIFY(qFuzzyCompare(v.columns[4]->sd, 0.15));
    const QString md = merge.toMarkdown();
    QVERIFY2(md.contains(QStringLiteral("| VDPPO | 3 | best | 5 | 2 | 0.600 ± 0.100 [0.500, 0.700] | 0.400 ± 0.000 [0.400, 0.400] | n/a | "
                                        "0.250 ± 0.000 [0.250, 0.250] | 1.35 ± 0.15 [1.20, 1.50] |")),
             qPrintable(md));
    const QStringList csv = merge.toCsv().split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    QCOMPARE(csv.size(), 3);
    QVERIFY2(csv[1].startsWith(QStringLiteral("VDPPO,3,best,5,2,0.6000,0.1000,0.500,0.700,0.4000,0.0000,0.400,0.400,,,,,")), qPrintable(csv[1]));
    QVERIFY2(csv[2].startsWith(QStringLiteral("IPPO,3,best,5,1,0.9000,0.0000,0.900,0.900")), qPrintable(csv[2]));
    QVERIFY(merge.toLatex().contains(QStringLiteral("0.600 $\\pm$ 0.100 [0.500, 0.700]")));
}

void TestSweepRun::mergeEvaluatesDoneRunsOnly()
{
    const SweepFolder sweep = plan(QStringLiteral("skip")); // run 0 done by finishedRunIsSkipped
    const SweepMerge merge = SweepMerge::evaluate(sweep);
    QCOMPARE(merge.missing(), QList<int>{1});
    QCOMPARE(merge.runs().size(), size_t(1));
    QCOMPARE(merge.runs()[0].checkpoint, QStringLiteral("best.pt"));
    QCOMPARE(merge.runs()[0].row.episodes, 10);
    QCOMPARE(merge.rows()[0].runs, QList<int>{0});
    merge.write(sweep.path());
    for (const char *file : {"merged.csv", "merged.md", "merged.tex", "merged.json"})
        QVERIFY2(QFile::exists(QDir(sweep.path()).filePath(QLatin1String(file))), file);
    const QJsonObject json = QJsonDocument::fromJson(fileBytes(QDir(sweep.path()).filePath(QStringLiteral("merged.json")))).object();
    QCOMPARE(json.value(QStringLiteral("rows")).toArray().size(), 1);
    // One seed: the mean is that seed's printed W3 and the spread is zero.
    const double w3 = *merge.runs()[0].row.w[0];
    QCOMPARE(json.value(QStringLiteral("rows")).toArray()[0].toObject().value(QStringLiteral("W3")).toObject().value(QStringLiteral("mean")).toDouble(),
             std::round(w3 * 1000) / 1000);
}

void TestSweepRun::mergedJsonReadsBack_data()
{
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<QString>("error");
    QTest::newRow("merge's own") << QByteArray() << QString();
    QTest::newRow("not JSON") << QByteArray("{rows") << QStringLiteral("not a JSON object");
    QTest::newRow("no runs") << QByteArray(R"({"rows": [], "missing": [], "extra_keys": []})") << QStringLiteral("\"runs\": expected a list");
    QTest::newRow("run without parameters")
        << QByteArray(R"({"runs": [{"index": 0}], "missing": [], "extra_keys": []})") << QStringLiteral("\"runs\"[0]: expected an \"index\" and the run's \"parameters\"");
    QTest::newRow("row without method") << QByteArray(R"({"runs": [{"index": 0, "parameters": {"seed": 3}}], "missing": [], "extra_keys": []})")
                                        << QStringLiteral("\"runs\"[0]: comparison table: row key \"method\"");
}

void TestSweepRun::mergedJsonReadsBack()
{
    QFETCH(QByteArray, text);
    QFETCH(QString, error);
    const SweepFolder sweep = plan(QStringLiteral("skip"));
    const QString merged = QDir(sweep.path()).filePath(QStringLiteral("merged.json"));
    if (error.isEmpty()) {
        const SweepMerge written = SweepMerge::evaluate(sweep);
        written.write(sweep.path());
        const SweepMerge back = SweepMerge::read(merged);
        QCOMPARE(back.toMarkdown(), written.toMarkdown());
        QCOMPARE(back.toCsv(), written.toCsv());
        QCOMPARE(back.missing(), written.missing());
        QCOMPARE(back.tableCells(back.rows()[0]), written.tableCells(written.rows()[0]));
        return;
    }
    const QString path = m_dir.filePath(QStringLiteral("bad-merged.json"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    QCOMPARE(f.write(text), text.size());
    f.close();
    try {
        SweepMerge::read(path);
        QFAIL("a malformed merged.json was read");
    } catch (const PatrolError &e) {
        QVERIFY2(e.message().startsWith(path + QStringLiteral(": ")) && e.message().contains(error), qPrintable(e.message()));
    }
}

void TestSweepRun::curveSeriesAggregate()
{
    // Seed A: 1 at 0, 2 then 3 at 10 (the later record counts); seed B: 5 at 10, 7 at 20.
    const SweepCurveSeries s = SweepCurveSeries::aggregate({{{0, 1}, {10, 2}, {10, 3}}, {{20, 7}, {10, 5}}});
    QCOMPARE(s.steps, (QVector<double>{0, 10, 20}));
    QCOMPARE(s.mean, (QVector<double>{1, 4, 7}));
    QCOMPARE(s.sd, (QVector<double>{0, 1, 0}));
    QCOMPARE(s.min, (QVector<double>{1, 3, 7}));
    QCOMPARE(s.max, (QVector<double>{1, 5, 7}));
    QCOMPARE(s.seeds, (QVector<int>{1, 2, 1}));
    QVERIFY(SweepCurveSeries::aggregate({}).isEmpty());
}

void TestSweepRun::curvesAverageTheSeedsMetrics()
{
    const SweepFolder sweep = plan(QStringLiteral("curves"));
    // Each run's points, read here from its metrics.jsonl without the code under test.
    const auto points = [&](int index, const char *type, const char *key) {
        QMap<double, double> out;
        for (const QByteArray &line : fileBytes(RunFolder(sweep.runDir(index)).metricsPath()).split('\n')) {
            const QJsonObject r = QJsonDocument::fromJson(line).object();
            if (r.value(QStringLiteral("type")).toString() == QLatin1String(type))
                out.insert(r.value(QStringLiteral("env_steps")).toDouble(), r.value(QLatin1String(key)).toDouble());
        }
        return out;
    };
    QCOMPARE(SweepCurves::read(sweep)[0].reward.steps.size(), 0);
    QCOMPARE(toString(SweepRunner::runOne(sweep, 0, {}).outcome), toString(SweepRunOutcome::Finished));
    std::vector<SweepCurveGroup> one = SweepCurves::read(sweep);
    QCOMPARE(one.size(), size_t(1));
    QCOMPARE(one[0].label, QString());
    QCOMPARE(one[0].runs, (QList<int>{0, 1}));
    QCOMPARE(one[0].seeds, (QList<double>{3, 4}));
    const QMap<double, double> reward0 = points(0, "iteration", "reward_mean");
    QCOMPARE(one[0].reward.steps, QVector<double>(reward0.keys()));
    QCOMPARE(one[0].reward.steps, (QVector<double>{2500, 5000, 7500, 10000}));
    QCOMPARE(one[0].reward.mean, QVector<double>(reward0.values()));
    QCOMPARE(one[0].reward.seeds, (QVector<int>{1, 1, 1, 1}));
    QCOMPARE(one[0].greedyW3, points(0, "baseline", "w3").first());

    QCOMPARE(toString(SweepRunner::runOne(sweep, 1, {}).outcome), toString(SweepRunOutcome::Finished));
    const SweepCurveGroup both = SweepCurves::read(sweep)[0];
    for (const auto &[type, key, series] : {std::tuple{"iteration", "reward_mean", &both.reward}, std::tuple{"evaluation", "w3", &both.w3}}) {
        const QMap<double, double> a = points(0, type, key), b = points(1, type, key);
        QVERIFY(!a.isEmpty());
        QCOMPARE(series->steps, QVector<double>(a.keys()));
        for (qsizetype k = 0; k < series->steps.size(); ++k) {
            const double x = series->steps[k], va = a.value(x), vb = b.value(x);
            QVERIFY(b.contains(x));
            QCOMPARE(series->seeds[k], 2);
            QVERIFY(qFuzzyCompare(series->mean[k], (va + vb) / 2));
            QVERIFY(qFuzzyCompare(1.0 + series->sd[k], 1.0 + std::abs(va - vb) / 2));
            QCOMPARE(series->min[k], std::min(va, vb));
            QCOMPARE(series->max[k], std::max(va, vb));
        }
    }
    QVERIFY(both.w3.steps.contains(10000));
}

QTEST_GUILESS_MAIN(TestSweepRun)
#include "TestSweepRun.moc"
