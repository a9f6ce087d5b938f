#include "widgets/panels/height_control_panel.h"

#include "widgets/panels/block_diagram_widget.h"
#include "widgets/plot/plot_widget.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QSlider>
#include <QTableWidget>
#include <QVBoxLayout>

namespace ardrone::widgets {

HeightControlPanel::HeightControlPanel(QWidget* parent) : QWidget(parent)
{
    m_mass = height::defaultMass();
    buildUi();
    recompute();
}

void HeightControlPanel::buildUi()
{
    auto* layout = new QVBoxLayout(this);
    m_scheme = new QComboBox(this);
    m_scheme->addItem(tr("Scheme 1 (Fig. 2)"), QStringLiteral("scheme1"));
    m_scheme->addItem(tr("Scheme 2 (Fig. 3)"), QStringLiteral("scheme2"));
    m_diagram = new BlockDiagramWidget(this);
    m_kpSpin = new QDoubleSpinBox(this);
    m_kdSpin = new QDoubleSpinBox(this);
    m_kpSpin->setValue(1.0);
    m_kdSpin->setMaximum(1e4);
    m_kdSpin->setValue(height::defaultInnerGain(m_mass));
    m_stepPlot = new PlotWidget(this);
    layout->addWidget(m_scheme);
    layout->addWidget(m_diagram);
    layout->addWidget(m_kpSpin);
    layout->addWidget(m_kdSpin);
    layout->addWidget(m_stepPlot);
}

double HeightControlPanel::kp() const
{
    return m_kpSpin->value();
}

double HeightControlPanel::kd() const
{
    return m_kdSpin->value();
}

QString HeightControlPanel::scheme() const
{
    return m_scheme->currentData().toString();
}

void HeightControlPanel::setKp(double kp)
{
    m_kpSpin->setValue(kp);
    recompute();
}

void HeightControlPanel::setKd(double kd)
{
    m_kdSpin->setValue(kd);
    recompute();
}

void HeightControlPanel::setScheme(const QString& name)
{
    m_scheme->setCurrentIndex(name == QLatin1String("scheme2") ? 1 : 0);
    recompute();
}

void HeightControlPanel::setCompareSchemes(bool) {}

void HeightControlPanel::setMass(double mass)
{
    m_mass = mass;
    recompute();
}

io::HeightControlWorkspace HeightControlPanel::workspaceState() const
{
    io::HeightControlWorkspace state;
    state.scheme = scheme().toStdString();
    state.kp = kp();
    state.kd = kd();
    return state;
}

void HeightControlPanel::restoreWorkspaceState(const io::HeightControlWorkspace& state)
{
    setScheme(QString::fromStdString(state.scheme));
    setKp(state.kp);
    setKd(state.kd);
}

QString HeightControlPanel::transferFunctionText() const
{
    return QString::fromStdString(m_response.numericText);
}

QString HeightControlPanel::stepInfoText() const
{
    return {};
}

QString HeightControlPanel::errorText() const
{
    return {};
}

void HeightControlPanel::recompute()
{
    height::SchemeResponseConfig config;
    config.scheme = m_scheme->currentIndex() + 1;
    config.kp = kp();
    config.kd = kd();
    config.mass = m_mass;
    try {
        m_response = height::schemeResponse(config);
    } catch (const std::exception&) {
    }
}

void HeightControlPanel::showResponse() {}
void HeightControlPanel::syncSliders() {}
void HeightControlPanel::updateUnits() {}

} // namespace ardrone::widgets
