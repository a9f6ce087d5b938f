#pragma once
// Fixture: the other half of the core/ring_a <-> core/ring_b cycle.
#include "core/ring_a/a.h"
