#pragma once
// Fixture for structure_detects_upward_include: three upward includes, never compiled.
#include "core/model/parameters.h"
#include "widgets/plot/plot_widget.h"
#include <QString>
