#pragma once
// The bundled studio environment, generated (no file): soft rectangular lights over a dim grey room, in
// environment (= view) space, so the lights stay where they are when the model turns.
#include "ibl/environment.h"

namespace quatview {

// The studio as an equirectangular map of width x width / 2 pixels (width even), each pixel the mean
// of 2 x 2 evaluations. Deterministic.
EnvironmentMap studioEnvironmentMap(int width);

// The settings the studio is baked with (at build time, by bake_environment.cpp).
PrefilterSettings studioPrefilterSettings();

}  // namespace quatview
