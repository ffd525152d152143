#include "ComparisonTable.h"

#include "PatrolError.h"
#include "SafeWrite.h"
#include "env/EvaluationRunner.h"

#include <QFileInfo>
#include <QJsonArray>
#include <QSaveFile>
#include <QSet>

#include <algorithm>

namespace patrol {

namespace {

QString fixed(double v, int decimals)
{
    return QString::number(v, 'f', decimals);
}

QString latexEscape(QString s)
{
    s.replace(QLatin1Char('\\'), QStringLiteral("\\textbackslash{}"));
    for (const char *c : {"&", "%", "$", "#", "_", "{", "}"})
        s.replace(QLatin1String(c), QLatin1String("\\") + QLatin1String(c));
    s.replace(QLatin1Char('~'), QStringLiteral("\\textasciitilde{}"));
    s.replace(QLatin1Char('^'), QStringLiteral("\\textasciicircum{}"));
    return s;
}

QString csvField(const QString &s)
{
    if (!s.contains(QLatin1Char(',')) && !s.contains(QLatin1Char('"')) && !s.contains(QLatin1Char('\n')))
        return s;
    QString q = s;
    q.replace(QLatin1Char('"'), QStringLiteral("\"\""));
    return QLatin1Char('"') + q + QLatin1Char('"');
}

} // namespace

ComparisonRow ComparisonRow::fromEvaluation(const QString &method, const QString &losLabel, const EvaluationResult &result)
{
    ComparisonRow row;
    row.method = method;
    row.losLabel = losLabel;
    row.init = startModeName(result.scenario.start);
    row.agents = result.scenario.agents;
    row.episodes = result.coverage.episodes;
    for (size_t k = 0; k < CoverageMetrics::kPsi.size(); ++k) {
        if (const PsiCoverage *p = result.coverage.find(CoverageMetrics::kPsi[k])) {
            row.w[k] = p->w;
            row.spread[k] = p->perEpisode;
        }
    }
    row.entropy = result.coverage.entropyPaper;
    return row;
}

QJsonObject ComparisonRow::toJson() const
{
    QJsonObject o;
    o.insert(QStringLiteral("method"), method);
    o.insert(QStringLiteral("los_label"), losLabel);
    o.insert(QStringLiteral("init"), init);
    o.insert(QStringLiteral("agents"), agents);
    o.insert(QStringLiteral("episodes"), episodes);
    QJsonObject ws, spreads;
    for (size_t k = 0; k < CoverageMetrics::kPsi.size(); ++k) {
        const QString key = QString::number(CoverageMetrics::kPsi[k]);
        ws.insert(key, w[k] ? QJsonValue(*w[k]) : QJsonValue(QJsonValue::Null));
        spreads.insert(key, spread[k] ? QJsonValue(spread[k]->toJson()) : QJsonValue(QJsonValue::Null));
    }
    o.insert(QStringLiteral("W"), ws);
    o.insert(QStringLiteral("spread"), spreads);
    o.insert(QStringLiteral("entropy"), entropy);
    return o;
}

ComparisonRow ComparisonRow::fromJson(const QJsonObject &o)
{
    const auto fail = [](const QString &key) {
        return PatrolError(QStringLiteral("comparison table: row key \"%1\" is missing or has the wrong type").arg(key));
    };
    ComparisonRow row;
    for (const char *key : {"method", "los_label", "init"})
        if (!o.value(QLatin1String(key)).isString())
            throw fail(QLatin1String(key));
    row.method = o.value(QStringLiteral("method")).toString();
    row.losLabel = o.value(QStringLiteral("los_label")).toString();
    row.init = o.value(QStringLiteral("init")).toString();
    if (!o.value(QStringLiteral("agents")).isDouble())
        throw fail(QStringLiteral("agents"));
    row.agents = o.value(QStringLiteral("agents")).toInt();
    row.episodes = o.value(QStringLiteral("episodes")).toInt();
    if (!o.value(QStringLiteral("entropy")).isDouble())
        throw fail(QStringLiteral("entropy"));
    row.entropy = o.value(QStringLiteral("entropy")).toDouble();
    const QJsonObject ws = o.value(QStringLiteral("W")).toObject();
    const QJsonObject spreads = o.value(QStringLiteral("spread")).toObject();
    for (size_t k = 0; k < CoverageMetrics::kPsi.size(); ++k) {
        const QString key = QString::number(CoverageMetrics::kPsi[k]);
        const QJsonValue w = ws.value(key);
        if (w.isDouble())
            row.w[k] = w.toDouble();
        else if (!w.isNull() && !w.isUndefined())
            throw fail(QStringLiteral("W.%1").arg(key));
        const QJsonValue s = spreads.value(key);
        if (s.isObject()) {
            const QJsonObject so = s.toObject();
            row.spread[k] = Spread{so.value(QStringLiteral("mean")).toDouble(), so.value(QStringLiteral("sd")).toDouble(),
                                   so.value(QStringLiteral("min")).toDouble(), so.value(QStringLiteral("max")).toDouble()};
        } else if (!s.isNull() && !s.isUndefined()) {
            throw fail(QStringLiteral("spread.%1").arg(key));
        }
    }
    return row;
}

void ComparisonTable::sortPaperOrder()
{
    const auto isGreedy = [](const ComparisonRow &r) { return r.method.compare(QLatin1String("Greedy"), Qt::CaseInsensitive) == 0; };
    const auto initRank = [](const QString &init) {
        if (init == QLatin1String("random"))
            return 0;
        if (init == QLatin1String("best"))
            return 1;
        return init == QLatin1String("hybrid") ? 2 : 3;
    };
    std::stable_sort(m_rows.begin(), m_rows.end(), [&](const ComparisonRow &a, const ComparisonRow &b) {
        if (isGreedy(a) != isGreedy(b))
            return isGreedy(a);
        if (a.method != b.method)
            return a.method < b.method;
        bool okA = false, okB = false;
        const int losA = a.losLabel.toInt(&okA), losB = b.losLabel.toInt(&okB);
        if (okA && okB && losA != losB)
            return losA < losB;
        if (okA != okB)
            return okA; // numeric labels before others
        if (!okA && a.losLabel != b.losLabel)
            return a.losLabel < b.losLabel;
        if (initRank(a.init) != initRank(b.init))
            return initRank(a.init) < initRank(b.init);
        return a.agents < b.agents;
    });
}

QString ComparisonTable::columnName(int column)
{
    static const char *names[kColumns] = {"W3", "W5", "W10", "W20", "Entropy"};
    return QLatin1String(names[std::clamp(column, 0, kColumns - 1)]);
}

std::optional<double> ComparisonTable::printedValue(const ComparisonRow &row, int column)
{
    if (column == 4)
        return CoverageMetrics::roundTo(row.entropy, 2);
    if (column < 0 || column > 3 || !row.w[column])
        return std::nullopt;
    return CoverageMetrics::roundTo(*row.w[column], 3);
}

std::vector<int> ComparisonTable::bestRows(int column) const
{
    std::optional<double> best, worst;
    for (const ComparisonRow &row : m_rows) {
        const auto v = printedValue(row, column);
        if (v && (!best || *v > *best))
            best = v;
        if (v && (!worst || *v < *worst))
            worst = v;
    }
    std::vector<int> rows;
    if (!best || *best == *worst)
        return rows;
    for (size_t r = 0; r < m_rows.size(); ++r) {
        const auto v = printedValue(m_rows[r], column);
        if (v && *v == *best)
            rows.push_back(static_cast<int>(r));
    }
    return rows;
}

bool ComparisonTable::isBest(int row, int column) const
{
    const std::vector<int> best = bestRows(column);
    return std::find(best.begin(), best.end(), row) != best.end();
}

QString ComparisonTable::spreadText(int row, int column) const
{
    if (row < 0 || row >= static_cast<int>(m_rows.size()) || column < 0 || column > 3)
        return QString();
    const ComparisonRow &r = m_rows[row];
    if (!r.spread[column])
        return r.w[column] ? QString() : QStringLiteral("n/a: Top_%1 is empty").arg(CoverageMetrics::kPsi[column]);
    const Spread &s = *r.spread[column];
    return QStringLiteral("mean %1, sd %2, min %3, max %4 over %5 episode%6")
        .arg(fixed(s.mean, 3), fixed(s.sd, 3), fixed(s.min, 3), fixed(s.max, 3))
        .arg(r.episodes)
        .arg(r.episodes == 1 ? QString() : QStringLiteral("s"));
}

bool ComparisonTable::showsMethodColumn() const
{
    QSet<QString> learned;
    for (const ComparisonRow &row : m_rows)
        if (row.method.compare(QLatin1String("Greedy"), Qt::CaseInsensitive) != 0)
            learned.insert(row.method);
    return learned.size() > 1;
}

QString ComparisonTable::cellText(int row, int column) const
{
    const auto v = printedValue(m_rows[row], column);
    if (!v)
        return QStringLiteral("n/a");
    return fixed(*v, column == 4 ? 2 : 3);
}

QString ComparisonTable::toCsv() const
{
    QStringList header{QStringLiteral("Method"), QStringLiteral("LoS"), QStringLiteral("Init"), QStringLiteral("N"), QStringLiteral("Episodes")};
    for (int c = 0; c < kColumns; ++c)
        header << columnName(c);
    for (int c = 0; c < 4; ++c)
        for (const char *stat : {"mean", "sd", "min", "max"})
            header << columnName(c) + QLatin1Char('_') + QLatin1String(stat);
    QString text = header.join(QLatin1Char(',')) + QLatin1Char('\n');
    for (int r = 0; r < static_cast<int>(m_rows.size()); ++r) {
        const ComparisonRow &row = m_rows[r];
        QStringList cells{csvField(row.method), csvField(row.losLabel), csvField(row.init), QString::number(row.agents), QString::number(row.episodes)};
        for (int c = 0; c < kColumns; ++c)
            cells << cellText(r, c);
        for (int c = 0; c < 4; ++c) {
            if (row.spread[c])
                cells << fixed(row.spread[c]->mean, 3) << fixed(row.spread[c]->sd, 3) << fixed(row.spread[c]->min, 3) << fixed(row.spread[c]->max, 3);
            else
                cells << QString() << QString() << QString() << QString();
        }
        text += cells.join(QLatin1Char(',')) + QLatin1Char('\n');
    }
    return text;
}

QString ComparisonTable::toMarkdown() const
{
    const bool method = showsMethodColumn();
    QStringList header;
    if (method)
        header << QStringLiteral("Method");
    header << QStringLiteral("LoS") << QStringLiteral("Init") << QStringLiteral("N");
    for (int c = 0; c < kColumns; ++c)
        header << columnName(c);
    QString text = QStringLiteral("| ") + header.join(QStringLiteral(" | ")) + QStringLiteral(" |\n|");
    for (qsizetype c = 0; c < header.size(); ++c)
        text += QStringLiteral("---|");
    text += QLatin1Char('\n');
    for (int r = 0; r < static_cast<int>(m_rows.size()); ++r) {
        const ComparisonRow &row = m_rows[r];
        QStringList cells;
        if (method)
            cells << row.method;
        cells << row.losLabel << row.init << QString::number(row.agents);
        for (int c = 0; c < kColumns; ++c)
            cells << (isBest(r, c) ? QStringLiteral("**%1**").arg(cellText(r, c)) : cellText(r, c));
        text += QStringLiteral("| ") + cells.join(QStringLiteral(" | ")) + QStringLiteral(" |\n");
    }
    return text;
}

QString ComparisonTable::toLatex() const
{
    const bool method = showsMethodColumn();
    QStringList header;
    if (method)
        header << QStringLiteral("Method");
    header << QStringLiteral("LoS") << QStringLiteral("Init") << QStringLiteral("N") << QStringLiteral("$W_{3}$") << QStringLiteral("$W_{5}$")
           << QStringLiteral("$W_{10}$") << QStringLiteral("$W_{20}$") << QStringLiteral("Entropy");
    QString text = QStringLiteral("\\begin{tabular}{%1llrrrrrr}\n\\hline\n").arg(method ? QStringLiteral("l") : QString());
    text += header.join(QStringLiteral(" & ")) + QStringLiteral(" \\\\\n\\hline\n");
    for (int r = 0; r < static_cast<int>(m_rows.size()); ++r) {
        const ComparisonRow &row = m_rows[r];
        QStringList cells;
        if (method)
            cells << latexEscape(row.method);
        cells << latexEscape(row.losLabel) << latexEscape(row.init) << QString::number(row.agents);
        for (int c = 0; c < kColumns; ++c)
            cells << (isBest(r, c) ? QStringLiteral("\\textbf{%1}").arg(cellText(r, c)) : cellText(r, c));
        text += cells.join(QStringLiteral(" & ")) + QStringLiteral(" \\\\\n");
    }
    text += QStringLiteral("\\hline\n\\end{tabular}\n");
    return text;
}

QString ComparisonTable::text(Format format) const
{
    switch (format) {
    case Format::Csv: return toCsv();
    case Format::Markdown: return toMarkdown();
    case Format::Latex: return toLatex();
    }
    return QString();
}

QJsonObject ComparisonTable::toJson() const
{
    QJsonArray rows;
    for (const ComparisonRow &row : m_rows)
        rows.append(row.toJson());
    QJsonObject best;
    for (int c = 0; c < kColumns; ++c) {
        QJsonArray indices;
        for (int r : bestRows(c))
            indices.append(r);
        best.insert(columnName(c), indices);
    }
    return QJsonObject{{QStringLiteral("rows"), rows}, {QStringLiteral("best_rows"), best}};
}

ComparisonTable ComparisonTable::fromJson(const QJsonObject &object)
{
    if (!object.value(QStringLiteral("rows")).isArray())
        throw PatrolError(QStringLiteral("comparison table: expected a \"rows\" list"));
    ComparisonTable table;
    for (const QJsonValue &v : object.value(QStringLiteral("rows")).toArray()) {
        if (!v.isObject())
            throw PatrolError(QStringLiteral("comparison table: every row must be an object"));
        table.addRow(ComparisonRow::fromJson(v.toObject()));
    }
    return table;
}

ComparisonTable::Format ComparisonTable::formatForPath(const QString &path)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == QLatin1String("csv"))
        return Format::Csv;
    if (suffix == QLatin1String("md") || suffix == QLatin1String("markdown"))
        return Format::Markdown;
    if (suffix == QLatin1String("tex"))
        return Format::Latex;
    throw PatrolError(QStringLiteral("%1: unknown table format \"%2\": expected .csv, .md or .tex").arg(path, suffix));
}

void ComparisonTable::write(const QString &path, Format format) const
{
    writeFileAtomically(path, text(format).toUtf8(), QStringLiteral("%1: cannot write the comparison table").arg(path));
}

} // namespace patrol
