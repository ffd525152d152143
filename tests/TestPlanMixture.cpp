#include "plan/PlanMixture.h"

#include <QTest>

#include <cmath>

using namespace patrol;

Q_DECLARE_METATYPE(std::vector<double>)

// The distribution over a pool of plans on pools small enough to solve by hand.
class TestPlanMixture : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void predictabilityOptimum_data();
    void predictabilityOptimum();
    void entropyRateOptimum();
    void infeasibleTargetIsReported();
};

using Pool = std::vector<std::vector<std::vector<int>>>;
Q_DECLARE_METATYPE(Pool)

void TestPlanMixture::predictabilityOptimum_data()
{
    QTest::addColumn<Pool>("walks");
    QTest::addColumn<std::vector<double>>("coverage"); // one ψ: W of each plan
    QTest::addColumn<double>("required");
    QTest::addColumn<std::vector<double>>("weights");
    QTest::addColumn<double>("predictability");

    // Two plans that never share a node: any w gives max(w, 1 − w) per step, least at ½.
    QTest::newRow("two disjoint") << Pool{{{1, 2}}, {{3, 4}}} << std::vector<double>{1.0, 1.0} << 0.95 << std::vector<double>{0.5, 0.5} << 0.5;
    // Coverage binds: w_A + ½ (1 − w_A) ≥ 0.8 gives w_A ≥ 0.6, and max(w_A, 1 − w_A) is least there.
    QTest::newRow("coverage binds") << Pool{{{1, 2}}, {{3, 4}}} << std::vector<double>{1.0, 0.5} << 0.8 << std::vector<double>{0.6, 0.4} << 0.6;
    // A and B share step 1. With s = w_A + w_B the two terms are max(s, 1 − s) and at least
    // max(s / 2, 1 − s): their sum is 1 exactly for s in [½, ⅔] with w_A = w_B, more elsewhere, so
    // the least mean is ½, reached along a segment (-1: the weights are not unique, not checked).
    QTest::newRow("shared first step") << Pool{{{1, 2}}, {{1, 3}}, {{4, 5}}} << std::vector<double>{1.0, 1.0, 1.0} << 1.0
                                       << std::vector<double>{-1.0, -1.0, -1.0} << 0.5;
    // Two patrols; plan C repeats A's patrol 0 and B's patrol 1, so it can only add to a maximum:
    // with A and B at ½ every term is ½ (patrol 0: {A, C} vs {B}; weight on C raises it).
    QTest::newRow("two patrols") << Pool{{{1}, {7}}, {{2}, {8}}, {{1}, {8}}} << std::vector<double>{1.0, 1.0, 1.0} << 0.0
                                 << std::vector<double>{0.5, 0.5, 0.0} << 0.5;
}

void TestPlanMixture::predictabilityOptimum()
{
    QFETCH(Pool, walks);
    QFETCH(std::vector<double>, coverage);
    QFETCH(double, required);
    QFETCH(std::vector<double>, weights);
    QFETCH(double, predictability);
    std::vector<std::vector<double>> rows;
    for (double c : coverage)
        rows.push_back({c});
    const MixtureResult r = PlanMixture::solve(walks, rows, {required}, MixtureObjective::Predictability, std::vector<int>(walks.front().size(), 0));
    QVERIFY(r.constraintMet);
    QCOMPARE(r.weights.size(), weights.size());
    for (size_t p = 0; p < weights.size(); ++p)
        if (weights[p] >= 0)
            QVERIFY2(std::abs(r.weights[p] - weights[p]) < 0.01, qPrintable(QStringLiteral("w[%1] = %2, expected %3").arg(p).arg(r.weights[p]).arg(weights[p])));
    QVERIFY2(std::abs(r.predictability - predictability) < 0.005, qPrintable(QString::number(r.predictability)));
    double expected = 0.0;
    for (size_t p = 0; p < coverage.size(); ++p)
        expected += r.weights[p] * coverage[p];
    QVERIFY(expected >= required - 1e-9);
    QCOMPARE(r.coverage.front(), expected);
}

void TestPlanMixture::entropyRateOptimum()
{
    // From start 0: plan A moves 0 → 1 → 1, plan B 0 → 2 → 2. The moves leaving 0 have entropy
    // H(w, 1 − w), those leaving 1 or 2 none, each half of the moves: the rate is H(w)/2, at most
    // ln 2 / 2 at w = ½.
    const Pool walks{{{1, 1}}, {{2, 2}}};
    const MixtureResult r = PlanMixture::solve(walks, {{1.0}, {1.0}}, {1.0}, MixtureObjective::EntropyRate, {0});
    QVERIFY(r.constraintMet);
    QVERIFY2(std::abs(r.weights[0] - 0.5) < 0.01, qPrintable(QString::number(r.weights[0])));
    QVERIFY(std::abs(r.entropyRate - std::log(2.0) / 2.0) < 1e-3);
    QVERIFY(std::abs(PlanMixture::entropyRate(walks, {0}, {0.25, 0.75}) - (-(0.25 * std::log(0.25) + 0.75 * std::log(0.75)) / 2.0)) < 1e-12);
}

void TestPlanMixture::infeasibleTargetIsReported()
{
    const Pool walks{{{1}}, {{2}}};
    const MixtureResult r = PlanMixture::solve(walks, {{0.5}, {0.4}}, {0.9}, MixtureObjective::Predictability, {0});
    QVERIFY(!r.constraintMet);
    // The least violating point: all weight on the plan covering most.
    QVERIFY(r.weights[0] > 0.99);
}

QTEST_GUILESS_MAIN(TestPlanMixture)
#include "TestPlanMixture.moc"
