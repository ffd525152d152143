// The comparison table: best values per column, the paper's Markdown and LaTeX layout
// with the best in bold, CSV with the spread over episodes, and atomic writing. The rows are the
// paper's zone 3 rows (model-spec §8.3) and hand-made spreads, so every expected text is written
// out by hand below.

#include "PatrolError.h"
#include "env/EvaluationRunner.h"
#include "eval/ComparisonTable.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QTemporaryDir>
#include <QTest>

using namespace patrol;

namespace {

ComparisonRow row(const QString &method, const QString &los, int n, int episodes, std::array<double, 4> w, double entropy)
{
    ComparisonRow r;
    r.method = method;
    r.losLabel = los;
    r.init = QStringLiteral("best");
    r.agents = n;
    r.episodes = episodes;
    for (int k = 0; k < 4; ++k)
        r.w[k] = w[k];
    r.entropy = entropy;
    return r;
}

// Zone 3, best start: the greedy with N = 2 and three VDPPO rows.
ComparisonTable paperTable()
{
    ComparisonTable t;
    ComparisonRow greedy = row(QStringLiteral("Greedy"), QStringLiteral("Greedy"), 2, 1, {0.760, 0.580, 0.350, 0.180}, 0.0);
    for (int k = 0; k < 4; ++k)
        greedy.spread[k] = Spread{*greedy.w[k], 0.0, *greedy.w[k], *greedy.w[k]};
    t.addRow(greedy);
    ComparisonRow r1 = row(QStringLiteral("VDPPO"), QStringLiteral("3"), 5, 100, {0.999, 0.984, 0.909, 0.783}, 5.06);
    r1.spread = {Spread{0.999, 0.0099, 0.9, 1.0}, Spread{0.984, 0.05, 0.8, 1.0}, Spread{0.909, 0.1, 0.6, 1.0}, Spread{0.783, 0.12, 0.5, 0.95}};
    t.addRow(r1);
    t.addRow(row(QStringLiteral("VDPPO"), QStringLiteral("3"), 10, 100, {1.000, 0.995, 0.966, 0.890}, 5.78));
    t.addRow(row(QStringLiteral("VDPPO"), QStringLiteral("6"), 10, 100, {0.998, 0.999, 0.994, 0.916}, 5.71));
    return t;
}

} // namespace

class TestComparisonTable : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void bestPerColumn_data();
    void bestPerColumn();
    void markdown();
    void latex();
    void csv();
    void tiesAndMissingValues();
    void methodColumn();
    void spreadText();
    void fromEvaluation();
    void jsonRoundTrip();
    void paperOrder();
    void writeFiles_data();
    void writeFiles();
    void writeErrors();
};

void TestComparisonTable::bestPerColumn_data()
{
    QTest::addColumn<int>("column");
    QTest::addColumn<std::vector<int>>("best");
    QTest::newRow("W3: 1.000 (LoS 3, N 10)") << 0 << std::vector<int>{2};
    QTest::newRow("W5: 0.999 (LoS 6)") << 1 << std::vector<int>{3};
    QTest::newRow("W10: 0.994 (LoS 6)") << 2 << std::vector<int>{3};
    QTest::newRow("W20: 0.916 (LoS 6)") << 3 << std::vector<int>{3};
    QTest::newRow("Entropy: 5.78 (LoS 3, N 10)") << 4 << std::vector<int>{2};
}

void TestComparisonTable::bestPerColumn()
{
    QFETCH(int, column);
    QFETCH(std::vector<int>, best);
    const ComparisonTable t = paperTable();
    QCOMPARE(t.bestRows(column), best);
    QVERIFY(t.isBest(best.front(), column));
    QVERIFY(!t.isBest(0, column)); // the greedy row is never the best here
}

void TestComparisonTable::markdown()
{
    const QString expected = QStringLiteral(
        "| LoS | Init | N | W3 | W5 | W10 | W20 | Entropy |\n"
        "|---|---|---|---|---|---|---|---|\n"
        "| Greedy | best | 2 | 0.760 | 0.580 | 0.350 | 0.180 | 0.00 |\n"
        "| 3 | best | 5 | 0.999 | 0.984 | 0.909 | 0.783 | 5.06 |\n"
        "| 3 | best | 10 | **1.000** | 0.995 | 0.966 | 0.890 | **5.78** |\n"
        "| 6 | best | 10 | 0.998 | **0.999** | **0.994** | **0.916** | 5.71 |\n");
    QCOMPARE(paperTable().toMarkdown(), expected);
}

