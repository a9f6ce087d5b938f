#include "widgets/panels/block_diagram_widget.h"

#include <QPainter>

namespace ardrone::widgets {

BlockDiagramWidget::BlockDiagramWidget(QWidget* parent) : QWidget(parent) {}

void BlockDiagramWidget::setScheme(int scheme)
{
    m_scheme = scheme == 2 ? 2 : 1;
    update();
}

void BlockDiagramWidget::setValues(double kp, double kd, double mass)
{
    m_kp = kp;
    m_kd = kd;
    m_mass = mass;
    update();
}

QSize BlockDiagramWidget::sizeHint() const
{
    return {560, 170};
}

QSize BlockDiagramWidget::minimumSizeHint() const
{
    return {420, 140};
}

void BlockDiagramWidget::paintEvent(QPaintEvent*)
{
    QPainter painter(this);
    painter.fillRect(rect(), palette().base());
}

} // namespace ardrone::widgets
