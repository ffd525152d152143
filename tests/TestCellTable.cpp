#include "CellTable.h"
#include "PatrolError.h"
#include "TestPaths.h"

#include <QCryptographicHash>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using namespace patrol;

class TestCellTable : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void readsReferenceTable();
    void roundTripsBitForBit();
    void shortestDouble_data();
    void shortestDouble();
    void edgesSkipNodeZeroQuirk();
    void rejectsBadLines_data();
    void rejectsBadLines();
    void headerChecksCountAndChecksum_data();
    void headerChecksCountAndChecksum();
    void oldFileReadsWithNotice();
    void warnsOfAllZeroSigma();
};

namespace {

QByteArray readAll(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QString writeBytes(const QTemporaryDir &dir, const QByteArray &bytes)
{
    const QString path = dir.filePath(QStringLiteral("cells.jsonl"));
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate))
        return {};
    f.write(bytes);
    return path;
}

} // namespace

void TestCellTable::readsReferenceTable()
{
    const CellTable table = CellTable::readJsonl(TestPaths::testData(u"/mesa-reference/cells.jsonl"));
    QCOMPARE(table.size(), 311);
    // First line of the file: node 0 at (73965, 8442), 1 crime, est 83.33333333333334.
    QCOMPARE(table.cell(0).row, 73965);
    QCOMPARE(table.cell(0).col, 8442);
    QCOMPARE(table.cell(0).crimes, 1);
    QCOMPARE(table.cell(0).est, 83.33333333333334);
    QCOMPARE(table.nodeAt({73965, 8459}).value(), 6);
    QVERIFY(!table.nodeAt({0, 0}).has_value());
}

void TestCellTable::roundTripsBitForBit()
{
    const QString source = TestPaths::testData(u"/mesa-reference/cells.jsonl");
    const CellTable table = CellTable::readJsonl(source);
    QTemporaryDir dir;
    const QString copy = dir.filePath(QStringLiteral("cells.jsonl"));
    table.writeJsonl(copy);
    const QByteArray reference = readAll(source), written = readAll(copy);
    // The reference file was written by Python (repr of doubles): our cell lines must match it byte
    // for byte, after a header with the count and the SHA-256 of those lines.
    const qsizetype headerEnd = written.indexOf('\n') + 1;
    QCOMPARE(written.mid(headerEnd), reference);
    const QByteArray sha = QCryptographicHash::hash(reference, QCryptographicHash::Sha256).toHex();
    QCOMPARE(written.left(headerEnd), "{\"patrol_cells\":1,\"count\":311,\"sha256\":\"" + sha + "\"}\n");
    QVERIFY(CellTable::readJsonl(copy) == table);
    // The identity of the table is its cell lines: the same with and without the header.
    QCOMPARE(CellTable::contentSha256(copy), QString::fromLatin1(sha));
    QCOMPARE(CellTable::contentSha256(source), QString::fromLatin1(sha));
}

void TestCellTable::shortestDouble_data()
{
    QTest::addColumn<double>("value");
    QTest::addColumn<QByteArray>("text");
    QTest::newRow("zero") << 0.0 << QByteArray("0.0");
    QTest::newRow("integer") << 250.0 << QByteArray("250.0");
    QTest::newRow("third") << 250.0 / 3.0 << QByteArray("83.33333333333333");
    // Spec §1.9: (14/20000 * 100) * 50
    QTest::newRow("spec 1.9") << (14.0 / 20000.0 * 100.0) * 50.0 << QByteArray("3.4999999999999996");
}

void TestCellTable::shortestDouble()
{
    QFETCH(double, value);
    QFETCH(QByteArray, text);
    QCOMPARE(patrol::shortestDouble(value), text);
    QCOMPARE(text.toDouble(), value);
}

