#pragma once

#include "synth/SyntheticCity.h"

#include <QWidget>

#include <memory>

namespace patrol::studio {

// A drawing of a generated synthetic city for the New Synthetic City dialog: the streets, the crimes
// (one dot each, semi-transparent, so hotspots show as dark patches), the hotspot centres and the
// zone's rectangle, fitted to the widget with north up.
class SyntheticCityPreview : public QWidget
{
    Q_OBJECT
public:
    explicit SyntheticCityPreview(QWidget *parent = nullptr);

    void setData(std::shared_ptr<const SyntheticCityData> data);
    const std::shared_ptr<const SyntheticCityData> &data() const { return m_data; }

    QSize sizeHint() const override { return {360, 300}; }

protected:
    void paintEvent(QPaintEvent *event) override;

private:
    std::shared_ptr<const SyntheticCityData> m_data;
};

} // namespace patrol::studio
