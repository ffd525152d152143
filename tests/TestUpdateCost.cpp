// UpdateCost: the multiply-adds of the update counted by hand from the layer shapes.

#include "learn/LearnConfig.h"
#include "learn/UpdateCost.h"

#include <QTest>

#include <cmath>

class TestUpdateCost : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void handCounted_data();
    void handCounted();
};

void TestUpdateCost::handCounted_data()
{
    QTest::addColumn<QString>("kind");
    QTest::addColumn<double>("actorForward");
    QTest::addColumn<double>("criticForward");
    QTest::addColumn<double>("mixerForward");
    QTest::addColumn<double>("rollout");
    QTest::addColumn<double>("prepare");
    QTest::addColumn<double>("update");
    // N = 2, D = 5, encoder {4}, no GRU, critic {3}, VDN, 1 epoch.
    // actor 5·4 + 4·9 = 56 forward; backward 20 (first layer: weight gradient only) + 72 = 92.
    // critic 5·3 + 3·1 = 18; backward 15 + 6 = 21. FLOPs per env step: 2 · N = 4 per multiply-add.
    // update 4 · 1 · (56 + 92 + 18 + 21) = 748.
    QTest::newRow("mlp vdn") << "mlp vdn" << 56.0 << 18.0 << 0.0 << 224.0 << 72.0 << 748.0;
    // The same with MAPPO: central critic 10·3 + 3 = 33, backward 30 + 6 = 36;
    // update 4 · (56 + 92 + 33 + 36) = 868.
    QTest::newRow("mappo") << "mappo" << 56.0 << 33.0 << 0.0 << 224.0 << 132.0 << 868.0;
    // GRU 3 after the encoder, critic time input, QMIX E = 2, 2 epochs.
    // actor 20 + GRU (3·3·4 + 3·3·3 = 63) + 3·9 = 110; backward 20 + 126 + 54 = 200.
    // critic (5 + 1)·3 + 3 = 21; backward 18 + 6 = 24.
    // mixer: hypernetworks 10·2·(2 + 3) = 100, v2 2, values·w1 2·2 = 4, hidden·wf 2 → 108;
    // backward 100 + 2·8 = 116. prepare 4 · (21 + 108) = 516; update 4 · 2 · 579 = 4,632.
    QTest::newRow("gru qmix") << "gru qmix" << 110.0 << 21.0 << 108.0 << 440.0 << 516.0 << 4632.0;
    // The paper preset on Mesa (N = 5, L = 3: D = 103, state 515): actor 26,368 + 65,536 +
    // 393,216 + 2,304 = 487,424 (backward 948,480); critic 92,160 (157,952). Mixer: its minibatches
    // are 500 sequences = 100 whole episodes, so it runs blockwise: 13 block products of
    // 103 · 2,048 per env step = 548,454.4 per agent-step, + 1,792 = 550,246.4 (backward
    // 548,454.4 + 3,584 = 552,038.4); prepare 10 · (92,160 + 550,246.4) = 6,424,064; update
    // 10 · 15 · 2,788,300.8 = 418,245,120; 429.5 MFLOP per env step in all (586.5 before).
    QTest::newRow("paper mesa") << "paper mesa" << 487424.0 << 92160.0 << 550246.4 << 4874240.0 << 6424064.0 << 418245120.0;
    // Shuffled sequences: the update's minibatches mix agents of many episodes and the mixer runs
    // on the 515-wide states, 515·256·8 + 1,792 = 1,056,512 (backward 1,058,304), update
    // 10 · 15 · 3,800,832; prepare (whole episodes) stays blockwise.
    QTest::newRow("paper mesa shuffled") << "paper mesa shuffled" << 487424.0 << 92160.0 << 1056512.0 << 4874240.0 << 6424064.0 << 570124800.0;
}

void TestUpdateCost::handCounted()
{
    QFETCH(QString, kind);
    QFETCH(double, actorForward);
    QFETCH(double, criticForward);
    QFETCH(double, mixerForward);
    QFETCH(double, rollout);
    QFETCH(double, prepare);
    QFETCH(double, update);
    patrol::LearnConfig c;
    int agents = 2, d = 5;
    c.encoderLayers = {4};
    c.gruSize = 0;
    c.criticLayers = {3};
    c.mixer = patrol::ValueMixer::Vdn;
    c.epochs = 1;
    if (kind == QLatin1String("mappo")) {
        c.algorithm = patrol::LearnAlgorithm::Mappo;
    } else if (kind == QLatin1String("gru qmix")) {
        c.gruSize = 3;
        c.criticTimeInput = true;
        c.mixer = patrol::ValueMixer::Qmix;
        c.mixerEmbedding = 2;
        c.epochs = 2;
    } else if (kind.startsWith(QLatin1String("paper mesa"))) {
        c = patrol::LearnConfig::paper();
        c.shuffleSequences = kind.endsWith(QLatin1String("shuffled"));
        agents = 5;
        d = 103;
    }
    const auto cost = patrol::UpdateCost::count(c, agents, d);
    QCOMPARE(cost.actorForward, actorForward);
    QCOMPARE(cost.criticForward, criticForward);
    QVERIFY(std::abs(cost.mixerForward - mixerForward) < 1e-6);
    QCOMPARE(cost.rolloutFlopsPerEnvStep, rollout);
    QVERIFY(std::abs(cost.prepareFlopsPerEnvStep - prepare) < 1e-3);
    QVERIFY(std::abs(cost.updateFlopsPerEnvStep - update) < 1e-3);
    QVERIFY(std::abs(cost.flopsPerEnvStep() - (rollout + prepare + update)) < 1e-3);
}

QTEST_GUILESS_MAIN(TestUpdateCost)
#include "TestUpdateCost.moc"
