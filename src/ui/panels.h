#pragma once
// The window's panels, Dear ImGui style: plain functions that draw from the editor's state and
// queue what the user asked for as actions (nothing changes while they draw). Each lives in a
// file of its own name; they include ImGui, so only the ui layer includes this header.
#include "editor/editor_state.h"
#include "ui/actions.h"
#include "ui/panel_layout.h"
#include "ui/panel_scratch.h"
#include "ui/workspace.h"

namespace handrig::ui {

/// File, Edit, View, Display, Help; returns the menu bar's height.
float main_menu(const Workspace& workspace, Actions& actions);
/// The tool buttons, Delete, Auto-rig, and the Wrinkle tool's steps.
void tools_panel(const editor::EditorState& state, const PanelRect& rect, Actions& actions);
/// Skeleton tree, wrinkles, control points by kind; clicking selects.
void outliner_panel(const editor::EditorState& state, const PanelRect& rect, Actions& actions);
/// The selection's properties: points, the joint's DOF sliders, the wrinkle and its curve.
void properties_panel(const editor::EditorState& state, const PanelRect& rect, PanelScratch& scratch, Actions& actions);
void point_properties(const editor::EditorState& state, PanelScratch& scratch, Actions& actions);
void joint_properties(const editor::EditorState& state, Actions& actions);
void wrinkle_properties(const editor::EditorState& state, PanelScratch& scratch, Actions& actions);
/// The wrinkle's inflation curve as a plot whose knots drag (one undo step per drag), the joint's
/// current angle marked.
void inflation_curve_editor(const editor::EditorState& state, const Wrinkle& wrinkle, PanelScratch& scratch, Actions& actions);
/// Pose: a slider per DOF of every joint grouped by digit, with resets; the pose library applied
/// with one click, blended by a slider; one digit's angles copied to another.
void pose_section(const editor::EditorState& state, PanelScratch& scratch, Actions& actions);
/// Morphology: a slider per parameter, applied as one command (a new rest hand).
void morphology_section(PanelScratch& scratch, Actions& actions);
/// Layers, DFFD degree, rest or posed.
void display_panel(const DisplaySettings& display, const editor::EditorState& state, const PanelRect& rect, Actions& actions);
/// The animation's keys and playback (timeline_panel.cpp), initially at `rect`.
void timeline_panel(const Workspace& workspace, const PanelRect& rect, PanelScratch& scratch, Actions& actions);
void status_bar(const Workspace& workspace, const FrameStats& stats, const PanelRect& rect);
/// The error, unsaved-changes and recovery modals, and the keys window.
void dialogs_panel(const Workspace& workspace, PanelScratch& scratch, Actions& actions);
/// The file dialog's contents (open, save as, export, screenshot): the folder's entries and a
/// name field.
void file_dialog(const FileDialog& dialog, const GltfExportSettings& settings, PanelScratch& scratch, Actions& actions);

}  // namespace handrig::ui
