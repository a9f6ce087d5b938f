// core headers before any Qt header (see flight_files.h).
#include "core/common/error.h"
#include "core/ident/greybox_structures.h"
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

} // namespace

QStringList offeredStructures()
{
    QStringList list;
    for (const ident::GreyBoxStructure& s : ident::greyBoxStructures())
        list << QString::fromStdString(s.name);
    return list << QStringLiteral("tf:2,0") << QStringLiteral("tf:2,0,delay")
                << QStringLiteral("tf:2,1,delay") << QStringLiteral("tf:3,1,delay");
}

QString structureTitle(const ident::StructureSpec& spec)
{
    if (spec.kind == ident::StructureKind::GreyBox) {
        // The table's words: "Inner loop with a resonance (grey box): K ωn²/(s(s²+2ζωn s+ωn²))..."
        const ident::GreyBoxStructure& s = spec.greyBoxStructure();
        const QString fig =
            s.shape == ident::PlantShape::Scheme1 ? tr("grey box, Fig. 2") : tr("grey box");
        return tr("%1 (%2): %3").arg(tr(s.title.c_str()), fig, QString::fromStdString(s.formula));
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
