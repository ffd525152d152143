#include "SweepListModel.h"

#include "PatrolError.h"
#include "sweep/SweepFolder.h"

#include <QDir>
#include <QFileInfo>
#include <QLocale>

namespace patrol::studio {

namespace {

QString sweepStateText(SweepRunState state)
{
    switch (state) {
    case SweepRunState::Done:
        return SweepListModel::tr("done");
    case SweepRunState::Running:
        return SweepListModel::tr("running");
    case SweepRunState::Partial:
        return SweepListModel::tr("partial");
    case SweepRunState::Failed:
        return SweepListModel::tr("failed");
    case SweepRunState::Missing:
        return SweepListModel::tr("missing");
    }
    return {};
}

} // namespace

SweepListModel::SweepListModel(QObject *parent)
    : QAbstractItemModel(parent)
{
}

// A sweep's row has internal id 0; a run's row the id 1 + its sweep's row.
QModelIndex SweepListModel::index(int row, int column, const QModelIndex &parent) const
{
    if (column < 0 || column >= ColumnCount || row < 0)
        return {};
    if (!parent.isValid())
        return row < static_cast<int>(m_rows.size()) ? createIndex(row, column, quintptr(0)) : QModelIndex();
    if (!isSweep(parent) || row >= static_cast<int>(m_rows[static_cast<size_t>(parent.row())].runs.size()))
        return {};
    return createIndex(row, column, quintptr(parent.row() + 1));
}

QModelIndex SweepListModel::parent(const QModelIndex &child) const
{
    if (!child.isValid() || child.internalId() == 0)
        return {};
    return createIndex(static_cast<int>(child.internalId() - 1), 0, quintptr(0));
}

int SweepListModel::rowCount(const QModelIndex &parent) const
{
    if (!parent.isValid())
        return static_cast<int>(m_rows.size());
    if (isSweep(parent) && parent.column() == 0)
        return static_cast<int>(m_rows[static_cast<size_t>(parent.row())].runs.size());
    return 0;
}

int SweepListModel::columnCount(const QModelIndex &) const
{
    return ColumnCount;
}

QVariant SweepListModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return QAbstractItemModel::headerData(section, orientation, role);
    switch (section) {
    case Name:
        return tr("Sweep / run");
    case Configuration:
        return tr("Configuration");
    case Seed:
        return tr("Seed");
    case Status:
        return tr("Status");
    case EnvSteps:
        return tr("Env steps");
    case BestW3:
        return tr("Best W3");
    default:
        return {};
    }
}

QVariant SweepListModel::data(const QModelIndex &index, int role) const
{
    if (!index.isValid())
        return {};
    if (isSweep(index))
        return sweepData(index.row(), index.column(), role);
    const SweepRow &sweep = m_rows[static_cast<size_t>(index.internalId() - 1)];
    return runData(sweep.runs[static_cast<size_t>(index.row())], index.column(), role);
}

QVariant SweepListModel::sweepData(int row, int column, int role) const
{
    const SweepRow &sweep = m_rows[static_cast<size_t>(row)];
    const QString dir = m_sweeps.value(row);
    if (role == Qt::ToolTipRole)
        return sweep.error.isEmpty() ? QDir::toNativeSeparators(dir) : sweep.error;
    if (role != Qt::DisplayRole && role != ValueRole)
        return {};
    switch (column) {
    case Name:
        return QFileInfo(dir).fileName();
    case Configuration:
        if (!sweep.error.isEmpty())
            return {};
        return role == ValueRole ? QVariant(static_cast<int>(sweep.runs.size())) : QVariant(tr("%n run(s)", nullptr, static_cast<int>(sweep.runs.size())));
    case Status: {
        if (!sweep.error.isEmpty())
            return role == ValueRole ? QVariant(QStringLiteral("unreadable")) : QVariant(tr("unreadable"));
        QStringList parts;
        for (SweepRunState state : {SweepRunState::Done, SweepRunState::Running, SweepRunState::Partial, SweepRunState::Failed, SweepRunState::Missing})
            if (const int n = count(row, state))
                parts << (role == ValueRole ? QStringLiteral("%1 %2").arg(n).arg(toString(state)) : tr("%1 %2").arg(n).arg(sweepStateText(state)));
        return parts.join(QStringLiteral(", "));
    }
    default:
        return {};
    }
}