void TestComparisonTable::latex()
{
    const QString expected = QStringLiteral(
        "\\begin{tabular}{llrrrrrr}\n"
        "\\hline\n"
        "LoS & Init & N & $W_{3}$ & $W_{5}$ & $W_{10}$ & $W_{20}$ & Entropy \\\\\n"
        "\\hline\n"
        "Greedy & best & 2 & 0.760 & 0.580 & 0.350 & 0.180 & 0.00 \\\\\n"
        "3 & best & 5 & 0.999 & 0.984 & 0.909 & 0.783 & 5.06 \\\\\n"
        "3 & best & 10 & \\textbf{1.000} & 0.995 & 0.966 & 0.890 & \\textbf{5.78} \\\\\n"
        "6 & best & 10 & 0.998 & \\textbf{0.999} & \\textbf{0.994} & \\textbf{0.916} & 5.71 \\\\\n"
        "\\hline\n"
        "\\end{tabular}\n");
    QCOMPARE(paperTable().toLatex(), expected);
}

void TestComparisonTable::csv()
{
    const QString expected = QStringLiteral(
        "Method,LoS,Init,N,Episodes,W3,W5,W10,W20,Entropy,W3_mean,W3_sd,W3_min,W3_max,W5_mean,W5_sd,W5_min,W5_max,"
        "W10_mean,W10_sd,W10_min,W10_max,W20_mean,W20_sd,W20_min,W20_max\n"
        "Greedy,Greedy,best,2,1,0.760,0.580,0.350,0.180,0.00,0.760,0.000,0.760,0.760,0.580,0.000,0.580,0.580,"
        "0.350,0.000,0.350,0.350,0.180,0.000,0.180,0.180\n"
        "VDPPO,3,best,5,100,0.999,0.984,0.909,0.783,5.06,0.999,0.010,0.900,1.000,0.984,0.050,0.800,1.000,"
        "0.909,0.100,0.600,1.000,0.783,0.120,0.500,0.950\n"
        "VDPPO,3,best,10,100,1.000,0.995,0.966,0.890,5.78,,,,,,,,,,,,,,,,\n"
        "VDPPO,6,best,10,100,0.998,0.999,0.994,0.916,5.71,,,,,,,,,,,,,,,,\n");
    QCOMPARE(paperTable().toCsv(), expected);
}

void TestComparisonTable::tiesAndMissingValues()
{
    ComparisonTable t;
    // 0.9996 prints as 1.000: a tie with 1.0, both bold. Entropies 4.004 and 4.0 both print 4.00.
    t.addRow(row(QStringLiteral("Greedy"), QStringLiteral("Greedy"), 5, 100, {0.9996, 0.5, 0.2, 0.1}, 4.004));
    t.addRow(row(QStringLiteral("VDPPO"), QStringLiteral("3"), 5, 100, {1.0, 0.6, 0.1, 0.1}, 4.0));
    ComparisonRow missing = row(QStringLiteral("VDPPO"), QStringLiteral("1"), 5, 100, {0.9, 0.0, 0.3, 0.2}, 3.5);
    missing.w[1].reset(); // |Top_5| = 0
    t.addRow(missing);
    QCOMPARE(t.bestRows(0), (std::vector<int>{0, 1}));
    QCOMPARE(t.bestRows(1), (std::vector<int>{1}));
    QCOMPARE(t.bestRows(2), (std::vector<int>{2}));
    QCOMPARE(t.bestRows(3), (std::vector<int>{2}));
    QCOMPARE(t.bestRows(4), (std::vector<int>{0, 1}));
    QCOMPARE(ComparisonTable::printedValue(t.rows()[0], 0), std::optional<double>(1.0));
    QCOMPARE(ComparisonTable::printedValue(t.rows()[2], 1), std::optional<double>());
    const QStringList lines = t.toMarkdown().split(QLatin1Char('\n'));
    QCOMPARE(lines[2], QStringLiteral("| Greedy | best | 5 | **1.000** | 0.500 | 0.200 | 0.100 | **4.00** |"));
    QCOMPARE(lines[3], QStringLiteral("| 3 | best | 5 | **1.000** | **0.600** | 0.100 | 0.100 | **4.00** |"));
    QCOMPARE(lines[4], QStringLiteral("| 1 | best | 5 | 0.900 | n/a | **0.300** | **0.200** | 3.50 |"));
    QCOMPARE(t.spreadText(2, 1), QStringLiteral("n/a: Top_5 is empty"));
    // Nothing stands out in a column where every row is n/a or prints the same value.
    ComparisonTable alone;
    alone.addRow(missing);
    QVERIFY(alone.bestRows(0).empty());
    QVERIFY(alone.bestRows(1).empty());
    QVERIFY(ComparisonTable().bestRows(0).empty());
    alone.addRow(row(QStringLiteral("Greedy"), QStringLiteral("Greedy"), 2, 1, {0.1, 0.7, 0.3, 0.25}, 3.5));
    QVERIFY(alone.bestRows(1).empty()); // n/a and 0.700: one value
    QVERIFY(alone.bestRows(2).empty()); // 0.300 twice
    QVERIFY(alone.bestRows(4).empty()); // 3.50 twice
    QCOMPARE(alone.bestRows(0), std::vector<int>{0});
    QCOMPARE(alone.bestRows(3), std::vector<int>{1});
}

