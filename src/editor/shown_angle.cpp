#include "editor/shown_angle.h"

#include <cmath>

namespace handrig::editor {

double shown_angle(double degrees) { return std::round(degrees * 10) / 10; }

}  // namespace handrig::editor
