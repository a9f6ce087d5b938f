// Fixture for structure_detects_upward_include: an upward include, never compiled.
#include "app/gui/main_window.h"
#include "core/model/parameters.h"
#include "widgets/plot/plot_widget.h"
