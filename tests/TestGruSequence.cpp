// The actor's GRU (runGruSequence, a recurrence with its own backward) against libtorch's
// torch::nn::GRU on the same weights: outputs, last state and every gradient.

#include "learn/GruSequence.h"

#include <QTest>

#include <torch/torch.h>

namespace {

double maxRelativeDifference(const torch::Tensor &a, const torch::Tensor &b)
{
    const double scale = std::max(1.0, b.abs().max().item<double>());
    return (a - b).abs().max().item<double>() / scale;
}

} // namespace

class TestGruSequence : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void equalsLibtorchsGru_data();
    void equalsLibtorchsGru();
    void stepByStepEqualsTheWholeSequence();
    void refusesOtherShapes();
};

void TestGruSequence::equalsLibtorchsGru_data()
{
    QTest::addColumn<int>("sequences");
    QTest::addColumn<int>("steps");
    QTest::addColumn<int>("input");
    QTest::addColumn<int>("hidden");
    QTest::addColumn<bool>("zeroStart");
    QTest::addColumn<bool>("outputsInLoss");
    QTest::newRow("one step") << 3 << 1 << 4 << 5 << false << true;
    QTest::newRow("short sequences") << 4 << 6 << 7 << 8 << false << true;
    QTest::newRow("zero start state") << 5 << 12 << 6 << 16 << true << true;
    QTest::newRow("paper-like widths") << 6 << 50 << 32 << 64 << false << true;
    QTest::newRow("only the last state in the loss") << 4 << 9 << 5 << 8 << false << false;
}

void TestGruSequence::equalsLibtorchsGru()
{
    QFETCH(int, sequences);
    QFETCH(int, steps);
    QFETCH(int, input);
    QFETCH(int, hidden);
    QFETCH(bool, zeroStart);
    QFETCH(bool, outputsInLoss);
    torch::manual_seed(7);
    torch::nn::GRU gru(torch::nn::GRUOptions(input, hidden).num_layers(1).batch_first(true));
    auto x = torch::randn({sequences, steps, input}).requires_grad_();
    auto h0 = (zeroStart ? torch::zeros({1, sequences, hidden}) : torch::randn({1, sequences, hidden}) * 0.5).requires_grad_();
    // A loss that weighs every step's output and the last state differently, so that both incoming
    // gradients matter.
    auto outputWeights = torch::randn({sequences, steps, hidden});
    auto lastWeights = torch::randn({1, sequences, hidden});
    auto loss = [&](const torch::Tensor &outputs, const torch::Tensor &last) {
        const auto lastTerm = (last * lastWeights).sum();
        return outputsInLoss ? (outputs * outputWeights).sum() + lastTerm : lastTerm;
    };

    auto [expectedOutputs, expectedLast] = gru->forward(x, h0);
    loss(expectedOutputs, expectedLast).backward();
    std::map<std::string, torch::Tensor> expectedGrads;
    for (const auto &p : gru->named_parameters())
        expectedGrads[p.key()] = p.value().grad().clone();
    const auto expectedX = x.grad().clone(), expectedH0 = h0.grad().clone();
    gru->zero_grad();
    x.mutable_grad() = torch::Tensor();
    h0.mutable_grad() = torch::Tensor();

    const auto got = patrol::runGruSequence(gru, x, h0);
    QCOMPARE(got.outputs.sizes().vec(), expectedOutputs.sizes().vec());
    QCOMPARE(got.last.sizes().vec(), expectedLast.sizes().vec());
    QVERIFY2(maxRelativeDifference(got.outputs, expectedOutputs) < 1e-5, "outputs");
    QVERIFY2(maxRelativeDifference(got.last, expectedLast) < 1e-5, "last state");
    loss(got.outputs, got.last).backward();
    for (const auto &p : gru->named_parameters())
        QVERIFY2(maxRelativeDifference(p.value().grad(), expectedGrads.at(p.key())) < 1e-4, p.key().c_str());
    QVERIFY2(maxRelativeDifference(x.grad(), expectedX) < 1e-4, "input gradient");
    QVERIFY2(maxRelativeDifference(h0.grad(), expectedH0) < 1e-4, "start state gradient");
}

void TestGruSequence::stepByStepEqualsTheWholeSequence()
{
    // The rollout runs one step at a time, carrying the state; training runs the whole sequence.
    torch::manual_seed(3);
    torch::nn::GRU gru(torch::nn::GRUOptions(5, 6).num_layers(1).batch_first(true));
    torch::NoGradGuard noGrad;
    const auto x = torch::randn({4, 9, 5});
    const auto whole = patrol::runGruSequence(gru, x, torch::zeros({1, 4, 6}));
    auto state = torch::zeros({1, 4, 6});
    for (int k = 0; k < 9; ++k) {
        const auto step = patrol::runGruSequence(gru, x.narrow(1, k, 1), state);
        QVERIFY(torch::allclose(step.outputs.select(1, 0), whole.outputs.select(1, k), 1e-6, 1e-6));
        state = step.last;
    }
    QVERIFY(torch::allclose(state, whole.last, 1e-6, 1e-6));
}

void TestGruSequence::refusesOtherShapes()
{
    torch::nn::GRU twoLayers(torch::nn::GRUOptions(3, 4).num_layers(2).batch_first(true));
    QVERIFY_THROWS_EXCEPTION(c10::Error, patrol::runGruSequence(twoLayers, torch::zeros({2, 3, 3}), torch::zeros({1, 2, 4})));
    torch::nn::GRU timeFirst(torch::nn::GRUOptions(3, 4).num_layers(1));
    QVERIFY_THROWS_EXCEPTION(c10::Error, patrol::runGruSequence(timeFirst, torch::zeros({2, 3, 3}), torch::zeros({1, 2, 4})));
}

QTEST_GUILESS_MAIN(TestGruSequence)
#include "TestGruSequence.moc"
