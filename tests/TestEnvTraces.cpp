#include "CellTable.h"
#include "env/BatchedPatrolEnv.h"
#include "TestPaths.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

using namespace patrol;

// Replays the four reference traces (tests/data/mesa-reference/traces.json, produced by the
// reference implementation's own Python environment on cells.jsonl) from the best start and
// compares every position, observation value, mask and cooperative reward exactly.
class TestEnvTraces : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void replaysReferenceTrace_data();
    void replaysReferenceTrace();

private:
    CellTable m_cells;
    QJsonArray m_cases;
};

void TestEnvTraces::initTestCase()
{
    m_cells = CellTable::readJsonl(TestPaths::testData(u"/mesa-reference/cells.jsonl"));
    QFile file(TestPaths::testData(u"/mesa-reference/traces.json"));
    QVERIFY(file.open(QIODevice::ReadOnly));
    m_cases = QJsonDocument::fromJson(file.readAll()).object().value(QStringLiteral("cases")).toArray();
    QCOMPARE(m_cases.size(), 4);
}

void TestEnvTraces::replaysReferenceTrace_data()
{
    QTest::addColumn<int>("index");
    QTest::newRow("N2_L6_best_valid") << 0;
    QTest::newRow("N5_L3_best_valid") << 1;
    QTest::newRow("N10_L1_best_valid") << 2;
    QTest::newRow("N5_L1_best_any (masked actions)") << 3;
}

namespace {

void compareState(const QJsonObject &expected, const BatchedPatrolEnv &env, const std::vector<float> &obs,
                  const std::vector<float> &masks, const QString &where)
{
    const int n = env.agents();
    const int d = env.observationSize();
    const QJsonArray positions = expected.value(QStringLiteral("positions")).toArray();
    const QJsonArray obsRows = expected.value(QStringLiteral("obs")).toArray();
    const QJsonArray maskRows = expected.value(QStringLiteral("mask")).toArray();
    QCOMPARE(positions.size(), n);
    for (int i = 0; i < n; ++i) {
        if (env.positions()[i] != positions[i].toInt())
            QFAIL(qPrintable(QStringLiteral("%1 agent %2: position %3, expected %4").arg(where).arg(i).arg(env.positions()[i]).arg(positions[i].toInt())));
        const QJsonArray row = obsRows[i].toArray();
        QCOMPARE(row.size(), d);
        for (int k = 0; k < d; ++k) {
            if (obs[static_cast<size_t>(i) * d + k] != static_cast<float>(row[k].toDouble()))
                QFAIL(qPrintable(QStringLiteral("%1 agent %2 obs[%3]: %4, expected %5").arg(where).arg(i).arg(k).arg(obs[static_cast<size_t>(i) * d + k]).arg(row[k].toDouble())));
        }
        const QJsonArray mask = maskRows[i].toArray();
        for (int k = 0; k < 9; ++k) {
            if (masks[static_cast<size_t>(i) * 9 + k] != static_cast<float>(mask[k].toDouble()))
                QFAIL(qPrintable(QStringLiteral("%1 agent %2 mask[%3] differs").arg(where).arg(i).arg(k)));
        }
    }
}

} // namespace

void TestEnvTraces::replaysReferenceTrace()
{
    QFETCH(int, index);
    const QJsonObject c = m_cases[index].toObject();
    ScenarioConfig config;
    config.agents = c.value(QStringLiteral("agents")).toInt();
    config.lineOfSight = c.value(QStringLiteral("los")).toInt();
    config.start = StartMode::Best;
    const QJsonObject params = c.value(QStringLiteral("params")).toObject();
    config.nu = params.value(QStringLiteral("out_of_zone")).toDouble();
    config.alpha = params.value(QStringLiteral("reward_exploration")).toDouble();
    config.eta = params.value(QStringLiteral("normalizer_crimes")).toDouble();
    const PatrolGraph graph(m_cells, config.skipEdgesTowardNodeZero);
    BatchedPatrolEnv env(graph, config, 1, 1);
    const int n = config.agents;
    std::vector<float> obs(static_cast<size_t>(n) * env.observationSize()), masks(static_cast<size_t>(n) * 9);
    std::vector<double> rewards(static_cast<size_t>(n));
    const EnvBuffers out{obs.data(), masks.data(), rewards.data()};
    env.reset(0, out);
    compareState(c.value(QStringLiteral("start")).toObject(), env, obs, masks, QStringLiteral("start"));

    const QJsonArray actions = c.value(QStringLiteral("actions")).toArray();
    const QJsonArray steps = c.value(QStringLiteral("steps")).toArray();
    QCOMPARE(actions.size(), 50);
    QCOMPARE(steps.size(), 50);
    int masked = 0;
    std::vector<int32_t> a(static_cast<size_t>(n));
    for (int t = 0; t < 50; ++t) {
        QVERIFY(!env.done());
        const QJsonArray row = actions[t].toArray();
        for (int i = 0; i < n; ++i)
            a[i] = row[i].toInt();
        env.step(a.data(), out);
        for (int i = 0; i < n; ++i)
            masked += env.moved()[i] ? 0 : 1;
        const QJsonObject expected = steps[t].toObject();
        compareState(expected, env, obs, masks, QStringLiteral("step %1").arg(t));
        const QJsonArray r = expected.value(QStringLiteral("reward")).toArray();
        for (int i = 0; i < n; ++i) {
            if (!(rewards[i] == r[i].toDouble()))
                QFAIL(qPrintable(QStringLiteral("step %1 agent %2: reward %3, expected %4").arg(t).arg(i).arg(rewards[i], 0, 'g', 17).arg(r[i].toDouble(), 0, 'g', 17)));
        }
    }
    QVERIFY(env.done());
    if (index == 3)
        QVERIFY(masked > 0); // the "any" case exercises the no-move rule
    else
        QCOMPARE(masked, 0);
}

QTEST_GUILESS_MAIN(TestEnvTraces)
#include "TestEnvTraces.moc"
