#pragma once
// Fixture: core/ring_a and core/ring_b include each other (a folder cycle), never compiled.
#include "core/ring_b/b.h"
