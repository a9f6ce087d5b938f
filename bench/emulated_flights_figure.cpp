// Not a benchmark: the figure of issue 24's emulator measure. For each Table 1 row, a real
// flight and one flown against `ardrone-lab emulate` (`fly --record`), the height change after
// the 15 s step of both (core/emulator/flight_likeness.h, the fit `compare` reports), drawn as
// four panels in one PNG with the fit table on stdout:
//
//   emulated_flights_figure OUT.png REAL1.mat EMULATED1.mat [REAL2.mat EMULATED2.mat ...]
//
// The gain of each pair is read from the real flight's name (height_step_<kp>_<step2>.mat).
#include "core/common/error.h"
#include "core/common/format.h"
#include "core/emulator/flight_likeness.h"
#include "core/flightdata/flight_file.h"
#include "widgets/common/gain_colors.h"
#include "widgets/plot/plot_theme.h"

#include <QApplication>
#include <QFileInfo>
#include <QRegularExpression>
#include <qcustomplot.h>

#include <cstdio>
#include <iostream>

using namespace ardrone;

namespace {

constexpr double kStepTime = 15.0; ///< the second step of every Table 1 row [s]

/// Issue 24's bar for the row of gain `kp` [%]: 85 for k_p 0.5, 1.0 and 2.4, 80 for 3.2.
double issueBar(double kp)
{
    return kp > 3.0 ? 80.0 : 85.0;
}

/// k_p from "height_step_2_4_0_25.mat" (2.4); InputError otherwise.
double gainOfName(const QString& path)
{
    static const QRegularExpression pattern(QStringLiteral("height_step_(\\d+)_(\\d+)_"));
    const QRegularExpressionMatch match = pattern.match(QFileInfo(path).fileName());
    if (!match.hasMatch())
        throw InputError(path.toStdString() + ": not named height_step_<kp>_<step2>.mat");
    return (match.captured(1) + QLatin1Char('.') + match.captured(2)).toDouble();
}

QVector<double> toVector(const std::vector<double>& values)
{
    return QVector<double>(values.begin(), values.end());
}

/// One panel: the real flight's change (dark, dots) and the emulated one (line) in its colour.
void drawPair(QCPAxisRect* rect, QCustomPlot& plot, const emulator::FlightLikeness& likeness,
              double kp)
{
    const widgets::PlotTheme theme = widgets::PlotTheme::light();
    const QColor colour = widgets::gainColor(theme, kp);
    QCPGraph* real = plot.addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    real->setData(toVector(likeness.time), toVector(likeness.realChange));
    real->setPen(QPen(colour.darker(widgets::kFlightShadePercent), 1.0));
    real->setLineStyle(QCPGraph::lsNone);
    real->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, 3.5));
    real->setName(QStringLiteral("real flight"));
    QCPGraph* emulated = plot.addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    emulated->setData(toVector(likeness.time), toVector(likeness.emulatedChange));
    emulated->setPen(QPen(colour, 2.0));
    emulated->setName(QStringLiteral("emulated (fly against emulate)"));
    rect->axis(QCPAxis::atBottom)->setLabel(QStringLiteral("t [s]"));
    rect->axis(QCPAxis::atLeft)->setLabel(QStringLiteral("h - h before 15 s [m]"));
    real->rescaleAxes();
    emulated->rescaleAxes(true);
    // 4 % of the span above and below: a peak on the range's edge is drawn whole
    QCPAxis* heights = rect->axis(QCPAxis::atLeft);
    const double margin = 0.04 * heights->range().size();
    heights->setRange(heights->range().lower - margin, heights->range().upper + margin);
    auto* legend = new QCPLegend;
    rect->insetLayout()->addElement(legend, Qt::AlignRight | Qt::AlignBottom);
    legend->setLayer(QStringLiteral("legend"));
    legend->addItem(new QCPPlottableLegendItem(legend, real));
    legend->addItem(new QCPPlottableLegendItem(legend, emulated));
}

int run(int argc, char** argv)
{
    if (argc < 4 || argc % 2 != 0) {
        std::cerr << "usage: emulated_flights_figure OUT.png REAL.mat EMULATED.mat [...]\n";
        return 2;
    }
    QCustomPlot plot;
    plot.setAutoAddPlottableToLegend(false); // each panel has a legend of its own
    plot.plotLayout()->clear();
    const int pairs = (argc - 2) / 2;
    std::printf("| k_p | fit emulated vs real, height change after 15 s [%%] | issue 24's bar [%%] "
                "| at or over it | window [s] |\n");
    std::printf("|---|---|---|---|---|\n");
    for (int i = 0; i < pairs; ++i) {
        const QString realPath = QString::fromLocal8Bit(argv[2 + 2 * i]);
        const double kp = gainOfName(realPath);
        const io::FlightRecord real = io::readFlightFile(realPath.toStdString());
        const io::FlightRecord emulated = io::readFlightFile(argv[3 + 2 * i]);
        const emulator::FlightLikeness likeness =
            emulator::secondStepLikeness(real, emulated, kStepTime);
        // Three decimals and the verdict of the unrounded fit: 84.99988 % is under 85.
        std::printf("| %.1f | %s | %s | %s | %s-%s |\n", kp,
                    formatFixed(likeness.fitPercent, 3).c_str(), formatNumber(issueBar(kp)).c_str(),
                    likeness.fitPercent >= issueBar(kp) ? "yes" : "no",
                    formatFixed(likeness.start, 2).c_str(), formatFixed(likeness.end, 2).c_str());
        auto* title = new QCPTextElement(
            &plot,
            QStringLiteral("k_p %1: fit %2 %")
                .arg(kp, 0, 'f', 1)
                .arg(QString::fromStdString(formatFixed(likeness.fitPercent, 2))),
            QFont(QStringLiteral("Sans"), 10, QFont::Bold));
        auto* rect = new QCPAxisRect(&plot);
        plot.plotLayout()->addElement(2 * (i / 2), i % 2, title);
        plot.plotLayout()->addElement(2 * (i / 2) + 1, i % 2, rect);
        drawPair(rect, plot, likeness, kp);
    }
    plot.replot();
    if (!plot.savePng(QString::fromLocal8Bit(argv[1]), 1400, 900))
        throw InputError(std::string(argv[1]) + ": cannot be written");
    return 0;
}

} // namespace

int main(int argc, char** argv)
{
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication application(argc, argv);
    try {
        return run(argc, argv);
    } catch (const std::exception& error) {
        std::cerr << error.what() << "\n";
        return 2;
    }
}
