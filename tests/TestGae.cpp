// GAE and value targets of model-spec §7.4 against hand-computed 4-step trajectories, and the
// batch standardisation of advantages (RLlib PPO).

#include "learn/Gae.h"

#include <QTest>

#include <torch/torch.h>

#include <vector>

using Values = std::vector<double>;
Q_DECLARE_METATYPE(Values)

class TestGae : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void gae_data();
    void gae();
    void batchOfTrajectoriesIsIndependentPerRow();
    void standardisation();
};

void TestGae::gae_data()
{
    QTest::addColumn<double>("gamma");
    QTest::addColumn<double>("lambda");
    QTest::addColumn<Values>("rewards");
    QTest::addColumn<Values>("values");
    QTest::addColumn<Values>("advantages");
    QTest::addColumn<Values>("returns");

    // γ = λ = 1, V = 0: A_t = reward-to-go = 10, 9, 7, 4; G = A.
    QTest::newRow("monte-carlo") << 1.0 << 1.0 << Values{1, 2, 3, 4} << Values{0, 0, 0, 0}
                                 << Values{10, 9, 7, 4} << Values{10, 9, 7, 4};
    // γ 0.99, λ 0.95 (γλ = 0.9405), V_4 = 0 (terminal):
    // δ3 = 4 − 2 = 2                      A3 = 2
    // δ2 = 3 + 0.99·2 − 1.5 = 3.48        A2 = 3.48 + 0.9405·2 = 5.361
    // δ1 = 2 + 0.99·1.5 − 1 = 2.485       A1 = 2.485 + 0.9405·5.361 = 7.5270205
    // δ0 = 1 + 0.99·1 − 0.5 = 1.49        A0 = 1.49 + 0.9405·7.5270205 = 8.56916278025
    // G = A + V.
    QTest::newRow("paper gamma lambda") << 0.99 << 0.95 << Values{1, 2, 3, 4} << Values{0.5, 1, 1.5, 2}
                                        << Values{8.56916278025, 7.5270205, 5.361, 2.0}
                                        << Values{9.06916278025, 8.5270205, 6.861, 4.0};
    // λ = 0: A_t = δ_t = r_t + 0.9·V_{t+1} − V_t: 1 + 0.9 − 2 = −0.1, −2 + 0 − 1 = −3, 3 − 0.9 − 0 = 2.1, −4 + 1 = −3.
    QTest::newRow("one-step td") << 0.9 << 0.0 << Values{1, -2, 3, -4} << Values{2, 1, 0, -1}
                                 << Values{-0.1, -3.0, 2.1, -3.0} << Values{1.9, -2.0, 2.1, -4.0};
    // A negative terminal reward: δ3 = −5 − 4 = −9; δ2 = 0 + 0.99·4 − 3 = 0.96, A2 = 0.96 − 0.9405·9 = −7.5045;
    // δ1 = 0.99·3 − 2 = 0.97, A1 = 0.97 + 0.9405·(−7.5045) = −6.08798225;
    // δ0 = 10 + 0.99·2 − 1 = 10.98, A0 = 10.98 + 0.9405·(−6.08798225) = 5.254252693875.
    QTest::newRow("negative terminal") << 0.99 << 0.95 << Values{10, 0, 0, -5} << Values{1, 2, 3, 4}
                                       << Values{5.254252693875, -6.08798225, -7.5045, -9.0}
                                       << Values{6.254252693875, -4.08798225, -4.5045, -5.0};
}

void TestGae::gae()
{
    QFETCH(double, gamma);
    QFETCH(double, lambda);
    QFETCH(Values, rewards);
    QFETCH(Values, values);
    QFETCH(Values, advantages);
    QFETCH(Values, returns);
    auto r = torch::tensor(rewards, torch::kFloat64).view({1, 4});
    auto v = torch::tensor(values, torch::kFloat32).view({1, 4}); // values come from float networks
    const auto result = patrol::computeGae(r, v, gamma, lambda);
    QCOMPARE(result.advantages.sizes(), (std::vector<int64_t>{1, 4}));
    for (int t = 0; t < 4; ++t) {
        QVERIFY2(std::abs(result.advantages[0][t].item<double>() - advantages[t]) < 1e-9, qPrintable(QString::number(t)));
        QVERIFY2(std::abs(result.returns[0][t].item<double>() - returns[t]) < 1e-9, qPrintable(QString::number(t)));
    }
}

void TestGae::batchOfTrajectoriesIsIndependentPerRow()
{
    // Row 0 = the "monte-carlo" trajectory, row 1 = zeros: the rows must not leak into each other.
    auto r = torch::tensor(Values{1, 2, 3, 4, 0, 0, 0, 0}, torch::kFloat64).view({2, 4});
    auto v = torch::zeros({2, 4});
    const auto result = patrol::computeGae(r, v, 1.0, 1.0);
    QCOMPARE(result.advantages[0][0].item<double>(), 10.0);
    QCOMPARE(result.advantages[1][0].item<double>(), 0.0);
    QCOMPARE(result.advantages[1][3].item<double>(), 0.0);
}

void TestGae::standardisation()
{
    // [1, 2, 3, 4]: mean 2.5, population std sqrt(1.25) = 1.118034 → (−1.341641, −0.447214, 0.447214, 1.341641).
    auto a = torch::tensor(Values{1, 2, 3, 4}, torch::kFloat64).view({2, 2});
    auto s = patrol::standardiseAdvantages(a).reshape({-1});
    const Values expected{-1.3416407864998738, -0.4472135954999579, 0.4472135954999579, 1.3416407864998738};
    for (int k = 0; k < 4; ++k)
        QVERIFY(std::abs(s[k].item<double>() - expected[k]) < 1e-12);
    // A constant batch: std 0 → divided by 1e-4, all zero.
    auto c = patrol::standardiseAdvantages(torch::full({3}, 5.0, torch::kFloat64));
    QCOMPARE(c.abs().max().item<double>(), 0.0);
    // std below 1e−4 is floored: values ±1e−6 around 0 → ±0.01.
    auto tiny = patrol::standardiseAdvantages(torch::tensor(Values{-1e-6, 1e-6}, torch::kFloat64));
    QVERIFY(std::abs(tiny[1].item<double>() - 0.01) < 1e-12);
}

QTEST_GUILESS_MAIN(TestGae)
#include "TestGae.moc"
