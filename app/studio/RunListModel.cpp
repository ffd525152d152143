#include "RunListModel.h"

#include "PatrolError.h"

#include <QDir>
#include <QFileInfo>
#include <QLocale>

namespace patrol::studio {

RunListModel::RunListModel(QObject *parent)
    : QAbstractTableModel(parent)
{
}

int RunListModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(m_rows.size());
}

int RunListModel::columnCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QString RunListModel::statusText(RunStatus status)
{
    switch (status) {
    case RunStatus::Running:
        return tr("running");
    case RunStatus::Finished:
        return tr("finished");
    case RunStatus::Canceled:
        return tr("canceled");
    case RunStatus::Interrupted:
        return tr("interrupted");
    case RunStatus::Failed:
        return tr("failed");
    }
    return {};
}

QString RunListModel::durationText(double seconds)
{
    const qint64 s = qRound64(seconds);
    if (s < 60)
        return tr("%1 s").arg(s);
    if (s < 3600)
        return tr("%1 min %2 s").arg(s / 60).arg(s % 60, 2, 10, QLatin1Char('0'));
    return tr("%1 h %2 min").arg(s / 3600).arg((s % 3600) / 60, 2, 10, QLatin1Char('0'));
}

QVariant RunListModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return QAbstractTableModel::headerData(section, orientation, role);
    switch (section) {
    case Name:
        return tr("Run");
    case Zone:
        return tr("Zone");
    case Algorithm:
        return tr("Algorithm");
    case Preset:
        return tr("Preset");
    case Agents:
        return tr("N");
    case LineOfSight:
        return tr("L");
    case Start:
        return tr("Start");
    case Seed:
        return tr("Seed");
    case Status:
        return tr("Status");
    case EnvSteps:
        return tr("Env steps");
    case BestW3:
        return tr("Best W3");
    case Duration:
        return tr("Duration");
    default:
        return {};
    }
}

QVariant RunListModel::data(const QModelIndex &index, int role) const
{
    if (!index.isValid() || index.row() >= rowCount())
        return {};
    const Row &row = m_rows[static_cast<size_t>(index.row())];
    const QString dir = m_runs.value(index.row());
    if (!row.summary) {
        if (role == Qt::ToolTipRole)
            return row.error;
        if (role == Qt::DisplayRole || role == ValueRole) {
            if (index.column() == Name)
                return QFileInfo(dir).fileName();
            if (index.column() == Status && row.live)
                return role == ValueRole ? QVariant(QStringLiteral("starting")) : QVariant(tr("starting"));
            if (index.column() == Status)
                return role == ValueRole ? QVariant(QStringLiteral("unreadable")) : QVariant(tr("unreadable"));
        }
        return {};
    }
    const RunSummary &r = *row.summary;
    if (role == Qt::ToolTipRole) {
        QString tip = QDir::toNativeSeparators(r.runDir);
        if (!r.message.isEmpty())
            tip += QLatin1Char('\n') + r.message;
        if (r.greedyW3)
            tip += QLatin1Char('\n') + tr("greedy W3 %1").arg(*r.greedyW3, 0, 'f', 3);
        return tip;
    }
    if (role == Qt::TextAlignmentRole)
        return index.column() >= Agents && index.column() != Start && index.column() != Status ? QVariant(Qt::AlignRight | Qt::AlignVCenter) : QVariant();
    if (role != Qt::DisplayRole && role != ValueRole)
        return {};
    const bool value = role == ValueRole;
    switch (index.column()) {
    case Name:
        return r.name;
    case Zone:
        // A run of `patrol train` records no zone name: its cells file says where it patrols.
        if (!r.zoneName.isEmpty())
            return r.zoneName;
        return value ? QVariant() : QVariant(QFileInfo(r.cellsPath).fileName());
    case Algorithm:
        return r.algorithmName();
    case Preset:
        return r.learn.preset;
    case Agents:
        return r.scenario.agents;
    case LineOfSight:
        return r.scenario.lineOfSight;
    case Start:
        return startModeName(r.scenario.start);
    case Seed:
        return QString::number(r.seed);
    case Status:
        return value ? QVariant(runStatusName(r.status)) : QVariant(statusText(r.status));
    case EnvSteps:
        return value ? QVariant(r.envSteps)
                     : QVariant(tr("%1 of %2").arg(QLocale().toString(r.envSteps), QLocale().toString(r.learn.totalEnvSteps)));
    case BestW3:
        if (!r.bestW3)
            return value ? QVariant() : QVariant(tr("n/a"));
        return value ? QVariant(*r.bestW3) : QVariant(QString::number(*r.bestW3, 'f', 3));
    case Duration:
        return value ? QVariant(r.durationSeconds) : QVariant(durationText(r.durationSeconds));
    default:
        return {};
    }
}

void RunListModel::setRuns(const QStringList &runDirs, const QString &liveRun)
{
    m_runs = runDirs;
    m_liveRun = liveRun;
    refresh();
}

RunListModel::Row RunListModel::readRow(const QString &runDir) const
{
    Row row;
    row.live = !m_liveRun.isEmpty() && QFileInfo(runDir).absoluteFilePath() == QFileInfo(m_liveRun).absoluteFilePath();
    try {
        row.summary = RunSummary::read(runDir, row.live);
    } catch (const PatrolError &e) {
        row.error = e.message();
    }
    return row;
}

void RunListModel::refresh()
{
    beginResetModel();
    m_rows.clear();
    for (const QString &dir : m_runs)
        m_rows.push_back(readRow(dir));
    endResetModel();
}

void RunListModel::refreshRun(const QString &runDir)
{
    const int row = rowOf(runDir);
    if (row < 0)
        return;
    m_rows[static_cast<size_t>(row)] = readRow(m_runs[row]);
    Q_EMIT dataChanged(index(row, 0), index(row, ColumnCount - 1));
}

int RunListModel::rowOf(const QString &runDir) const
{
    const QString wanted = QFileInfo(runDir).absoluteFilePath();
    for (int k = 0; k < m_runs.size(); ++k)
        if (QFileInfo(m_runs[k]).absoluteFilePath() == wanted)
            return k;
    return -1;
}

} // namespace patrol::studio
