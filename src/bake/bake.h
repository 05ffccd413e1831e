#pragma once
// Bakes a rig's DFFD into what engines run (issue 18): LBS weights fitted over sample poses
// (skin_fit.h), pose correctives from the residual (correctives.h), and the error measured on
// random poses that were not fitted to, against the DFFD skin: fitted LBS alone, with the
// correctives, and LBS with distance weights (rig/linear_blend_skinning.h) as the baseline.
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>

#include "bake/baked_skin.h"
#include "rig/rig_deformer.h"

namespace handrig {

struct BakeOptions {
  int influences = 4;    ///< joints a vertex, >= 1 (glTF engines take 4 or 8)
  int correctives = 32;  ///< morph targets in all, >= 0
  int random_samples = 300;  ///< random poses added to the structured sample
  int held_out = 40;         ///< random poses the error is measured on
  std::uint32_t seed = 18;   ///< of the fitted random poses; the held-out ones use seed + 1
  /// Called now and then with the fraction done (0..1) and what is being done; may be empty.
  std::function<void(double, const std::string&)> progress;
};

/// Distance from the DFFD skin over all vertices and held-out poses, mesh units.
struct SkinError {
  double mean = 0;
  double worst = 0;
};

struct BakeReport {
  int sample_poses = 0;
  int held_out_poses = 0;
  double hand_size = 0;  ///< the rest skin's bounding-box diagonal, mesh units
  SkinError fitted;      ///< (a) the fitted LBS alone
  SkinError corrected;   ///< (b) with the correctives
  std::optional<SkinError> distance;  ///< (c) distance weights; none when the bones do not fit the skin
};

struct BakeResult {
  BakedSkin skin;
  BakeReport report;
};

/// Bakes `rig` (frozen over `rest`, V vertices). Throws InputError for options out of range.
BakeResult bake_rig(const RigDeformer& rig, std::span<const glm::dvec3> rest, const BakeOptions& options);

/// The errors of several skins (each with its correctives or without) against the DFFD on
/// `poses`, deforming the DFFD once per pose.
std::vector<SkinError> measure_skin_errors(const RigDeformer& rig, std::span<const glm::dvec3> rest,
                                           const std::vector<std::pair<const BakedSkin*, bool>>& skins,
                                           const std::vector<JointAngles>& poses);
/// The error of `skin` against the DFFD on `poses`.
SkinError measure_skin_error(const RigDeformer& rig, std::span<const glm::dvec3> rest, const BakedSkin& skin,
                             bool with_correctives, const std::vector<JointAngles>& poses);

}  // namespace handrig