void TestComparisonTable::methodColumn()
{
    ComparisonTable t = paperTable();
    QVERIFY(!t.showsMethodColumn()); // one learned method beside the greedy: the paper's layout
    t.addRow(row(QStringLiteral("IP_PO & co"), QStringLiteral("3"), 5, 100, {0.5, 0.5, 0.5, 0.5}, 1.0));
    QVERIFY(t.showsMethodColumn());
    const QStringList md = t.toMarkdown().split(QLatin1Char('\n'));
    QCOMPARE(md[0], QStringLiteral("| Method | LoS | Init | N | W3 | W5 | W10 | W20 | Entropy |"));
    QCOMPARE(md[1], QStringLiteral("|---|---|---|---|---|---|---|---|---|"));
    QCOMPARE(md[2], QStringLiteral("| Greedy | Greedy | best | 2 | 0.760 | 0.580 | 0.350 | 0.180 | 0.00 |"));
    const QStringList tex = t.toLatex().split(QLatin1Char('\n'));
    QCOMPARE(tex[0], QStringLiteral("\\begin{tabular}{lllrrrrrr}"));
    QCOMPARE(tex[8], QStringLiteral("IP\\_PO \\& co & 3 & best & 5 & 0.500 & 0.500 & 0.500 & 0.500 & 1.00 \\\\"));
}

void TestComparisonTable::spreadText()
{
    const ComparisonTable t = paperTable();
    QCOMPARE(t.spreadText(1, 0), QStringLiteral("mean 0.999, sd 0.010, min 0.900, max 1.000 over 100 episodes"));
    QCOMPARE(t.spreadText(0, 3), QStringLiteral("mean 0.180, sd 0.000, min 0.180, max 0.180 over 1 episode"));
    QCOMPARE(t.spreadText(2, 0), QString()); // no spread recorded
    QCOMPARE(t.spreadText(1, 4), QString()); // entropy has none
    QCOMPARE(t.spreadText(9, 0), QString());
}

void TestComparisonTable::fromEvaluation()
{
    EvaluationResult e;
    e.scenario.agents = 5;
    e.scenario.start = StartMode::Best;
    e.coverage.episodes = 100;
    e.coverage.entropyPaper = 4.08;
    const double ws[3] = {0.778, 0.665, 0.730};
    for (int k = 0; k < 3; ++k) {
        PsiCoverage p;
        p.psi = CoverageMetrics::kPsi[k];
        p.w = ws[k];
        p.wRaw = ws[k] + 1e-4;
        p.perEpisode = Spread{ws[k], 0.1, 0.5, 1.0};
        e.coverage.psi.push_back(p);
    }
    PsiCoverage empty;
    empty.psi = 20;
    e.coverage.psi.push_back(empty);
    const ComparisonRow r = ComparisonRow::fromEvaluation(QStringLiteral("VDPPO"), QStringLiteral("3"), e);
    QCOMPARE(r.method, QStringLiteral("VDPPO"));
    QCOMPARE(r.losLabel, QStringLiteral("3"));
    QCOMPARE(r.init, QStringLiteral("best"));
    QCOMPARE(r.agents, 5);
    QCOMPARE(r.episodes, 100);
    QCOMPARE(r.w[0], std::optional<double>(0.778)); // the rounded value, not W_raw
    QCOMPARE(r.w[2], std::optional<double>(0.730));
    QVERIFY(!r.w[3]);
    QCOMPARE(r.spread[1]->mean, 0.665);
    QCOMPARE(r.spread[1]->max, 1.0);
    QVERIFY(!r.spread[3]);
    QCOMPARE(r.entropy, 4.08);
    QCOMPARE(r.toJson().value(QStringLiteral("W")).toObject().value(QStringLiteral("3")).toDouble(), 0.778);
    QVERIFY(r.toJson().value(QStringLiteral("W")).toObject().value(QStringLiteral("20")).isNull());
}

