#include "widgets/panels/root_locus/root_locus_readout.h"

#include "widgets/common/number_text.h"

#include <QCoreApplication>
#include <QStringList>

#include <cmath>

namespace ardrone::widgets {

namespace {
/// Significant digits of a damping ratio.
constexpr int kDampingDigits = 3;

QString tr(const char* text)
{
    return QCoreApplication::translate("RootLocusPanel", text);
}
} // namespace

QString rootLocusReadout(const height::LoopStep& step)
{
    QString text = tr("k_p = %1\nClosed-loop poles (damping ζ, natural frequency ω_n):")
                       .arg(exactText(step.config.kp));
    if (step.exactDelay)
        text += tr("\n(exact delay: the roots with |s| ≤ %1 rad/s;\n the step is simulated "
                   "with the exact e^(−sτ))")
                    .arg(numberText(step.exactRadius, 3));
    for (const lti::DampingInfo& info : lti::damping(step.poles)) {
        if (info.pole.imag() < 0.0 && std::abs(info.pole.imag()) > 1e-9 * std::abs(info.pole))
            continue; // listed with its conjugate
        text += tr("\n   %1   (ζ = %2, ω_n = %3 rad/s)")
                    .arg(complexText(info.pole, kShownDigits, true),
                         numberText(info.zeta, kDampingDigits), numberText(info.wn));
    }
    const lti::StepInfo& info = step.info;
    text += tr("\nStep: overshoot %1 %, rise time %2 s,\n   settling time (2 %) %3 s")
                .arg(percentText(info.overshootPercent), numberText(info.riseTime),
                     numberText(info.settlingTime));
    return text;
}

QString equivalentStepCommand(const height::LoopStep& step)
{
    const height::HeightLoopConfig& c = step.config;
    QStringList words = {QStringLiteral("ardrone-lab step --loop"),
                         QString::fromStdString(height::loopName(c.loop)), QStringLiteral("--kp"),
                         exactText(c.kp)};
    if (c.loop != height::LoopKind::Kit)
        words << QStringLiteral("--kd") << exactText(c.kd) << QStringLiteral("--m")
              << exactText(c.mass);
    else if (c.delay != height::kKitDelay)
        words << QStringLiteral("--delay") << exactText(c.delay);
    if (step.exactDelay)
        words << QStringLiteral("--exact-delay");
    else if (c.delay > 0.0)
        words << QStringLiteral("--pade") << QString::number(c.padeOrder);
    return words.join(QLatin1Char(' '));
}

} // namespace ardrone::widgets
