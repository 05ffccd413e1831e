#include "app/frozen_rig.h"

#include "dffd/error.h"

namespace handrig::app {

RigDeformer frozen_rig(const LoadedRig& loaded, PoseEvaluation evaluation) {
  try {
    return RigDeformer(loaded.rig, loaded.mesh.positions, 0, evaluation);
  } catch (const InputError& e) {
    throw InputError(loaded.path + ": " + e.what());
  }
}

}  // namespace handrig::app
