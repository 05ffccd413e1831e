#pragma once
// Commands on the rig as a whole: the DFFD degree, auto-rig and morphology. The last two replace
// the whole rig (and mesh) through replace_document_command.h; each is one undo step.
#include <memory>
#include <optional>

#include "editor/command.h"
#include "editor/replace_document_command.h"
#include "rig/autorig.h"
#include "rig/morphology.h"

namespace handrig::editor {

/// Sets the DFFD degree: 1 (Sibson-linear) or 3 (cubic Bezier simplex). A full re-freeze.
std::unique_ptr<Command> set_degree(int degree);

/// `document` with its rig replaced by autorig() of its rest mesh with `skeleton` (default: the
/// rig's own), keeping the DFFD settings. Pure: a worker thread may call it on a copy.
RigDocument autorigged(RigDocument document, const std::optional<Skeleton>& skeleton = std::nullopt, const AutorigOptions& options = {});
/// `document` with its rig and rest mesh replaced by morph() with `parameters`; the new mesh is in
/// memory only (mesh_file ""). Pure, like autorigged().
RigDocument morphed(RigDocument document, const MorphParameters& parameters);

/// Replaces the rig by autorig() of the rest mesh with `skeleton` (default: the rig's own), keeping
/// the DFFD settings. Refused (InputError from autorig) for a skeleton without the default hand's
/// joints or one that does not sit in the mesh.
std::unique_ptr<Command> autorig_command(std::optional<Skeleton> skeleton = std::nullopt, AutorigOptions options = {});

/// Replaces the rig and rest mesh by morph() with `parameters`; the new mesh exists only in memory
/// until the rig is saved (it is then written beside the rig). Refused for an unknown parameter or
/// a value out of range.
std::unique_ptr<Command> morph_command(MorphParameters parameters);

}  // namespace handrig::editor