void TestCellTable::edgesSkipNodeZeroQuirk()
{
    // Three cells in a row; node 0 lists nobody, the others list their west neighbour.
    // Edges towards node 0 are skipped under the quirk: only (1,2) remains; without it (0,1),(1,2).
    std::vector<GridCell> cells(3);
    for (int i = 0; i < 3; ++i) {
        cells[i].node = i;
        cells[i].row = 10;
        cells[i].col = i;
        cells[i].zone = true;
        if (i > 0)
            cells[i].streetNeighbours = {{10, i - 1}};
    }
    const CellTable table(cells);
    QCOMPARE(table.edges(true), (std::vector<std::pair<int, int>>{{1, 2}}));
    QCOMPARE(table.edges(false), (std::vector<std::pair<int, int>>{{0, 1}, {1, 2}}));
}

void TestCellTable::rejectsBadLines_data()
{
    QTest::addColumn<QByteArray>("content");
    QTest::addColumn<QString>("expected");
    const QByteArray good = R"({"node":0,"row":1,"col":1,"zone":true,"walkable":true,"street_neighbours":[[1,2]],"crimes":0,"est":0.0})";
    QTest::newRow("malformed") << (good + "\n{\"node\":1,") << QStringLiteral("line 2: not a JSON object");
    QTest::newRow("missing est") << QByteArray(R"({"node":0,"row":1,"col":1,"zone":true,"walkable":true,"street_neighbours":[],"crimes":0})")
                                 << QStringLiteral("line 1: field \"est\" is missing");
    QTest::newRow("gap in node ids") << (good + "\n" + QByteArray(good).replace("\"node\":0", "\"node\":2").replace("\"col\":1", "\"col\":3"))
                                     << QStringLiteral("line 2: node ids must be contiguous from 0 in file order: expected node 1, found 2");
    QTest::newRow("non-adjacent neighbour") << QByteArray(good).replace("[[1,2]]", "[[1,3]]")
                                            << QStringLiteral("line 1: street neighbour [1, 3] is not one of the 8 cells adjacent to [1, 1]");
    QTest::newRow("empty") << QByteArray("\n") << QStringLiteral("the cell table holds no cells");
    QTest::newRow("negative crimes") << QByteArray(good).replace("\"crimes\":0", "\"crimes\":-4")
                                     << QStringLiteral("line 1: field \"crimes\" is -4, expected a count >= 0");

    // Mesa's 311 cells (rows 73939..73965, cols 8441..8466: a 27 x 26 box) and one stray cell.
    QFile mesaFile(TestPaths::testData(u"/mesa-reference/cells.jsonl"));
    QVERIFY(mesaFile.open(QIODevice::ReadOnly));
    const QByteArray mesa = mesaFile.readAll();
    const auto stray = [&](long long row, long long col) {
        return mesa + "{\"node\":311,\"row\":" + QByteArray::number(row) + ",\"col\":" + QByteArray::number(col)
               + R"(,"zone":false,"walkable":true,"street_neighbours":[],"crimes":0,"est":0.0})" + "\n";
    };
    QTest::newRow("row near 2^31") << stray(2147483000LL, 8441)
                                   << QStringLiteral("line 312: field \"row\" is 2147483000, expected a cell index between -100000000 and 100000000");
    QTest::newRow("col near -2^31") << stray(73939, -2147483000LL)
                                    << QStringLiteral("line 312: field \"col\" is -2147483000, expected a cell index between -100000000 and 100000000");
    // 4,000,000 rows below the others: (73965 + 3926061 + 1) x 26 = 104000702 box cells.
    QTest::newRow("box over the limit") << stray(73939 - 4000000, 8441)
                                        << QStringLiteral("line 312: field \"row\" is -3926061, which makes the cells span 4000027 x 26 = 104000702 box "
                                                          "cells, over the limit of 100000000");
    QTest::newRow("box over the limit by col") << stray(73939, 8441 + 4000000)
                                               << QStringLiteral("line 312: field \"col\" is 4008441, which makes the cells span 27 x 4000001 = 108000027 "
                                                                 "box cells");
}