QVariant SweepListModel::runData(const RunRow &run, int column, int role) const
{
    if (role == Qt::ToolTipRole) {
        QString tip = QDir::toNativeSeparators(run.dir);
        if (!run.status.message.isEmpty())
            tip += QLatin1Char('\n') + run.status.message;
        return tip;
    }
    if (role == Qt::TextAlignmentRole)
        return column == Seed || column == EnvSteps || column == BestW3 ? QVariant(Qt::AlignRight | Qt::AlignVCenter) : QVariant();
    if (role != Qt::DisplayRole && role != ValueRole)
        return {};
    const bool value = role == ValueRole;
    switch (column) {
    case Name:
        return QFileInfo(run.dir).fileName();
    case Configuration:
        return run.configuration;
    case Seed:
        return value ? QVariant(run.seed) : QVariant(QString::number(static_cast<qint64>(run.seed)));
    case Status:
        return value ? QVariant(toString(run.status.state)) : QVariant(sweepStateText(run.status.state));
    case EnvSteps:
        if (!run.summary)
            return {};
        return value ? QVariant(run.summary->envSteps)
                     : QVariant(tr("%1 of %2").arg(QLocale().toString(run.summary->envSteps), QLocale().toString(run.summary->learn.totalEnvSteps)));
    case BestW3:
        if (!run.summary || !run.summary->bestW3)
            return value ? QVariant() : QVariant(run.summary ? tr("n/a") : QString());
        return value ? QVariant(*run.summary->bestW3) : QVariant(QString::number(*run.summary->bestW3, 'f', 3));
    default:
        return {};
    }
}

SweepListModel::SweepRow SweepListModel::readSweep(const QString &dir)
{
    SweepRow row;
    try {
        const SweepFolder sweep(dir);
        const std::vector<SweepRunStatus> statuses = sweep.statuses();
        for (const SweepEntry &entry : sweep.entries()) {
            RunRow run;
            run.index = entry.index;
            run.dir = sweep.runDir(entry.index);
            run.configuration = sweep.spec().configLabel(entry.parameters);
            run.seed = entry.parameters.value(QStringLiteral("seed")).toDouble(1.0);
            run.status = statuses[static_cast<size_t>(entry.index)];
            if (run.status.state != SweepRunState::Missing) {
                try {
                    run.summary = RunSummary::read(run.dir, run.status.state == SweepRunState::Running);
                } catch (const PatrolError &) {
                    // Not yet written (a run starting now): its state says enough.
                }
            }
            row.runs.push_back(std::move(run));
        }
    } catch (const PatrolError &e) {
        row.error = e.message();
        row.runs.clear();
    }
    return row;
}

void SweepListModel::setSweeps(const QStringList &sweepDirs)
{
    m_sweeps = sweepDirs;
    refresh();
}

void SweepListModel::refresh()
{
    beginResetModel();
    m_rows.clear();
    for (const QString &dir : m_sweeps)
        m_rows.push_back(readSweep(dir));
    endResetModel();
}

int SweepListModel::rowOf(const QString &sweepDir) const
{
    const QString wanted = QFileInfo(sweepDir).absoluteFilePath();
    for (int k = 0; k < m_sweeps.size(); ++k)
        if (QFileInfo(m_sweeps[k]).absoluteFilePath() == wanted)
            return k;
    return -1;
}

QString SweepListModel::sweepDir(const QModelIndex &index) const
{
    if (!index.isValid())
        return {};
    return m_sweeps.value(isSweep(index) ? index.row() : static_cast<int>(index.internalId() - 1));
}

QString SweepListModel::runDir(const QModelIndex &index) const
{
    if (!index.isValid() || isSweep(index))
        return {};
    return m_rows[static_cast<size_t>(index.internalId() - 1)].runs[static_cast<size_t>(index.row())].dir;
}

int SweepListModel::count(int sweepRow, SweepRunState state) const
{
    int n = 0;
    for (const RunRow &run : m_rows[static_cast<size_t>(sweepRow)].runs)
        n += run.status.state == state ? 1 : 0;
    return n;
}

} // namespace patrol::studio
