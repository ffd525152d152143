#include "SyntheticCityDialog.h"

#include "PatrolError.h"
#include "SyntheticCityPreview.h"
#include "synth/SyntheticCity.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QSpinBox>
#include <QStandardPaths>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <cmath>

namespace patrol::studio {

SyntheticCityDialog::SyntheticCityDialog(QWidget *parent)
    : QDialog(parent)
{
    setObjectName(QStringLiteral("SyntheticCityDialog"));
    setWindowTitle(tr("New Synthetic City"));
    auto *layout = new QHBoxLayout(this);
    auto *left = new QVBoxLayout;
    auto *top = new QFormLayout;
    m_preset = new QComboBox(this);
    m_preset->addItem(tr("classroom (10 × 8 blocks, 600 crimes)"), QStringLiteral("classroom"));
    m_preset->addItem(tr("large (82 × 82 blocks, 20,000 crimes)"), QStringLiteral("large"));
    m_preset->addItem(tr("custom"), QStringLiteral("custom"));
    top->addRow(tr("&Preset:"), m_preset);
    left->addLayout(top);

    auto *streets = new QGroupBox(tr("Street grid"), this);
    auto *sf = new QFormLayout(streets);
    auto *size = new QHBoxLayout;
    m_blocksX = new QSpinBox(streets);
    m_blocksX->setRange(1, 1000);
    m_blocksX->setSuffix(tr(" east"));
    m_blocksY = new QSpinBox(streets);
    m_blocksY->setRange(1, 1000);
    m_blocksY->setSuffix(tr(" north"));
    size->addWidget(m_blocksX);
    size->addWidget(m_blocksY);
    auto *blocksLabel = new QLabel(tr("&Blocks:"), streets);
    blocksLabel->setBuddy(m_blocksX);
    sf->addRow(blocksLabel, size);
    m_spacing = new QDoubleSpinBox(streets);
    m_spacing->setRange(20, 2000);
    m_spacing->setDecimals(0);
    m_spacing->setSuffix(tr(" m"));
    m_spacing->setToolTip(tr("Distance between parallel streets"));
    sf->addRow(tr("&Spacing:"), m_spacing);
    m_removed = new QDoubleSpinBox(streets);
    m_removed->setRange(0, 50);
    m_removed->setDecimals(1);
    m_removed->setSuffix(tr(" %"));
    m_removed->setToolTip(tr("Share of the blocks removed (parks, rail yards): their streets are dropped"));
    sf->addRow(tr("&Removed blocks:"), m_removed);
    left->addWidget(streets);

    auto *crimes = new QGroupBox(tr("Crimes"), this);
    auto *cf = new QFormLayout(crimes);
    m_hotspots = new QSpinBox(crimes);
    m_hotspots->setRange(0, 1000);
    m_hotspots->setToolTip(tr("0: every crime is background, spread uniformly over the streets"));
    cf->addRow(tr("&Hotspots:"), m_hotspots);
    m_spread = new QDoubleSpinBox(crimes);
    m_spread->setRange(1, 10000);
    m_spread->setDecimals(0);
    m_spread->setSuffix(tr(" m"));
    m_spread->setToolTip(tr("Gaussian σ of the crimes around a hotspot, per axis"));
    cf->addRow(tr("S&pread:"), m_spread);
    m_crimes = new QSpinBox(crimes);
    m_crimes->setRange(0, 5000000);
    m_crimes->setGroupSeparatorShown(true);
    cf->addRow(tr("&Crimes:"), m_crimes);
    m_seed = new QSpinBox(crimes);
    m_seed->setRange(0, 2147483647);
    m_seed->setToolTip(tr("The same parameters and seed always give the same city"));
    cf->addRow(tr("S&eed:"), m_seed);
    left->addWidget(crimes);

    auto *output = new QGroupBox(tr("Generate into"), this);
    auto *of = new QFormLayout(output);
    auto *folderRow = new QHBoxLayout;
    m_folder = new QLineEdit(output);
    m_folder->setText(QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation));
    auto *browse = new QPushButton(tr("&Browse…"), output);
    folderRow->addWidget(m_folder, 1);
    folderRow->addWidget(browse);
    auto *folderLabel = new QLabel(tr("&Folder:"), output);
    folderLabel->setBuddy(m_folder);
    of->addRow(folderLabel, folderRow);
    m_name = new QLineEdit(QStringLiteral("synthetic-city"), output);
    m_name->setToolTip(tr("NAME.gpkg (streets, crimes, zone) and NAME.patrolproj are written in the folder"));
    of->addRow(tr("&Name:"), m_name);
    left->addWidget(output);
    left->addStretch();
    m_buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    m_buttons->button(QDialogButtonBox::Ok)->setText(tr("&Generate"));
    left->addWidget(m_buttons);
    layout->addLayout(left);

    auto *right = new QVBoxLayout;
    m_previewWidget = new SyntheticCityPreview(this);
    right->addWidget(m_previewWidget, 1);
    m_summary = new QLabel(this);
    m_summary->setWordWrap(true);
    right->addWidget(m_summary);
    layout->addLayout(right, 1);

    m_previewTimer.setSingleShot(true);
    m_previewTimer.setInterval(200);
    connect(&m_previewTimer, &QTimer::timeout, this, &SyntheticCityDialog::startPreview);
    m_previewTask = new StudioTask<std::shared_ptr<const SyntheticCityData>>(this);
    connect(m_previewTask, &StudioTaskBase::failed, this, [this] { showPreview(nullptr); });


