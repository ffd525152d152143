#include "SweepMerge.h"

#include "CellTable.h"
#include "Feedback.h"
#include "PatrolError.h"
#include "SafeWrite.h"
#include "SweepFolder.h"
#include "env/EvaluationRunner.h"
#include "env/PatrolGraph.h"
#include "eval/PolicyChoice.h"
#include "learn/RunFolder.h"
#include "learn/TrainerArguments.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSet>

namespace patrol {

namespace {

// The paper's columns come from the comparison row; these keys are shown there already.
const QStringList kMergePaperKeys{QStringLiteral("algo"), QStringLiteral("los"), QStringLiteral("init"), QStringLiteral("agents"), QStringLiteral("seed")};

QString mergeFixed(double v, int decimals)
{
    return QString::number(v, 'f', decimals);
}

int mergeDecimalsOf(int column)
{
    return column == ComparisonTable::kColumns - 1 ? 2 : 3;
}

QString mergeCellText(const std::optional<Spread> &s, int column, const QString &plusMinus)
{
    if (!s)
        return QStringLiteral("n/a");
    const int d = mergeDecimalsOf(column);
    return QStringLiteral("%1 %2 %3 [%4, %5]").arg(mergeFixed(s->mean, d), plusMinus, mergeFixed(s->sd, d), mergeFixed(s->min, d), mergeFixed(s->max, d));
}

QString mergeCsvField(const QString &s)
{
    if (!s.contains(QLatin1Char(',')) && !s.contains(QLatin1Char('"')) && !s.contains(QLatin1Char('\n')))
        return s;
    return QLatin1Char('"') + QString(s).replace(QLatin1Char('"'), QStringLiteral("\"\"")) + QLatin1Char('"');
}

QString mergeLatexEscape(QString s)
{
    s.replace(QLatin1Char('\\'), QStringLiteral("\\textbackslash{}"));
    for (const char *c : {"&", "%", "$", "#", "_", "{", "}"})
        s.replace(QLatin1String(c), QLatin1Char('\\') + QLatin1String(c));
    return s;
}

} // namespace

QJsonObject SweepAggregateRow::toJson() const
{
    QJsonObject o{{QStringLiteral("config"), config},       {QStringLiteral("method"), method}, {QStringLiteral("los_label"), losLabel},
                  {QStringLiteral("init"), init},           {QStringLiteral("agents"), agents}};
    QJsonArray r, s;
    for (int i : runs)
        r.append(i);
    for (double v : seeds)
        s.append(v);
    o.insert(QStringLiteral("runs"), r);
    o.insert(QStringLiteral("seeds"), s);
    for (int c = 0; c < ComparisonTable::kColumns; ++c)
        o.insert(ComparisonTable::columnName(c), columns[static_cast<size_t>(c)] ? QJsonValue(columns[static_cast<size_t>(c)]->toJson()) : QJsonValue());
    return o;
}

SweepMerge SweepMerge::evaluate(const SweepFolder &sweep, Feedback *feedback)
{
    const SweepSpec &spec = sweep.spec();
    const CellTable cells = CellTable::readJsonl(spec.cellsPath);
    std::vector<SweepRunRow> runs;
    QList<int> missing;
    const int total = static_cast<int>(sweep.entries().size());
    for (const SweepEntry &entry : sweep.entries()) {
        if (feedback && feedback->isCanceled())
            throw PatrolError(QStringLiteral("%1: merge canceled").arg(sweep.path()));
        if (!sweep.isDone(entry.index)) {
            missing << entry.index;
            continue;
        }
        QStringList args = entry.trainArguments(spec.set);
        args << QStringLiteral("--cells") << spec.cellsPath;
        const TrainerSettings settings = trainerSettingsFromArguments(args, false);
        const QString dir = sweep.runDir(entry.index);
        const RunFolder folder(dir);
        const bool best = QFileInfo::exists(folder.bestCheckpointPath());
        const PatrolGraph graph(cells, settings.scenario.skipEdgesTowardNodeZero);
        PolicyChoice choice = PolicyChoice::resolve(PolicySpec::trained(dir, best ? RunCheckpoint::Best : RunCheckpoint::Latest), settings.scenario, graph);
        const EvaluationRequest request = choice.evaluationRequest(spec.evaluateSeed, spec.evaluateEpisodes);
        const EvaluationResult result = EvaluationRunner::run(graph, request, *choice.policy);
        SweepRunRow row;
        row.index = entry.index;
        row.parameters = entry.parameters;
        row.checkpoint = best ? QStringLiteral("best.pt") : QStringLiteral("checkpoint.pt");
        row.row = ComparisonRow::fromEvaluation(choice.method, choice.losLabel, result);
        runs.push_back(std::move(row));
        if (feedback)
            feedback->setProgress(100.0 * (entry.index + 1) / total);
    }
    if (runs.empty())
        throw PatrolError(QStringLiteral("%1: no run is done yet (patrol sweep status)").arg(sweep.path()));
    QStringList extra;
    for (const QString &key : spec.varyingKeys())
        if (!kMergePaperKeys.contains(key))
            extra << key;
    SweepMerge merge = fromRuns(std::move(runs), extra);
    merge.m_missing = missing;
    merge.m_episodes = spec.evaluateEpisodes;
    merge.m_seed = static_cast<double>(spec.evaluateSeed);
    return merge;
}

SweepMerge SweepMerge::fromRuns(std::vector<SweepRunRow> runs, const QStringList &extraKeys)
{
    SweepMerge merge;
    merge.m_extraKeys = extraKeys;
    QList<QByteArray> order;
    QHash<QByteArray, std::vector<const SweepRunRow *>> groups;
    merge.m_runs = std::move(runs);
    for (const SweepRunRow &run : merge.m_runs) {
        const QByteArray key = SweepEntry::configKey(run.parameters);
        if (!groups.contains(key))
            order << key;
        groups[key].push_back(&run);
    }
    for (const QByteArray &key : order) {
        const auto &members = groups[key];
        SweepAggregateRow row;
        row.config = QJsonDocument::fromJson(key).object();
        const ComparisonRow &first = members.front()->row;
        row.method = first.method;
        row.losLabel = first.losLabel;
        row.init = first.init;
        row.agents = first.agents;
        for (int c = 0; c < ComparisonTable::kColumns; ++c) {
            std::vector<double> values;
            for (const SweepRunRow *m : members)
                if (const auto v = ComparisonTable::printedValue(m->row, c))
                    values.push_back(*v);
            if (!values.empty())
                row.columns[static_cast<size_t>(c)] = Spread::of(values);
        }
        for (const SweepRunRow *m : members) {
            row.runs << m->index;
            row.seeds << m->parameters.value(QStringLiteral("seed")).toDouble(1.0);
        }
        merge.m_rows.push_back(std::move(row));
    }
    return merge;
}

bool SweepMerge::showsMethod() const
{
    QSet<QString> methods;
    for (const SweepAggregateRow &row : m_rows)
        methods.insert(row.method);
    return methods.size() > 1;
}

QStringList SweepMerge::configHeader(bool latex) const
{
    QStringList header;
    if (showsMethod())
        header << QStringLiteral("Method");
    header << QStringLiteral("LoS") << QStringLiteral("Init") << QStringLiteral("N");
    for (const QString &key : m_extraKeys)
        header << (latex ? mergeLatexEscape(key) : key);
    header << QStringLiteral("Seeds");
    return header;
}

QStringList SweepMerge::configCells(const SweepAggregateRow &row, bool latex) const
{
    const auto text = [latex](const QString &s) { return latex ? mergeLatexEscape(s) : s; };
    QStringList cells;
    if (showsMethod())
        cells << text(row.method);
    cells << text(row.losLabel) << text(row.init) << QString::number(row.agents);
    for (const QString &key : m_extraKeys)
        cells << text(SweepEntry::valueText(row.config.value(key)));
    cells << QString::number(row.seeds.size());
    return cells;
}

QString SweepMerge::toCsv() const
{
    QStringList header{QStringLiteral("Method"), QStringLiteral("LoS"), QStringLiteral("Init"), QStringLiteral("N")};
    header << m_extraKeys << QStringLiteral("Seeds");
    for (int c = 0; c < ComparisonTable::kColumns; ++c)
        for (const char *stat : {"mean", "sd", "min", "max"})
            header << ComparisonTable::columnName(c) + QLatin1Char('_') + QLatin1String(stat);
    QString text = header.join(QLatin1Char(',')) + QLatin1Char('\n');
    for (const SweepAggregateRow &row : m_rows) {
        QStringList cells{mergeCsvField(row.method), mergeCsvField(row.losLabel), mergeCsvField(row.init), QString::number(row.agents)};
        for (const QString &key : m_extraKeys)
            cells << mergeCsvField(SweepEntry::valueText(row.config.value(key)));
        cells << QString::number(row.seeds.size());
        for (int c = 0; c < ComparisonTable::kColumns; ++c) {
            const auto &s = row.columns[static_cast<size_t>(c)];
            const int d = mergeDecimalsOf(c);
            if (s)
                cells << mergeFixed(s->mean, d + 1) << mergeFixed(s->sd, d + 1) << mergeFixed(s->min, d) << mergeFixed(s->max, d);
            else
                cells << QString() << QString() << QString() << QString();
        }
        text += cells.join(QLatin1Char(',')) + QLatin1Char('\n');
    }
    return text;
}

QStringList SweepMerge::tableHeader() const
{
    QStringList header = configHeader(false);
    for (int c = 0; c < ComparisonTable::kColumns; ++c)
        header << ComparisonTable::columnName(c);
    return header;
}

QStringList SweepMerge::tableCells(const SweepAggregateRow &row) const
{
    QStringList cells = configCells(row, false);
    for (int c = 0; c < ComparisonTable::kColumns; ++c)
        cells << mergeCellText(row.columns[static_cast<size_t>(c)], c, QStringLiteral("±"));
    return cells;
}

QString SweepMerge::toMarkdown() const
{
    const QStringList header = tableHeader();
    QString text = QStringLiteral("| ") + header.join(QStringLiteral(" | ")) + QStringLiteral(" |\n|");
    for (qsizetype c = 0; c < header.size(); ++c)
        text += QStringLiteral("---|");
    text += QLatin1Char('\n');
    for (const SweepAggregateRow &row : m_rows)
        text += QStringLiteral("| ") + tableCells(row).join(QStringLiteral(" | ")) + QStringLiteral(" |\n");
    text += QStringLiteral("\nmean ± sd [min, max] over the seeds; each seed's best checkpoint on %1 episodes of seed %2.\n")
                .arg(m_episodes)
                .arg(static_cast<qint64>(m_seed));
    return text;
}

QString SweepMerge::toLatex() const
{
    QStringList header = configHeader(true);
    const qsizetype configColumns = header.size();
    header << QStringLiteral("$W_{3}$") << QStringLiteral("$W_{5}$") << QStringLiteral("$W_{10}$") << QStringLiteral("$W_{20}$")
           << QStringLiteral("Entropy");
    QString text = QStringLiteral("\\begin{tabular}{%1rrrrr}\n\\hline\n").arg(QString(configColumns, QLatin1Char('l')));
    text += header.join(QStringLiteral(" & ")) + QStringLiteral(" \\\\\n\\hline\n");
    for (const SweepAggregateRow &row : m_rows) {
        QStringList cells = configCells(row, true);
        for (int c = 0; c < ComparisonTable::kColumns; ++c)
            cells << mergeCellText(row.columns[static_cast<size_t>(c)], c, QStringLiteral("$\\pm$"));
        text += cells.join(QStringLiteral(" & ")) + QStringLiteral(" \\\\\n");
    }
    text += QStringLiteral("\\hline\n\\end{tabular}\n");
    return text;
}

QJsonObject SweepMerge::toJson() const
{
    QJsonArray rows, runs, missing;
    for (const SweepAggregateRow &row : m_rows)
        rows.append(row.toJson());
    for (const SweepRunRow &run : m_runs) {
        QJsonObject o = run.row.toJson();
        o.insert(QStringLiteral("index"), run.index);
        o.insert(QStringLiteral("parameters"), run.parameters);
        o.insert(QStringLiteral("checkpoint"), run.checkpoint);
        runs.append(o);
    }
    for (int i : m_missing)
        missing.append(i);
    return QJsonObject{{QStringLiteral("rows"), rows},
                       {QStringLiteral("extra_keys"), QJsonArray::fromStringList(m_extraKeys)},
                       {QStringLiteral("runs"), runs},
                       {QStringLiteral("missing"), missing},
                       {QStringLiteral("evaluate"), QJsonObject{{QStringLiteral("episodes"), m_episodes}, {QStringLiteral("seed"), m_seed}}}};
}

SweepMerge SweepMerge::fromJson(const QJsonObject &object, const QString &source)
{
    const auto array = [&](const char *key) {
        const QJsonValue v = object.value(QLatin1String(key));
        if (!v.isArray())
            throw PatrolError(QStringLiteral("%1: \"%2\": expected a list").arg(source, QLatin1String(key)));
        return v.toArray();
    };
    std::vector<SweepRunRow> runs;
    const QJsonArray runList = array("runs");
    for (qsizetype k = 0; k < runList.size(); ++k) {
        const QJsonObject o = runList[k].toObject();
        if (!o.value(QStringLiteral("index")).isDouble() || !o.value(QStringLiteral("parameters")).isObject())
            throw PatrolError(QStringLiteral("%1: \"runs\"[%2]: expected an \"index\" and the run's \"parameters\"").arg(source).arg(k));
        SweepRunRow run;
        run.index = o.value(QStringLiteral("index")).toInt();
        run.parameters = o.value(QStringLiteral("parameters")).toObject();
        run.checkpoint = o.value(QStringLiteral("checkpoint")).toString();
        try {
            run.row = ComparisonRow::fromJson(o);
        } catch (const PatrolError &e) {
            throw PatrolError(QStringLiteral("%1: \"runs\"[%2]: %3").arg(source).arg(k).arg(e.message()));
        }
        runs.push_back(std::move(run));
    }
    QStringList extra;
    for (const QJsonValue &v : array("extra_keys"))
        extra << v.toString();
    SweepMerge merge = fromRuns(std::move(runs), extra);
    for (const QJsonValue &v : array("missing"))
        merge.m_missing << v.toInt();
    const QJsonObject evaluate = object.value(QStringLiteral("evaluate")).toObject();
    merge.m_episodes = evaluate.value(QStringLiteral("episodes")).toInt();
    merge.m_seed = evaluate.value(QStringLiteral("seed")).toDouble();
    return merge;
}

SweepMerge SweepMerge::read(const QString &mergedJsonPath)
{
    QFile file(mergedJsonPath);
    if (!file.open(QIODevice::ReadOnly))
        throw PatrolError(QStringLiteral("%1: cannot read the merged table: %2").arg(mergedJsonPath, file.errorString()));
    QJsonParseError error{};
    const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &error);
    if (error.error != QJsonParseError::NoError || !doc.isObject())
        throw PatrolError(QStringLiteral("%1: not a JSON object (expected patrol sweep merge's merged.json)").arg(mergedJsonPath));
    return fromJson(doc.object(), mergedJsonPath);
}

void SweepMerge::write(const QString &dir) const
{
    const auto put = [&](const char *name, const QByteArray &bytes) {
        const QString path = QDir(dir).filePath(QLatin1String(name));
        writeFileAtomically(path, bytes, QStringLiteral("%1: cannot write").arg(path));
    };
    put("merged.csv", toCsv().toUtf8());
    put("merged.md", toMarkdown().toUtf8());
    put("merged.tex", toLatex().toUtf8());
    put("merged.json", QJsonDocument(toJson()).toJson(QJsonDocument::Indented));
}

} // namespace patrol
