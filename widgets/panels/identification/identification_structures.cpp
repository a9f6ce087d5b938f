// core headers before any Qt header (see flight_files.h).
#include "core/common/error.h"
#include "core/ident/identification.h"
#include "core/ident/structure_search.h"

#include "widgets/panels/identification/identification_structures.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QLineEdit>

namespace ardrone::widgets {

namespace {

QString tr(const char* text)
{
    return QCoreApplication::translate("IdentificationStructures", text);
}

/// Inner loop: K (s/z + 1) / (s (τs + 1) [(τ₂s + 1)]) e^(−s·delay) [, |K w| ≤ v_max].
QString innerLoopTitle(const ident::StructureSpec& spec)
{
    QStringList extras;
    if (spec.withZero)
        extras << tr("zero");
    if (spec.withSecondLag)
        extras << tr("second lag");
    if (spec.withVelocityLimit)
        extras << tr("speed limit");
    const QString name = extras.isEmpty() ? tr("Inner loop")
                                          : tr("Inner loop with %1").arg(extras.join(tr(" and ")));
    const QString numerator = spec.withZero ? QStringLiteral("K(s/z+1)") : QStringLiteral("K");
    const QString lags =
        spec.withSecondLag ? QStringLiteral("(τs+1)(τ₂s+1)") : QStringLiteral("(τs+1)");
    QString formula = QStringLiteral("%1/(s%2) e^(−s·delay)").arg(numerator, lags);
    if (spec.withVelocityLimit)
        formula += tr(", |K w| ≤ v_max");
    return tr("%1 (grey box): %2").arg(name, formula);
}

} // namespace

QStringList offeredStructures()
{
    return {QStringLiteral("inner-loop"),       QStringLiteral("inner-loop:zero"),
            QStringLiteral("inner-loop:limit"), QStringLiteral("inner-loop:zero,limit"),
            QStringLiteral("inner-loop:lag2"),  QStringLiteral("inner-loop:zero,lag2"),
            QStringLiteral("scheme1"),          QStringLiteral("tf:2,0"),
            QStringLiteral("tf:2,0,delay"),     QStringLiteral("tf:2,1,delay"),
            QStringLiteral("tf:3,1,delay")};
}

QString structureTitle(const ident::StructureSpec& spec)
{
    switch (spec.kind) {
    case ident::StructureKind::Scheme1:
        return tr("Scheme 1 (grey box, Fig. 2): a/(s(s+a)) e^(−s·delay), a = k_d/m");
    case ident::StructureKind::InnerLoop:
        return innerLoopTitle(spec);
    case ident::StructureKind::TransferFunction:
        break;
    }
    // "2 poles, no zero, delay" in the core's words (the CLI's and the report's).
    const QString words = QString::fromStdString(ident::describeStructure(spec));
    const QString tfest = QStringLiteral("tfest(%1,%2)").arg(spec.numPoles).arg(spec.numZeros);
    return spec.estimateDelay ? tr("%1 — %2 with ioDelay").arg(words, tfest)
                              : tr("%1 — %2").arg(words, tfest);
}

QString structureTitle(const QString& text)
{
    try {
        return structureTitle(ident::parseStructure(text.trimmed().toStdString()));
    } catch (const InputError&) {
        return text;
    }
}

void showStructure(QComboBox* box, const QString& text)
{
    QString key = text.trimmed();
    try {
        key =
            QString::fromStdString(ident::structureName(ident::parseStructure(key.toStdString())));
    } catch (const InputError&) {
        // Not a structure: shown as typed (the panel shows the parser's message).
    }
    const int index = box->findData(key);
    if (index >= 0) {
        box->setCurrentIndex(index);
        box->setEditText(box->itemText(index));
    } else {
        box->setEditText(text);
    }
    if (box->lineEdit()) // the start of a long title, not its end
        box->lineEdit()->setCursorPosition(0);
}

QString shownStructure(const QComboBox* box)
{
    const QString text = box->currentText().trimmed();
    const int index = box->findText(text);
    return index >= 0 ? box->itemData(index).toString() : text;
}

} // namespace ardrone::widgets
