#pragma once
/// \file The model structures of the Identification panel in plain words with their formula
/// ("2 poles, no zero, delay — tfest(2,0) with ioDelay", "Inner loop (grey box):
/// K/(s(τs+1)) e^(−s·delay)"); the workspace and the command line keep parseStructure's text.
#include <QString>
#include <QStringList>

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

} // namespace ardrone::widgets