void TestCellTable::rejectsBadLines()
{
    QFETCH(QByteArray, content);
    QFETCH(QString, expected);
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("bad.jsonl"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(content);
    f.close();
    try {
        CellTable::readJsonl(path);
        QFAIL("expected a PatrolError");
    } catch (const PatrolError &e) {
        QVERIFY2(e.message().startsWith(path), qPrintable(e.message()));
        QVERIFY2(e.message().contains(expected), qPrintable(e.message()));
    }
}

void TestCellTable::headerChecksCountAndChecksum_data()
{
    QTest::addColumn<int>("cut");       // whole lines dropped from the end
    QTest::addColumn<QByteArray>("from"); // replaced in the body
    QTest::addColumn<QByteArray>("to");
    QTest::addColumn<QString>("expected");
    // The last line of the Mesa table is node 310; cutting it leaves 310 whole lines.
    QTest::newRow("cut at a line boundary") << 1 << QByteArray() << QByteArray()
                                            << QStringLiteral("the header's field \"count\" says 311 cells but the file holds 310");
    QTest::newRow("one digit changed") << 0 << QByteArray("\"est\":83.33333333333334") << QByteArray("\"est\":93.33333333333334")
                                       << QStringLiteral("the cell lines do not match the header's field \"sha256\"");
    QTest::newRow("bad header") << 0 << QByteArray("\"count\":311") << QByteArray("\"count\":-3")
                                << QStringLiteral("line 1: field \"count\" must be a cell count >= 1");
}

void TestCellTable::headerChecksCountAndChecksum()
{
    QFETCH(int, cut);
    QFETCH(QByteArray, from);
    QFETCH(QByteArray, to);
    QFETCH(QString, expected);
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("cells.jsonl"));
    CellTable::readJsonl(TestPaths::testData(u"/mesa-reference/cells.jsonl")).writeJsonl(path);
    QByteArray bytes = readAll(path);
    for (int k = 0; k < cut; ++k)
        bytes.truncate(bytes.lastIndexOf('\n', bytes.size() - 2) + 1);
    if (!from.isEmpty()) {
        QVERIFY(bytes.contains(from));
        bytes.replace(from, to);
    }
    writeBytes(dir, bytes);
    try {
        CellTable::readJsonl(path);
        QFAIL("expected a PatrolError");
    } catch (const PatrolError &e) {
        QVERIFY2(e.message().startsWith(path), qPrintable(e.message()));
        QVERIFY2(e.message().contains(expected), qPrintable(e.message()));
    }
}

void TestCellTable::oldFileReadsWithNotice()
{
    // The reference file has no header: it reads, with one notice saying it was not checked.
    const QString source = TestPaths::testData(u"/mesa-reference/cells.jsonl");
    QStringList notes;
    QCOMPARE(CellTable::readJsonl(source, &notes).size(), 311);
    QCOMPARE(notes.size(), 1);
    QVERIFY2(notes[0].startsWith(source + QStringLiteral(": no header with the cell count and checksum")), qPrintable(notes[0]));
    // A file with the header reads without a note.
    QTemporaryDir dir;
    const QString copy = dir.filePath(QStringLiteral("cells.jsonl"));
    CellTable::readJsonl(source).writeJsonl(copy);
    notes.clear();
    CellTable::readJsonl(copy, &notes);
    QCOMPARE(notes, QStringList());
}

void TestCellTable::warnsOfAllZeroSigma()
{
    // Two cells, both with est 0: a table on which every route scores the same.
    QTemporaryDir dir;
    const QString path = writeBytes(dir, QByteArray(R"({"node":0,"row":1,"col":1,"zone":true,"walkable":true,"street_neighbours":[[1,2]],"crimes":0,"est":0.0})"
                                                    "\n"
                                                    R"({"node":1,"row":1,"col":2,"zone":true,"walkable":true,"street_neighbours":[[1,1]],"crimes":0,"est":0.0})"
                                                    "\n"));
    QStringList notes;
    CellTable::readJsonl(path, &notes);
    QCOMPARE(notes.size(), 2);
    QVERIFY2(notes[1].contains(QStringLiteral("warning: every cell's \"est\" (sigma) is 0")), qPrintable(notes[1]));
}

QTEST_GUILESS_MAIN(TestCellTable)
#include "TestCellTable.moc"
