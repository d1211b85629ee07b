#pragma once
// A layer reaching up into a layer built on it: the layer check must refuse this.
#include "high/top.h"