    connect(m_preset, &QComboBox::currentIndexChanged, this, [this] {
        if (!m_applying)
            setPreset(m_preset->currentData().toString());
    });
    for (QSpinBox *b : {m_blocksX, m_blocksY, m_hotspots, m_crimes, m_seed})
        connect(b, &QSpinBox::valueChanged, this, &SyntheticCityDialog::schedulePreview);
    for (QDoubleSpinBox *b : {m_spacing, m_removed, m_spread})
        connect(b, &QDoubleSpinBox::valueChanged, this, &SyntheticCityDialog::schedulePreview);
    connect(m_folder, &QLineEdit::textChanged, this, &SyntheticCityDialog::updateOk);
    connect(m_name, &QLineEdit::textChanged, this, &SyntheticCityDialog::updateOk);
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString dir = QFileDialog::getExistingDirectory(this, tr("Generate Into"), m_folder->text());
        if (!dir.isEmpty())
            m_folder->setText(QDir::toNativeSeparators(dir));
    });
    connect(m_buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    setPreset(QStringLiteral("classroom"));
}

SyntheticCityDialog::~SyntheticCityDialog()
{
    m_previewTask->cancelAndWait();
}

void SyntheticCityDialog::setPreset(const QString &name)
{
    if (name == QLatin1String("classroom"))
        setConfig(SyntheticCityConfig::classroom());
    else if (name == QLatin1String("large"))
        setConfig(SyntheticCityConfig::large());
    m_applying = true;
    m_preset->setCurrentIndex(std::max(0, m_preset->findData(name)));
    m_applying = false;
}

QString SyntheticCityDialog::preset() const
{
    return m_preset->currentData().toString();
}

void SyntheticCityDialog::setConfig(const SyntheticCityConfig &config)
{
    m_applying = true;
    m_base = config;
    m_blocksX->setValue(config.blocksX);
    m_blocksY->setValue(config.blocksY);
    m_spacing->setValue(config.blockSpacing);
    m_removed->setValue(config.removedFraction * 100.0);
    m_hotspots->setValue(config.hotspots);
    m_spread->setValue(config.hotspotSpread);
    m_crimes->setValue(config.crimes);
    m_seed->setValue(static_cast<int>(std::min<uint64_t>(config.seed, 2147483647ULL)));
    m_applying = false;
    schedulePreview();
}

SyntheticCityConfig SyntheticCityDialog::config() const
{
    SyntheticCityConfig c = m_base;
    c.blocksX = m_blocksX->value();
    c.blocksY = m_blocksY->value();
    c.blockSpacing = m_spacing->value();
    // The spin box shows one decimal of a percent: keep the preset's exact share when unchanged.
    if (std::abs(m_removed->value() - m_base.removedFraction * 100.0) > 1e-9)
        c.removedFraction = m_removed->value() / 100.0;
    c.hotspots = m_hotspots->value();
    c.hotspotSpread = m_spread->value();
    c.crimes = m_crimes->value();
    c.seed = static_cast<uint64_t>(m_seed->value());
    return c;
}

QString SyntheticCityDialog::folder() const
{
    return QDir::fromNativeSeparators(m_folder->text().trimmed());
}

void SyntheticCityDialog::setFolder(const QString &folder)
{
    m_folder->setText(QDir::toNativeSeparators(folder));
}

QString SyntheticCityDialog::cityName() const
{
    return m_name->text().trimmed();
}

void SyntheticCityDialog::schedulePreview()
{
    if (m_applying)
        return;
    if (sender() && sender() != m_preset && preset() != QLatin1String("custom")) {
        m_applying = true;
        m_preset->setCurrentIndex(m_preset->findData(QStringLiteral("custom")));
        m_applying = false;
    }
    updateOk();
    m_previewTimer.start();
}

void SyntheticCityDialog::startPreview()
{
    const SyntheticCityConfig c = config();
    try {
        c.validate();
        m_previewError.clear();
    } catch (const PatrolError &e) {
        m_previewError = e.message();
        m_summary->setText(m_previewError);
        updateOk();
        return;
    }
    if (m_previewTask->isRunning()) {
        m_previewAgain = true; // once this one is done, with the newest parameters
        return;
    }
    m_previewTask->startJob([c](Feedback *) { return std::make_shared<const SyntheticCityData>(SyntheticCity::generateData(c)); },
                            [this](std::shared_ptr<const SyntheticCityData> data) { showPreview(std::move(data)); });
    updateOk();
}

void SyntheticCityDialog::showPreview(std::shared_ptr<const SyntheticCityData> data)
{
    if (m_previewAgain) {
        m_previewAgain = false;
        startPreview();
        return;
    }
    m_previewWidget->setData(data);
    if (data) {
        m_summary->setText(tr("%1 × %2 km, %3 street features, %4 blocks removed, %5 crimes (%6 background) around %7 hotspots; "
                              "the zone is the city less %8 m at the edges.")
                               .arg(QLocale().toString(data->extent.width() / 1000.0, 'f', 2), QLocale().toString(data->extent.height() / 1000.0, 'f', 2))
                               .arg(data->streets.size())
                               .arg(data->removedBlocks.size())
                               .arg(QLocale().toString(static_cast<qlonglong>(data->crimes.size())))
                               .arg(QLocale().toString(data->backgroundCrimes))
                               .arg(data->hotspots.size())
                               .arg(m_base.zoneMargin));
    }
    Q_EMIT previewUpdated();
}

void SyntheticCityDialog::updateOk()
{
    m_buttons->button(QDialogButtonBox::Ok)->setEnabled(!folder().isEmpty() && !cityName().isEmpty() && m_previewError.isEmpty());
}

} // namespace patrol::studio