void TestComparisonTable::jsonRoundTrip()
{
    ComparisonTable t = paperTable();
    t.addRow(row(QStringLiteral("VDPPO"), QStringLiteral("1"), 2, 100, {0.5, 0.4, 0.3, 0.2}, 4.2));
    const QJsonObject json = t.toJson();
    QCOMPARE(json.value(QStringLiteral("best_rows")).toObject().value(QStringLiteral("W5")).toArray(), (QJsonArray{3}));
    const ComparisonTable back = ComparisonTable::fromJson(json);
    QCOMPARE(back.toMarkdown(), t.toMarkdown());
    QCOMPARE(back.toCsv(), t.toCsv());
    QCOMPARE(back.rows()[1].spread[0]->sd, 0.0099);
    QVERIFY(!back.rows()[2].spread[0]);
    QJsonObject bad = t.rows()[0].toJson();
    bad.insert(QStringLiteral("agents"), QStringLiteral("two"));
    try {
        ComparisonRow::fromJson(bad);
        QFAIL("no error");
    } catch (const PatrolError &e) {
        QVERIFY2(e.message().contains(QLatin1String("\"agents\"")), qPrintable(e.message()));
    }
    QVERIFY_THROWS_EXCEPTION(PatrolError, ComparisonTable::fromJson(QJsonObject{}));
}

void TestComparisonTable::paperOrder()
{
    // Added out of order; the paper lists Greedy random 2, 5, Greedy best 2, then LoS 1 before
    // LoS 3 (not "10" before "3" as text would), random before best, N ascending.
    ComparisonTable t;
    auto add = [&t](const QString &method, const QString &los, const QString &init, int n) {
        ComparisonRow r = row(method, los, n, 100, {0.1, 0.1, 0.1, 0.1}, 1.0);
        r.init = init;
        t.addRow(r);
    };
    add(QStringLiteral("VDPPO"), QStringLiteral("10"), QStringLiteral("best"), 2);
    add(QStringLiteral("VDPPO"), QStringLiteral("3"), QStringLiteral("best"), 5);
    add(QStringLiteral("Greedy"), QStringLiteral("Greedy"), QStringLiteral("best"), 2);
    add(QStringLiteral("VDPPO"), QStringLiteral("3"), QStringLiteral("random"), 5);
    add(QStringLiteral("Greedy"), QStringLiteral("Greedy"), QStringLiteral("random"), 5);
    add(QStringLiteral("VDPPO"), QStringLiteral("3"), QStringLiteral("best"), 2);
    add(QStringLiteral("Greedy"), QStringLiteral("Greedy"), QStringLiteral("random"), 2);
    add(QStringLiteral("VDPPO"), QStringLiteral("1"), QStringLiteral("best"), 10);
    t.sortPaperOrder();
    QStringList order;
    for (const ComparisonRow &r : t.rows())
        order << QStringLiteral("%1 %2 %3").arg(r.losLabel, r.init).arg(r.agents);
    QCOMPARE(order, (QStringList{"Greedy random 2", "Greedy random 5", "Greedy best 2", "1 best 10", "3 random 5", "3 best 2",
                                 "3 best 5", "10 best 2"}));
}

void TestComparisonTable::writeFiles_data()
{
    QTest::addColumn<QString>("name");
    QTest::addColumn<int>("format");
    QTest::newRow("csv") << "table.csv" << int(ComparisonTable::Format::Csv);
    QTest::newRow("md") << "table.md" << int(ComparisonTable::Format::Markdown);
    QTest::newRow("markdown") << "table.Markdown" << int(ComparisonTable::Format::Markdown);
    QTest::newRow("tex") << "table.TEX" << int(ComparisonTable::Format::Latex);
}

void TestComparisonTable::writeFiles()
{
    QFETCH(QString, name);
    QFETCH(int, format);
    QTemporaryDir dir;
    const QString path = dir.filePath(name);
    const ComparisonTable::Format f = ComparisonTable::formatForPath(path);
    QCOMPARE(int(f), format);
    const ComparisonTable t = paperTable();
    t.write(path, f);
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    QCOMPARE(QString::fromUtf8(file.readAll()), t.text(f));
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden), QStringList{name});
}

void TestComparisonTable::writeErrors()
{
    QTemporaryDir dir;
    try {
        ComparisonTable::formatForPath(dir.filePath(QStringLiteral("table.txt")));
        QFAIL("no error");
    } catch (const PatrolError &e) {
        QVERIFY2(e.message().contains(QLatin1String("table.txt")) && e.message().contains(QLatin1String(".csv, .md or .tex")), qPrintable(e.message()));
    }
    const QString missing = dir.filePath(QStringLiteral("missing/table.md"));
    try {
        paperTable().write(missing, ComparisonTable::Format::Markdown);
        QFAIL("no error");
    } catch (const PatrolError &e) {
        QVERIFY2(e.message().startsWith(missing + QStringLiteral(": cannot write")), qPrintable(e.message()));
    }
    QVERIFY(QDir(dir.path()).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot).isEmpty());
}

QTEST_GUILESS_MAIN(TestComparisonTable)
#include "TestComparisonTable.moc"
