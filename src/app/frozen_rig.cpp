#include "app/frozen_rig.h"

#include "dffd/error.h"

namespace handrig::app {

RigDeformer frozen_rig(const LoadedRig& loaded) {
  try {
    return RigDeformer(loaded.rig, loaded.mesh.positions);
  } catch (const InputError& e) {
    throw InputError(loaded.path + ": " + e.what());
  }
}

}  // namespace handrig::app
