#pragma once
/// \file The model structures of the Identification panel in plain words with their formula
/// ("2 poles, no zero, delay — tfest(2,0) with ioDelay", "Inner loop (grey box):
/// K/(s(τs+1)) e^(−s·delay)"); the workspace and the command line keep parseStructure's text.
#include <QString>
#include <QStringList>

class QComboBox;

namespace ardrone::ident {
struct StructureSpec;
}

namespace ardrone::widgets {

/// parseStructure texts offered in the structure box, in its order.
QStringList offeredStructures();
/// The plain-words title of a structure.
QString structureTitle(const ident::StructureSpec& spec);
/// The title of parseStructure's `text`, or `text` itself when it is no structure.
QString structureTitle(const QString& text);

/// Shows `text` in a box filled from offeredStructures(): its entry when it is one of them (in
/// any spelling parseStructure accepts), else the text as typed.
void showStructure(QComboBox* box, const QString& text);
/// The parseStructure text of the box's entry, or the text typed into it.
QString shownStructure(const QComboBox* box);

} // namespace ardrone::widgets
