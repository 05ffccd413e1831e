#pragma once
// The loaded rig frozen for posing, as every command that poses it (pose, render, rom, quality)
// needs it.
#include "rig/rig_deformer.h"
#include "rig/rig_file.h"

namespace handrig::app {

/// RigDeformer of `loaded`'s rig over its mesh's rest vertices. Throws InputError naming the rig
/// file when the rig cannot be frozen (what RigDeformer refuses).
RigDeformer frozen_rig(const LoadedRig& loaded, PoseEvaluation evaluation = PoseEvaluation::Grouped);

}  // namespace handrig::app
