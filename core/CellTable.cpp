#include "CellTable.h"

#include "PatrolError.h"
#include "SafeWrite.h"

#include <QCryptographicHash>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>

namespace patrol {

CellTable::CellTable(std::vector<GridCell> cells)
    : m_cells(std::move(cells))
{
    m_nodeByIndex.reserve(m_cells.size());
    for (const GridCell &c : m_cells)
        m_nodeByIndex.emplace(key(c.index()), c.node);
}

std::optional<int> CellTable::nodeAt(CellIndex index) const
{
    const auto it = m_nodeByIndex.find(key(index));
    if (it == m_nodeByIndex.end())
        return std::nullopt;
    return it->second;
}

int CellTable::zoneNodeCount() const
{
    return static_cast<int>(std::count_if(m_cells.begin(), m_cells.end(), [](const GridCell &c) { return c.zone; }));
}

std::vector<std::pair<int, int>> CellTable::edges(bool skipEdgesTowardNodeZero) const
{
    std::set<std::pair<int, int>> unique;
    for (const GridCell &c : m_cells) {
        for (const CellIndex &n : c.streetNeighbours) {
            const auto k = nodeAt(n);
            if (!k || *k == c.node)
                continue;
            if (skipEdgesTowardNodeZero && *k == 0)
                continue;
            unique.emplace(std::min(c.node, *k), std::max(c.node, *k));
        }
    }
    return {unique.begin(), unique.end()};
}

QByteArray shortestDouble(double value)
{
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    QByteArray text(buffer, static_cast<int>(result.ptr - buffer));
    // Keep it a JSON number that reads back as a double ("83" -> "83.0", like the reference).
    if (std::isfinite(value) && !text.contains('.') && !text.contains('e') && !text.contains('n'))
        text += ".0";
    return text;
}

QByteArray CellTable::toJsonLine(const GridCell &c)
{
    QByteArray line;
    line.reserve(160);
    line += "{\"node\":" + QByteArray::number(c.node);
    line += ",\"row\":" + QByteArray::number(c.row);
    line += ",\"col\":" + QByteArray::number(c.col);
    line += c.zone ? ",\"zone\":true" : ",\"zone\":false";
    line += c.walkable ? ",\"walkable\":true" : ",\"walkable\":false";
    line += ",\"street_neighbours\":[";
    for (size_t i = 0; i < c.streetNeighbours.size(); ++i) {
        if (i)
            line += ',';
        line += '[' + QByteArray::number(c.streetNeighbours[i].row) + ',' + QByteArray::number(c.streetNeighbours[i].col) + ']';
    }
    line += "],\"crimes\":" + QByteArray::number(c.crimes);
    line += ",\"est\":" + shortestDouble(c.est) + '}';
    return line;
}

QByteArray CellTable::bodyJsonl() const
{
    QByteArray body;
    body.reserve(static_cast<qsizetype>(m_cells.size()) * 120);
    for (const GridCell &c : m_cells)
        body += toJsonLine(c) + '\n';
    return body;
}

QByteArray CellTable::toJsonl() const
{
    const QByteArray body = bodyJsonl();
    const QByteArray sha = QCryptographicHash::hash(body, QCryptographicHash::Sha256).toHex();
    return "{\"" + QByteArray(kHeaderKey) + "\":1,\"count\":" + QByteArray::number(size()) + ",\"sha256\":\"" + sha + "\"}\n" + body;
}

void CellTable::writeJsonl(const QString &path) const
{
    writeFileAtomically(path, toJsonl(), QStringLiteral("%1: cannot write the cell table").arg(path));
}

namespace {

bool isHeaderLine(const QByteArray &line)
{
    return line.trimmed().startsWith("{\"" + QByteArray(CellTable::kHeaderKey) + "\"");
}

} // namespace

QString CellTable::contentSha256(const QString &path)
{
    QFile file(path);
    if (!QFileInfo(path).isFile() || !file.open(QIODevice::ReadOnly))
        throw PatrolError(QStringLiteral("%1: cannot read the cell table: %2").arg(path, QFileInfo(path).isFile() ? file.errorString() : QStringLiteral("not a regular file")));
    QCryptographicHash hash(QCryptographicHash::Sha256);
    const QByteArray first = file.readLine();
    if (!isHeaderLine(first))
        hash.addData(first);
    while (!file.atEnd())
        hash.addData(file.read(1 << 20));
    return QString::fromLatin1(hash.result().toHex());
}

namespace {

QString where(const QString &path, int line)
{
    return QStringLiteral("%1, line %2").arg(path).arg(line);
}

const QJsonValue &require(const QJsonObject &o, const char *field, QJsonValue &slot, const QString &path, int line)
{
    slot = o.value(QLatin1String(field));
    if (slot.isUndefined())
        throw PatrolError(QStringLiteral("%1: field \"%2\" is missing").arg(where(path, line), QLatin1String(field)));
    return slot;
}

int requireInt(const QJsonObject &o, const char *field, const QString &path, int line)
{
    QJsonValue v;
    require(o, field, v, path, line);
    const double d = v.toDouble(std::nan(""));
    if (!v.isDouble() || d != std::floor(d) || std::abs(d) > 2147483647.0)
        throw PatrolError(QStringLiteral("%1: field \"%2\" must be an integer").arg(where(path, line), QLatin1String(field)));
    return static_cast<int>(d);
}

bool requireBool(const QJsonObject &o, const char *field, const QString &path, int line)
{
    QJsonValue v;
    require(o, field, v, path, line);
    if (!v.isBool())
        throw PatrolError(QStringLiteral("%1: field \"%2\" must be true or false").arg(where(path, line), QLatin1String(field)));
    return v.toBool();
}

} // namespace

CellTable CellTable::readJsonl(const QString &path, QStringList *notes)
{
    QFile file(path);
    if (!file.exists())
        throw PatrolError(QStringLiteral("%1: the cell table does not exist").arg(path));
    if (!QFileInfo(path).isFile())
        throw PatrolError(QStringLiteral("%1: the cell table is not a regular file (a FIFO, device or folder)").arg(path));
    if (!file.open(QIODevice::ReadOnly))
        throw PatrolError(QStringLiteral("%1: cannot read the cell table: %2").arg(path, file.errorString()));

    std::vector<GridCell> cells;
    int lineNumber = 0;
    // The header: {"patrol_cells":1,"count":N,"sha256":"..."} over the cell lines that follow.
    std::optional<long long> headerCount;
    QByteArray headerSha;
    QCryptographicHash bodyHash(QCryptographicHash::Sha256);
    // The box the cells span sizes the environment's grids (one entry per box cell, per episode):
    // a stray cell far from the others would ask for gigabytes, a row near 2^31 overflows.
    int rowMin = 0, rowMax = 0, colMin = 0, colMax = 0;
    while (!file.atEnd()) {
        const QByteArray raw = file.readLine();
        ++lineNumber;
        if (lineNumber == 1 && isHeaderLine(raw)) {
            QJsonParseError error;
            const QJsonObject header = QJsonDocument::fromJson(raw.trimmed(), &error).object();
            const QJsonValue version = header.value(QLatin1String(kHeaderKey)), count = header.value(QLatin1String("count"));
            const QJsonValue sha = header.value(QLatin1String("sha256"));
            if (error.error != QJsonParseError::NoError || version.toDouble() != 1.0)
                throw PatrolError(QStringLiteral("%1: the header must be {\"%2\":1,\"count\":N,\"sha256\":\"...\"}").arg(where(path, 1), QLatin1String(kHeaderKey)));
            if (!count.isDouble() || count.toDouble() < 1 || count.toDouble() != std::floor(count.toDouble()) || count.toDouble() > 2147483647.0)
                throw PatrolError(QStringLiteral("%1: field \"count\" must be a cell count >= 1").arg(where(path, 1)));
            const QByteArray hex = sha.toString().toLatin1();
            if (hex.size() != 64 || QByteArray::fromHex(hex).toHex() != hex)
                throw PatrolError(QStringLiteral("%1: field \"sha256\" must be 64 lowercase hex digits").arg(where(path, 1)));
            headerCount = static_cast<long long>(count.toDouble());
            headerSha = hex;
            continue;
        }
        bodyHash.addData(raw);
        const QByteArray text = raw.trimmed();
        if (text.isEmpty())
            continue;
        QJsonParseError error;
        const QJsonDocument doc = QJsonDocument::fromJson(text, &error);
        if (error.error != QJsonParseError::NoError || !doc.isObject())
            throw PatrolError(QStringLiteral("%1: not a JSON object (%2)")
                                  .arg(where(path, lineNumber), error.error != QJsonParseError::NoError ? error.errorString() : QStringLiteral("expected {...}")));
        const QJsonObject o = doc.object();
        GridCell c;
        c.node = requireInt(o, "node", path, lineNumber);
        c.row = requireInt(o, "row", path, lineNumber);
        c.col = requireInt(o, "col", path, lineNumber);
        for (const auto &[field, value] : {std::pair{"row", c.row}, std::pair{"col", c.col}}) {
            if (std::abs(static_cast<long long>(value)) > kMaxCoordinate)
                throw PatrolError(QStringLiteral("%1: field \"%2\" is %3, expected a cell index between -%4 and %4")
                                      .arg(where(path, lineNumber), QLatin1String(field))
                                      .arg(value)
                                      .arg(kMaxCoordinate));
        }
        if (cells.empty()) {
            rowMin = rowMax = c.row;
            colMin = colMax = c.col;
        }
        const long long rows = static_cast<long long>(std::max(rowMax, c.row)) - std::min(rowMin, c.row) + 1;
        const long long cols = static_cast<long long>(std::max(colMax, c.col)) - std::min(colMin, c.col) + 1;
        if (rows * cols > kMaxBoxCells) {
            const bool byRow = c.row < rowMin || c.row > rowMax;
            throw PatrolError(QStringLiteral("%1: field \"%2\" is %3, which makes the cells span %4 x %5 = %6 box cells, over the limit of %7 "
                                             "(a stray cell far from the others?)")
                                  .arg(where(path, lineNumber), QLatin1String(byRow ? "row" : "col"))
                                  .arg(byRow ? c.row : c.col)
                                  .arg(rows)
                                  .arg(cols)
                                  .arg(rows * cols)
                                  .arg(kMaxBoxCells));
        }
        rowMin = std::min(rowMin, c.row);
        rowMax = std::max(rowMax, c.row);
        colMin = std::min(colMin, c.col);
        colMax = std::max(colMax, c.col);
        c.zone = requireBool(o, "zone", path, lineNumber);
        c.walkable = requireBool(o, "walkable", path, lineNumber);
        c.crimes = requireInt(o, "crimes", path, lineNumber);
        if (c.crimes < 0)
            throw PatrolError(QStringLiteral("%1: field \"crimes\" is %2, expected a count >= 0").arg(where(path, lineNumber)).arg(c.crimes));
        QJsonValue est;
        require(o, "est", est, path, lineNumber);
        if (!est.isDouble() || !std::isfinite(est.toDouble()) || est.toDouble() < 0)
            throw PatrolError(QStringLiteral("%1: field \"est\" must be a finite number >= 0").arg(where(path, lineNumber)));
        c.est = est.toDouble();
        QJsonValue neighbours;
        require(o, "street_neighbours", neighbours, path, lineNumber);
        if (!neighbours.isArray())
            throw PatrolError(QStringLiteral("%1: field \"street_neighbours\" must be a list of [row, col] pairs").arg(where(path, lineNumber)));
        for (const QJsonValue &pair : neighbours.toArray()) {
            const QJsonArray rc = pair.toArray();
            if (!pair.isArray() || rc.size() != 2 || !rc[0].isDouble() || !rc[1].isDouble())
                throw PatrolError(QStringLiteral("%1: field \"street_neighbours\" must be a list of [row, col] pairs").arg(where(path, lineNumber)));
            const CellIndex n{rc[0].toInt(), rc[1].toInt()};
            if (std::abs(n.row - c.row) > 1 || std::abs(n.col - c.col) > 1 || n == c.index())
                throw PatrolError(QStringLiteral("%1: street neighbour [%2, %3] is not one of the 8 cells adjacent to [%4, %5]")
                                      .arg(where(path, lineNumber))
                                      .arg(n.row)
                                      .arg(n.col)
                                      .arg(c.row)
                                      .arg(c.col));
            c.streetNeighbours.push_back(n);
        }
        if (c.node != static_cast<int>(cells.size()))
            throw PatrolError(QStringLiteral("%1: node ids must be contiguous from 0 in file order: expected node %2, found %3")
                                  .arg(where(path, lineNumber))
                                  .arg(cells.size())
                                  .arg(c.node));
        cells.push_back(std::move(c));
    }
    if (file.error() != QFileDevice::NoError)
        throw PatrolError(QStringLiteral("%1: cannot read the cell table: %2").arg(path, file.errorString()));
    if (headerCount && *headerCount != static_cast<long long>(cells.size()))
        throw PatrolError(QStringLiteral("%1: the header's field \"count\" says %2 cells but the file holds %3 (cut short or edited?)")
                              .arg(path)
                              .arg(*headerCount)
                              .arg(cells.size()));
    if (headerCount && bodyHash.result().toHex() != headerSha)
        throw PatrolError(QStringLiteral("%1: the cell lines do not match the header's field \"sha256\" (damaged or edited?)").arg(path));
    if (cells.empty())
        throw PatrolError(QStringLiteral("%1: the cell table holds no cells").arg(path));
    CellTable table(std::move(cells));
    if (table.m_nodeByIndex.size() != table.m_cells.size())
        throw PatrolError(QStringLiteral("%1: two lines name the same [row, col] cell").arg(path));
    if (notes) {
        if (!headerCount)
            *notes << QStringLiteral("%1: no header with the cell count and checksum (written by an older version); read without that check").arg(path);
        const auto &all = table.m_cells;
        if (std::none_of(all.begin(), all.end(), [](const GridCell &c) { return c.est > 0; }))
            *notes << QStringLiteral("%1: warning: every cell's \"est\" (sigma) is 0, so every route earns the same reward").arg(path);
        if (std::none_of(all.begin(), all.end(), [](const GridCell &c) { return c.walkable; }))
            *notes << QStringLiteral("%1: warning: no cell is walkable").arg(path);
    }
    return table;
}

} // namespace patrol
