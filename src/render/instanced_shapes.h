#pragma once
// Until the tube and sphere shapes are split (the renderer's speed-up, in progress): the old name.
#include "render/instanced_tubes.h"
