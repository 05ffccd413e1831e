#pragma once
// The picture of the editor's state, refilled every frame (build_rig_scene on the posed or rest
// configuration, the selection highlighted, the heat map of the first selected point or of the
// selected wrinkle's motion), and the
// posed joint centres the Pose tool picks from. Buffers are kept between frames, so a frame
// allocates little once they have grown, and the skin is uploaded only when it changed.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "editor/editor_state.h"
#include "render/scene.h"
#include "ui/display_settings.h"

namespace handrig::ui {

/// Joint centres as the state shows them (posed by its angles, or at rest) into `out`.
void shown_joint_centres(const editor::EditorState& state, bool rest, std::vector<glm::dvec3>& out);

class EditorScene {
 public:
  /// The scene for `state` as `display` asks, valid until the next call.
  const render::Scene& build(const editor::EditorState& state, const DisplaySettings& display);

 private:
  void update_heat(const editor::EditorState& state, std::optional<int> point);
  /// The base-colour texture of the document's mesh file, read once per file (null: none, or unreadable).
  const std::shared_ptr<const render::Image>& texture_of(const editor::EditorState& state);
  /// The heat values of the selected wrinkle's motion (wrinkle_motion over its largest).
  void update_wrinkle_heat(const editor::EditorState& state, const std::string& wrinkle);

  render::Scene scene_;
  std::vector<glm::dvec3> rest_points_, joints_;
  std::vector<float> heat_;
  // What the heat values and the uploaded positions were made from.
  std::optional<int> heat_point_;
  std::string heat_wrinkle_;  // non-empty: heat_ holds this wrinkle's motion
  std::string shown_heat_wrinkle_;
  std::uint64_t heat_skin_version_ = 0;   // the wrinkle heat's skin
  std::uint64_t heat_frozen_version_ = 0;  // the point heat's rows
  bool heat_changed_ = false;              // this frame's build recomputed the heat values
  std::uint64_t shown_topology_version_ = 0;
  std::uint64_t shown_skin_version_ = 0;
  bool shown_rest_ = false;
  std::optional<int> shown_heat_point_;
  std::uint64_t positions_version_ = 0;
  std::shared_ptr<const MeshFileInfo::Image> texture_source_;  ///< the document's texture `texture_` was made from
  std::shared_ptr<const render::Image> texture_;
};

}  // namespace handrig::ui
